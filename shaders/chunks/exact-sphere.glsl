// The exact orthographic sphere at this pixel, for programs/exact-sphere.frag (the reference of
// #/lambert, #/phong and #/accuracy) and programs/error-image.frag (#/accuracy's errors).
// Matches referenceShade() in src/panels/accuracy/model.ts (and shade() in src/model/lighting.ts).

uniform vec2 u_viewport;     // drawing-buffer size in pixels
uniform vec2 u_ndcToView;    // view-space units per NDC unit: the inverse of the projection's scale
uniform vec2 u_viewCentre;   // the view-space point at the view's centre (a magnified view); 0 unset

// True where this pixel's view ray hits the unit sphere; `colour` is then the exact normal's
// lit and encoded colour there (black where it misses).
bool exactSphere(out vec3 colour) {
  colour = vec3(0.0);
  // the pixel centre in view space; the orthographic ray starts in front of the sphere and runs along −z
  vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
  vec3 origin = vec3(ndc * u_ndcToView + u_viewCentre, 2.0);
  vec3 dir = vec3(0.0, 0.0, -1.0);
  // |o + t d|² = 1, a quadratic in t: t² + 2 b t + c = 0 with b = o·d, c = o·o − 1 (|d| = 1)
  float b = dot(origin, dir);
  float c = dot(origin, origin) - 1.0;
  float disc = b * b - c;
  if (disc < 0.0) return false;       // the ray misses: background
  float t = -b - sqrt(disc);          // the nearer of the two hits: the side facing the eye
  vec3 P = origin + t * dir;
  vec3 N = normalize(P);              // on the unit sphere centred at the origin, n is the point itself
  colour = encodeColour(shadeSurface(N, P));
  return true;
}
