// Cool-to-warm shading, slide 105 (Gooch et al. 1998): k_w = (1 + n·l) / 2, c = k_w c_w + (1 − k_w) c_c.
// n·l is used unclamped, so the side facing away from the light still shows its shape.
// Matches warmWeight() and coolToWarm() in src/model/npr.ts. The paper's colours
// (k_cool = k_blue + α k_d, k_warm = k_yellow + β k_d) are made on the CPU by
// goochPaperColours() and arrive here as the same two uniforms.
float warmWeight(float NoL) {
  return (1.0 + NoL) * 0.5;
}

vec3 coolToWarm(float NoL, vec3 coolColour, vec3 warmColour) {
  float kw = warmWeight(NoL);
  return kw * warmColour + (1.0 - kw) * coolColour;
}
