// the difference image, square and centred (rows top to bottom in the texture)
uniform sampler2D u_image;
uniform vec2 u_size;
out vec4 o_colour;
void main() {
  float s = min(u_size.x, u_size.y);
  vec2 uv = (gl_FragCoord.xy - 0.5 * (u_size - s)) / s;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) {
    o_colour = vec4(0.08, 0.08, 0.1, 1.0);
    return;
  }
  o_colour = vec4(texture(u_image, vec2(uv.x, 1.0 - uv.y)).rgb, 1.0);
}
