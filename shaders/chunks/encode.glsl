// From lighting value to displayed colour. Matches encodeColour() in src/model/encode.ts:
// values are written as computed (clamped to 0..1), negative light (clamp off) is drawn in a
// false colour, and display gamma 2.2 is applied only when the scene asks for it.
const vec3 NEGATIVE_COLOUR = vec3(0.0, 0.5, 1.0);

vec3 encodeColour(vec3 value) {
  // a NaN channel (a formula without a guard upstream) is shown as 0, never written out:
  // clamp() of NaN is undefined in GLSL
  vec3 c = mix(value, vec3(0.0), isnan(value));
  vec3 outColour = clamp(c, 0.0, 1.0);
#if defined(USE_SIGNED_LIGHT)
  float m = -min(min(c.r, c.g), min(c.b, 0.0));
  if (m > 0.0) outColour = NEGATIVE_COLOUR * min(m, 1.0);
#endif
#if defined(USE_GAMMA)
  outColour = pow(outColour, vec3(1.0 / 2.2));
#endif
  return outColour;
}
