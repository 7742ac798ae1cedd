// The lit surface of the reflect panel's 3D view: Lambert plus Phong's (v·r)^n (slide 68), r from slides 69–72.
//
// N comes in as the application gives it. The formula below is only right for unit N: with
// |N| ≠ 1 you get the wrong R (and a too bright or too dark n·l), which the panel's |N|
// slider shows on purpose. In your own shaders: N = normalize(N) first.
#include <common>
#include <lobe>
#include <encode>

uniform vec3 u_N;          // the surface normal, as given (flat surface: one normal)
uniform vec3 u_L;          // toward the light, unit length (a directional light)
uniform vec3 u_eye;        // the viewer's position, world space
uniform vec3 u_kd;
uniform float u_ks;
#if defined(REFLECT_PROBE_UNORM)
uniform float u_probeScale;   // largest |component| the 8-bit probe encodes
#endif

in vec3 v_posWorld;

out vec4 o_colour;

void main() {
  vec3 N = u_N;
  vec3 L = u_L;
  vec3 V = normalize(u_eye - v_posWorld);   // toward the eye, from this point

  // GLSL's reflect(I, N) = I − 2(N·I)N wants the incident direction I, pointing AT the
  // surface. L points away from it, toward the light, so pass −L:
  //   reflect(−L, N) = −L + 2(N·L)N = 2N(N·L) − L = R.
  vec3 R = reflect(-L, N);

  float NoL = dot(N, L);
  float RoV = dot(R, V);
  float lobe = NoL > 0.0 ? specularLobe(RoV, u_shininess) : 0.0;   // no highlight from below

#if defined(REFLECT_PROBE)
  // read back by the panel: pixel 0 holds R and (v·r)^n, pixel 1 holds V and v·r
  vec4 probe = gl_FragCoord.x < 1.0 ? vec4(R, lobe) : vec4(V, RoV);
#if defined(REFLECT_PROBE_UNORM)
  o_colour = 0.5 + 0.5 * probe / u_probeScale;
#else
  o_colour = probe;
#endif
#else
  vec3 c = u_kd * max(NoL, 0.0) + u_ks * lobe;
  o_colour = vec4(encodeColour(c), 1.0);
#endif
}
