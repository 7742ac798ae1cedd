// The monitor of slide 27, simulated: each pixel is the intensity a monitor of exponent γ would
// emit, as a fraction of its maximum, written to your screen as is.
//   u_mode 0: a gradient of framebuffer values a = 0..1, left to right.
//             top half raw (the monitor shows a^γ), bottom half corrected (the frame holds
//             a^(1/γ), so the monitor shows (a^(1/γ))^γ = a)
//   u_mode 1: two Lambertian spheres, n·l = cos θ: left raw, right gamma-corrected
uniform vec2 u_size;    // drawing-buffer size, pixels
uniform float u_gamma;  // the monitor's exponent γ, 1..3
uniform int u_mode;

out vec4 o_colour;

float raw(float a) { return pow(a, u_gamma); }
float corrected(float a) { return pow(pow(a, 1.0 / u_gamma), u_gamma); }

void main() {
  vec2 p = gl_FragCoord.xy; // pixel centres: x + 0.5
  if (u_mode == 0) {
    float a = p.x / u_size.x;
    float shown = p.y >= 0.5 * u_size.y ? raw(a) : corrected(a);
    o_colour = vec4(vec3(shown), 1.0);
    return;
  }
  float half_ = 0.5 * u_size.x;
  bool left = p.x < half_;
  vec2 centre = vec2(left ? 0.5 * half_ : 1.5 * half_, 0.5 * u_size.y);
  float radius = 0.45 * min(half_, u_size.y);
  vec2 q = (p - centre) / radius;
  float r2 = dot(q, q);
  if (r2 > 1.0) {
    o_colour = vec4(0.16, 0.17, 0.2, 1.0); // a dark grey, not black: the shadowed side shows against it
    return;
  }
  vec3 n = vec3(q, sqrt(1.0 - r2));
  vec3 l = normalize(vec3(-0.6, 0.5, 0.62)); // toward the light: upper left, in front
  float NoL = max(dot(n, l), 0.0);
  o_colour = vec4(vec3(left ? raw(NoL) : corrected(NoL)), 1.0);
}
