// Lambert's cosine law, slide 56: the diffuse factor for n·l.
// Matches lambertDiffuse() in src/model/lambert.ts.
float lambertTerm(float NoL) {
#if defined(USE_SIGNED_LIGHT)
  return NoL;              // clamp off: light from behind is negative (slide 57)
#else
  // a surface facing away from the light receives none; written as a comparison so that a
  // NaN (a normal with no direction) also gives 0: max(NaN, 0.0) is undefined in GLSL
  return NoL > 0.0 ? NoL : 0.0;
#endif
}
