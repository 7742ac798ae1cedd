/** The Mach-band panel's own programs (beyond the lit surface), imported with its code (see surface-shaders.ts). */
export const MACH_SHADERS = import.meta.glob(
  [
    '../../../shaders/programs/lines.vert',
    '../../../shaders/programs/lines.frag',
    '../../../shaders/programs/fullscreen.vert',
    '../../../shaders/programs/stimulus.frag',
    '../../../shaders/programs/plane.vert',
    '../../../shaders/programs/plane.frag',
    '../../../shaders/programs/vcolour.vert',
    '../../../shaders/programs/vcolour.frag',
  ],
  { eager: true, query: '?raw', import: 'default' },
) as Record<string, string>;
