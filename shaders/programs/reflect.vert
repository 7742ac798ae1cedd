// The reflect panel's 3D view: a surface patch, arrows and markers, placed in world space.
in vec3 a_position;
in vec3 a_normal;

uniform mat4 u_model;
uniform mat4 u_viewProjection;
uniform mat3 u_normalMatrix;   // inverse transpose of the model's upper 3×3

out vec3 v_posWorld;
out vec3 v_normalWorld;

void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  v_posWorld = w.xyz;
  v_normalWorld = u_normalMatrix * a_normal;
  gl_Position = u_viewProjection * w;
}
