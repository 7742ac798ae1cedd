// For `npm run bench` only, never shipped: bench-bare.frag with the guards the lab's own shader
// keeps (a zero-length normal, a NaN anywhere, a lobe base a rounding error above 1, n < 0,
// the n → 0⁺ limit, n = ∞ at the peak, values beyond 0..1 in a float target). Still grey
// scalars: the difference to the lab's program is then its colour (RGB) arithmetic.
in vec3 v_normalView;

uniform vec3 u_lightDir;
uniform float u_kd;
uniform float u_ks;
uniform float u_shininess;

out vec4 o_colour;

void main() {
  float len2 = dot(v_normalView, v_normalView);
  vec3 N = len2 > 0.0 ? v_normalView * inversesqrt(len2) : vec3(0.0, 0.0, 1.0);
  float NoL = dot(N, u_lightDir);
  float base = clamp(2.0 * NoL * N.z - u_lightDir.z, 0.0, 1.0);
  float lobe = exp2(u_shininess * log2(base));
  float s = NoL > 0.0 && u_shininess >= 0.0 && base > 0.0 ? (base < 1.0 ? lobe : 1.0) : 0.0;
  float c = u_kd * (NoL > 0.0 ? NoL : 0.0) + u_ks * s;
  c = isnan(c) ? 0.0 : c;
  o_colour = vec4(vec3(clamp(c, 0.0, 1.0)), 1.0);
}
