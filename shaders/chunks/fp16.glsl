// FP(x): what a phone GPU's mediump (fp16) would keep of x. SwiftShader computes mediump at
// full float, so the lab rounds each intermediate through a half float to show the difference.
#if defined(USE_FP16)
float fp16(float x) {
  // packHalf2x16 leaves values beyond fp16's range undefined (SwiftShader returns NaN); fp16
  // arithmetic rounds them to ±infinity (65520 is the first value that rounds up)
  if (abs(x) >= 65520.0) return uintBitsToFloat(x > 0.0 ? 0x7f800000u : 0xff800000u);
  return unpackHalf2x16(packHalf2x16(vec2(x, 0.0))).x;
}
vec3 fp16(vec3 v) { return vec3(fp16(v.x), fp16(v.y), fp16(v.z)); }
#define FP(x) fp16(x)
#else
#define FP(x) (x)
#endif
