// Lambert's cosine law, slide 56: the diffuse factor for n·l.
// Matches lambertDiffuse() in src/model/lambert.ts.
float lambertTerm(float NoL) {
#if defined(USE_SIGNED_LIGHT)
  return NoL;              // clamp off: light from behind is negative (slide 57)
#else
  return max(NoL, 0.0);    // a surface facing away from the light receives none
#endif
}
