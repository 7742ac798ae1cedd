// Feature edges as screen-space quads: WebGL draws lines one pixel wide, so each edge is two
// triangles whose corners are pushed u_halfWidth pixels to either side of the projected edge
// (and past its ends, so that edges meeting at an angle leave no gap).
layout(location = 0) in vec3 a_from;     // the edge's ends, model space
layout(location = 1) in vec3 a_to;
layout(location = 2) in vec2 a_corner;   // x: 0 at a_from, 1 at a_to; y: −1 or +1, the side
layout(location = 3) in float a_kind;    // 0 silhouette, 1 crease, 2 boundary

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform vec2 u_viewport;       // drawing-buffer size, pixels
uniform float u_halfWidth;     // half the line width, pixels
uniform float u_depthBias;     // pulled toward the eye (NDC), so lines win against their faces

flat out int v_kind;

void main() {
  vec4 c0 = u_projection * (u_modelView * vec4(a_from, 1.0));
  vec4 c1 = u_projection * (u_modelView * vec4(a_to, 1.0));
  vec2 s0 = c0.xy / c0.w * 0.5 * u_viewport;
  vec2 s1 = c1.xy / c1.w * 0.5 * u_viewport;
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 along = len > 0.0 ? d / len : vec2(1.0, 0.0);   // an edge seen end-on is a square dot
  vec2 across = vec2(-along.y, along.x);
  vec4 c = a_corner.x < 0.5 ? c0 : c1;
  vec2 offsetPx = (across * a_corner.y + along * (2.0 * a_corner.x - 1.0)) * u_halfWidth;
  c.xy += offsetPx / (0.5 * u_viewport) * c.w;
  c.z -= u_depthBias * c.w;
  v_kind = int(a_kind + 0.5);
  gl_Position = c;
}
