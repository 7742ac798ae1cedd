// For `npm run bench` only, never shipped: the least per-pixel Phong can do for the benchmark's
// scene (one directional light, orthographic view so v = +z, a grey material as two scalars)
// and none of the lab's guards. What a lit fragment costs on this GPU when it does nothing else.
in vec3 v_normalView;

uniform vec3 u_lightDir;
uniform float u_kd;
uniform float u_ks;
uniform float u_shininess;

out vec4 o_colour;

void main() {
  vec3 N = normalize(v_normalView);
  float NoL = dot(N, u_lightDir);
  float RoV = 2.0 * NoL * N.z - u_lightDir.z;   // r·v with r = 2n(n·l) − l and v = (0, 0, 1)
  float s = NoL > 0.0 && RoV > 0.0 ? exp2(u_shininess * log2(RoV)) : 0.0;
  o_colour = vec4(vec3(u_kd * max(NoL, 0.0) + u_ks * s), 1.0);
}
