// The true unit sphere seen by a perspective eye (#/lights's two cameras), drawn with no
// triangles: each pixel casts the ray from the eye through its centre, finds where it meets the
// sphere and lights the exact normal there in highp, as the probe does (shadePixel() in
// src/panels/lights/model.ts, with shade() of src/model/lighting.ts). The orthographic twin of
// #/lambert, #/phong and #/accuracy is programs/exact-sphere.frag; both use exact-sphere.vert.
#include <common>
#include <lights>
#include <encode>

uniform vec2 u_viewport;     // drawing-buffer size in pixels
uniform vec2 u_ndcToView;    // the ray's slope per NDC unit at z = −1: (tan(fovy/2) · aspect, tan(fovy/2))
uniform vec3 u_sphereCentre; // the unit sphere's centre in view space (the eye is at the origin)

out vec4 o_colour;

void main() {
  vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
  vec3 dir = normalize(vec3(ndc * u_ndcToView, -1.0));
  // |t d − C|² = 1, a quadratic in t: t² − 2 b t + C·C − 1 = 0 with b = d·C (|d| = 1)
  vec3 C = u_sphereCentre;
  float b = dot(dir, C);
  float disc = b * b - (dot(C, C) - 1.0);
  if (disc < 0.0) discard;            // the ray misses: background
  float t = b - sqrt(disc);           // the nearer hit
  if (t <= 0.0) discard;              // the eye is inside the sphere or past it: nothing in front
  vec3 P = t * dir;
  vec3 N = normalize(P - C);
  o_colour = vec4(encodeColour(shadeSurface(N, P)), 1.0);
}
