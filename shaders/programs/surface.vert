// A lit mesh. With Gouraud or flat shading the lighting runs here, once per vertex.
#include <common>
#if SHADING_FREQUENCY != SHADING_PHONG
#include <lights>
#endif

in vec3 a_position;
in vec3 a_normal;

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;   // inverse transpose of the model-view's upper 3×3

out vec3 v_posView;
out vec3 v_normalView;
#if SHADING_FREQUENCY == SHADING_GOURAUD
out vec3 v_colour;
#elif SHADING_FREQUENCY == SHADING_FLAT
flat out vec3 v_colour;        // one value per polygon: the provoking vertex's
#endif

void main() {
  vec4 posView = u_modelView * vec4(a_position, 1.0);
  v_posView = posView.xyz;
  v_normalView = u_normalMatrix * a_normal;
#if SHADING_FREQUENCY != SHADING_PHONG
  v_colour = shadeSurface(normalize(v_normalView), posView.xyz);
#endif
  gl_Position = u_projection * posView;
}
