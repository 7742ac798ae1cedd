// The reference: no triangles at all. Each pixel sends its view ray at the true unit sphere,
// finds where it hits, and lights the exact normal there in highp (chunks/exact-sphere.glsl).
// Whatever a tessellated sphere shows that this does not is the error of flat, Gouraud or
// Phong shading.
#include <common>
#include <lights>
#include <encode>
#include <exact-sphere>

out vec4 o_colour;

void main() {
  vec3 exact;
  if (!exactSphere(exact)) discard;
  o_colour = vec4(exact, 1.0);
}
