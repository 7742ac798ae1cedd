// Lines over a mesh: its wireframe, or its normals drawn as short strokes.
in vec3 a_position;

uniform mat4 u_modelView;
uniform mat4 u_projection;

void main() {
  gl_Position = u_projection * (u_modelView * vec4(a_position, 1.0));
}
