// The arrows and markers of the reflect panel's 3D view: a flat colour, shaded a little by
// how squarely each part faces the camera so that the shapes read as 3D. Not lighting: these
// are labels for the vectors L, N, R and V.
uniform vec3 u_colour;
uniform vec3 u_cameraPos;

in vec3 v_posWorld;
in vec3 v_normalWorld;

out vec4 o_colour;

void main() {
  float len2 = dot(v_normalWorld, v_normalWorld);
  vec3 n = len2 > 0.0 ? v_normalWorld * inversesqrt(len2) : vec3(0.0, 0.0, 1.0);
  float facing = abs(dot(n, normalize(u_cameraPos - v_posWorld)));
  o_colour = vec4(u_colour * (0.5 + 0.5 * facing), 1.0);
}
