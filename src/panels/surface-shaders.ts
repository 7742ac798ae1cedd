/**
 * The lit-surface program (programs/surface.*), the exact sphere (programs/exact-sphere.*) and every chunk it includes, imported with the
 * code of the panels that draw it (lambert, phong, lights, mach, accuracy): one shared module, so
 * the text is downloaded once and never in a second round of requests after the panel's code.
 * tests/unit/panel-shaders.test.ts checks that the list is closed under #include.
 */
export const SURFACE_SHADERS = import.meta.glob(
  [
    '../../shaders/programs/surface.vert',
    '../../shaders/programs/surface.frag',
    '../../shaders/programs/exact-sphere.vert',
    '../../shaders/programs/exact-sphere.frag',
    '../../shaders/chunks/common.glsl',
    '../../shaders/chunks/fp16.glsl',
    '../../shaders/chunks/lights.glsl',
    '../../shaders/chunks/lambert.glsl',
    '../../shaders/chunks/phong.glsl',
    '../../shaders/chunks/blinn.glsl',
    '../../shaders/chunks/lobe.glsl',
    '../../shaders/chunks/encode.glsl',
  ],
  { eager: true, query: '?raw', import: 'default' },
) as Record<string, string>;
