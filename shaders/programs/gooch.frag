// Cool-to-warm shading per pixel (slide 105): the interpolated normal is renormalised,
// n·l taken as it is (no clamp), and the warm weight blends the cool colour into the warm one.
#include <common>
#include <gooch>
#include <encode>

in vec3 v_normalView;

uniform vec3 u_lightDirView;   // toward the light, unit length
uniform vec3 u_coolColour;
uniform vec3 u_warmColour;

out vec4 o_colour;

void main() {
  float len2 = dot(v_normalView, v_normalView);
  vec3 N = len2 > 0.0 ? v_normalView * inversesqrt(len2) : vec3(0.0, 0.0, 1.0);
  float NoL = dot(N, u_lightDirView);
  o_colour = vec4(encodeColour(coolToWarm(NoL, u_coolColour, u_warmColour)), 1.0);
}
