// #/accuracy's error image, on the GPU: at each pixel, a method's picture (u_method, the size of
// the target, one texel a pixel) against the exact sphere (chunks/exact-sphere.glsl). One float
// a pixel, for an R32F target: the largest of |method − exact| over r, g, b where both cover the
// pixel, −2 where only one does (the silhouette), −1 where neither does. The CPU then reads a
// quarter of one RGBA picture instead of two whole ones; errorCodes() in
// src/panels/accuracy/metrics.ts does the same from two read-back pictures.
#include <common>
#include <lights>
#include <encode>
#include <exact-sphere>

uniform highp sampler2D u_method; // RGBA32F: the method's colour, alpha 1 where it covers the pixel

out vec4 o_error;

void main() {
  vec3 exact;
  bool hit = exactSphere(exact);
  vec4 m = texelFetch(u_method, ivec2(gl_FragCoord.xy), 0);
  bool covered = m.a > 0.5;
  vec3 d = abs(m.rgb - exact);
  o_error = vec4(hit && covered ? max(d.r, max(d.g, d.b)) : (hit || covered ? -2.0 : -1.0), 0.0, 0.0, 1.0);
}
