// Mach-band stimuli (slides 91–92), drawn exactly as stated: nothing here brightens an edge.
//   top half:    a staircase of u_bands uniform greys, each band one constant value
//   bottom half: dark, then a linear ramp from u_ramp.x to u_ramp.y (pixels), then light
// Any bright or dark line you see at a step or at the ramp's knees is made by your eye.
uniform vec2 u_size;     // drawing-buffer size, pixels
uniform float u_bands;   // number of bands, ≥ 2
uniform vec2 u_range;    // darkest and lightest grey, 0..1
uniform vec2 u_ramp;     // where the ramp starts and ends, pixels from the left

out vec4 o_colour;

void main() {
  vec2 p = gl_FragCoord.xy;   // pixel centres: x + 0.5
  float g;
  if (p.y >= 0.5 * u_size.y) {
    float k = min(floor(p.x * u_bands / u_size.x), u_bands - 1.0);
    g = mix(u_range.x, u_range.y, k / (u_bands - 1.0));
  } else {
    g = mix(u_range.x, u_range.y, clamp((p.x - u_ramp.x) / (u_ramp.y - u_ramp.x), 0.0, 1.0));
  }
  o_colour = vec4(vec3(g), 1.0);
}
