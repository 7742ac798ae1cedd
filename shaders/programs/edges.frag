// One colour per kind of edge.
uniform vec3 u_edgeColours[3];  // silhouette, crease, boundary

flat in int v_kind;

out vec4 o_colour;

void main() {
  o_colour = vec4(u_edgeColours[v_kind], 1.0);
}
