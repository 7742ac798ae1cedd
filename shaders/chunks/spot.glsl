// A spot light's factor, slide 41 and OpenGL's GL_SPOT_CUTOFF / GL_SPOT_EXPONENT, with its
// edge cases defined. Matches spotFactor() in src/model/lights.ts and softEdge() in
// src/model/robust.ts.
//
// cosCutoff comes from the CPU, computed in double with cos 90° = 0 exactly: cos(radians(90.0))
// in single precision is −4.4e-8, which lets light through just behind the spot's plane.
// cosCutoff ≤ −1 means no cone (a point light, cutoff 180°).
float spotFactorGuarded(float cosAlpha, float cosCutoff, float e) {
  if (cosCutoff <= -1.0) return 1.0;
  float c = clamp(cosAlpha, -1.0, 1.0);
  if (!(c >= cosCutoff)) return 0.0;   // outside the cone (NaN too)
  if (e == 0.0) return 1.0;            // uniform inside the cone: never pow(0, 0)
  if (c <= 0.0) return 0.0;            // pow of a negative base is undefined
  return exp2(e * log2(c));
}

// smoothstep(e0, e1, x) with e0 < e1, and a hard step when the edges meet: GLSL leaves
// smoothstep undefined for e0 ≥ e1 (a zero-width soft edge).
float softEdge(float e0, float e1, float x) {
  if (!(e1 > e0)) return x >= e0 ? 1.0 : 0.0;
  return smoothstep(e0, e1, x);
}
