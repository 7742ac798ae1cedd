import { provideChunks } from '../../gl/sources.ts';
import { SURFACE_SHADERS } from '../surface-shaders.ts';

/**
 * The accuracy scene's programs beyond the lit surface: the exact sphere (the reference) and the
 * benchmark's fill, with the panel's code (see surface-shaders.ts).
 */
export const ACCURACY_SHADERS = import.meta.glob(['../../../shaders/programs/fill.vert', '../../../shaders/programs/fill.frag'], {
  eager: true,
  query: '?raw',
  import: 'default',
}) as Record<string, string>;

/** Make the accuracy scene's sources available to the assembler (the panel and the benchmark page). */
export function provideAccuracyShaders(): void {
  provideChunks(SURFACE_SHADERS);
  provideChunks(ACCURACY_SHADERS);
}
