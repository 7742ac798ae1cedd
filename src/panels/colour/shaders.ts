/** The colour panel's program, imported with its code (see surface-shaders.ts). */
export const COLOUR_SHADERS = import.meta.glob(['../../../shaders/programs/fullscreen.vert', '../../../shaders/programs/monitor.frag'], { eager: true, query: '?raw', import: 'default' }) as Record<string, string>;
