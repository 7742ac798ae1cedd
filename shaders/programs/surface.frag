// A lit mesh. With Phong shading the interpolated normal is renormalised and lit per pixel.
#include <common>
#if SHADING_FREQUENCY == SHADING_PHONG
#include <lights>
#endif
#include <encode>

in vec3 v_posView;
in vec3 v_normalView;
#if SHADING_FREQUENCY == SHADING_GOURAUD
in vec3 v_colour;
#elif SHADING_FREQUENCY == SHADING_FLAT
flat in vec3 v_colour;
#endif

out vec4 o_colour;

void main() {
#if SHADING_FREQUENCY == SHADING_PHONG
  // interpolation shortens normals: renormalise, or the highlight fades between vertices
  float len2 = dot(v_normalView, v_normalView);
  vec3 N = len2 > 0.0 ? v_normalView * inversesqrt(len2) : vec3(0.0, 0.0, 1.0);
  vec3 c = shadeSurface(N, v_posView);
#else
  vec3 c = v_colour;
#endif
  o_colour = vec4(encodeColour(c), 1.0);
}
