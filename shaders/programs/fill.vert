// The floor of the benchmark: the same triangles as the lit sphere, transformed and nothing else.
#include <common>

in vec3 a_position;

uniform mat4 u_modelView;
uniform mat4 u_projection;

void main() {
  gl_Position = u_projection * (u_modelView * vec4(a_position, 1.0));
}
