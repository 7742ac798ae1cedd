// A mesh for cool-to-warm shading: the normal goes to the fragment shader in view space.
in vec3 a_position;
in vec3 a_normal;

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;   // inverse transpose of the model-view's upper 3×3

out vec3 v_normalView;

void main() {
  v_normalView = u_normalMatrix * a_normal;
  gl_Position = u_projection * (u_modelView * vec4(a_position, 1.0));
}
