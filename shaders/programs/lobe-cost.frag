// Test-only (tests/browser/numerics-cost.test.ts): the cost of the robust lobe beside plain
// pow. Every pixel evaluates LOBE_ITER lobes for slightly different view directions.
// LOBE_VARIANT: 0 = the loop without a lobe (baseline), 1 = plain pow (specularTerm of
// phong.glsl), 2 = robustPhongLobe (robust.glsl).
#include <common>
#include <lights>
#include <robust>

uniform float u_sqrtShininess;
out vec4 o_value;

void main() {
  vec2 p = gl_FragCoord.xy / 256.0 - 0.5;
  vec3 N = vec3(0.0, 0.0, 1.0);
  vec3 L = normalize(vec3(0.3, 0.0, 1.0));
  float acc = 0.0;
  for (int k = 0; k < LOBE_ITER; k++) {
    vec3 V = normalize(vec3(-0.3 + p.x * 0.05 + float(k) * 1e-4, p.y * 0.05, 1.0));
#if LOBE_VARIANT == 0
    acc += V.x;
#elif LOBE_VARIANT == 1
    acc += specularTerm(N, V, L);
#else
    acc += anglePhongLobe(N, V, L, u_sqrtShininess);
#endif
  }
  o_value = vec4(acc / float(LOBE_ITER), 0.0, 0.0, 1.0);
}
