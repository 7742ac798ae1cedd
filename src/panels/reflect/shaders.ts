/** The reflection panel's programs and the chunks they include, imported with its code (see surface-shaders.ts). */
export const REFLECT_SHADERS = import.meta.glob(
  [
    '../../../shaders/programs/reflect.vert',
    '../../../shaders/programs/reflect.frag',
    '../../../shaders/programs/reflect-arrow.frag',
    '../../../shaders/programs/reflect-probe.vert',
    '../../../shaders/chunks/common.glsl',
    '../../../shaders/chunks/fp16.glsl',
    '../../../shaders/chunks/lobe.glsl',
    '../../../shaders/chunks/encode.glsl',
  ],
  { eager: true, query: '?raw', import: 'default' },
) as Record<string, string>;
