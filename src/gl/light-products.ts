/**
 * Light × material colour, channel by channel, for the lit-surface shader's LightProduct
 * uniforms (shaders/chunks/lights.glsl). Each channel is rounded as the GPU rounds its own
 * float multiply (both factors to float32, the product to float32), so the shader sees the
 * bits it would have computed itself, once per draw instead of once per pixel.
 */
export function lightProduct(light: readonly number[], material: readonly number[]): [number, number, number] {
  const f = Math.fround;
  return [f(f(light[0]!) * f(material[0]!)), f(f(light[1]!) * f(material[1]!)), f(f(light[2]!) * f(material[2]!))];
}
