// Triangles with a colour per vertex, interpolated across each face (Gouraud's scheme with
// the lighting already done): positions are given in clip space.
in vec3 a_position;
layout(location = 1) in vec3 a_colour;

out vec3 v_colour;

void main() {
  v_colour = a_colour;
  gl_Position = vec4(a_position, 1.0);
}
