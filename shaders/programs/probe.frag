// Test-only (tests/numerics): evaluates one chunk function per pixel for inputs given as
// uniforms and writes the raw floats to an RGBA32F target. Op numbers match OPS in
// tests/numerics/cases.ts.
#include <common>
#include <lights>
#include <robust>
#include <spot>
#include <encode>

uniform int u_op;
uniform vec4 u_a;
uniform vec4 u_b;
uniform vec4 u_c;
uniform vec4 u_d;
uniform mat3 u_mat;

out vec4 o_value;

void main() {
  vec3 N = u_a.xyz, V = u_b.xyz, L = u_c.xyz;
  vec4 r = vec4(0.0);
  if (u_op == 0) {            // lobe: specularLobe(c, n)
    r.x = specularLobe(u_a.x, u_a.y);
  } else if (u_op == 1) {     // term: specularTerm(N, V, L) of the program's SPECULAR_MODEL
    r.x = specularTerm(N, V, L);
  } else if (u_op == 2) {     // robust: robust lobe of the program's model, √n in u_d.x
#if SPECULAR_MODEL == SPECULAR_BLINN
    r.x = angleBlinnLobe(N, V, L, u_d.x);
#else
    r.x = anglePhongLobe(N, V, L, u_d.x);
#endif
  } else if (u_op == 3) {     // nol: lambertTerm(n·l)
    r.x = lambertTerm(FP(dot(N, L)));
  } else if (u_op == 4) {     // atten: attenuationFactor((k_c, k_l, k_q), r)
    r.x = attenuationFactor(u_b.xyz, u_a.x);
  } else if (u_op == 5) {     // spot: spotFactorGuarded(cos α, cos cutoff, e)
#if defined(PROBE_CHUNK_SPOT)
    r.x = spotFactor(u_a.x, u_a.y, u_a.z);         // lights.glsl's own, where it has one
#else
    r.x = spotFactorGuarded(u_a.x, u_a.y, u_a.z);
#endif
  } else if (u_op == 6) {     // softEdge(e0, e1, x)
    r.x = softEdge(u_a.x, u_a.y, u_a.z);
  } else if (u_op == 7) {     // shade: shadeSurface(N, posView), one point light
    r.xyz = shadeSurface(N, V);
  } else if (u_op == 8) {     // safeNormalize(v, 0)
    r.xyz = safeNormalize(N, vec3(0.0));
  } else if (u_op == 9) {     // the plain mediump normalise: does FP(v·v) overflow? (1 = yes;
    r.x = isFiniteFloat(FP(dot(N, N))) ? 0.0 : 1.0;   // inversesqrt(∞) then gives 0 or NaN)
  } else if (u_op == 10) {    // interp: the term at the normal mix(n0, n1, t); u_b.w: renormalise
    vec3 Ni = mix(u_a.xyz, u_b.xyz, u_a.w);
    if (u_b.w > 0.5) Ni = safeNormalize(Ni, vec3(0.0));
    r.x = specularTerm(Ni, u_d.xyz, L);
    r.y = lambertTerm(FP(dot(Ni, L)));
  } else if (u_op == 11) {    // normal matrix: cos between the transformed normal and tangent
    vec3 n = safeNormalize(u_mat * N, vec3(0.0));
    vec3 t = safeNormalize(V * u_d.xyz, vec3(0.0));   // V: the tangent, u_d: the scale
    r.x = dot(n, t);
  } else if (u_op == 12) {    // encodeColour(c)
    r.xyz = encodeColour(N);
  } else if (u_op == 13) {    // cappedAttenuationFactor((k_c, k_l, k_q), r)
    r.x = cappedAttenuationFactor(u_b.xyz, u_a.x);
  }
  o_value = r;
}
