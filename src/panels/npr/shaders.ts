/** The NPR panel's own programs (beyond the lit surface), imported with its code (see surface-shaders.ts). */
export const NPR_SHADERS = import.meta.glob(
  [
    '../../../shaders/programs/gooch.vert',
    '../../../shaders/programs/gooch.frag',
    '../../../shaders/programs/edges.vert',
    '../../../shaders/programs/edges.frag',
    '../../../shaders/chunks/common.glsl',
    '../../../shaders/chunks/fp16.glsl',
    '../../../shaders/chunks/gooch.glsl',
    '../../../shaders/chunks/encode.glsl',
  ],
  { eager: true, query: '?raw', import: 'default' },
) as Record<string, string>;
