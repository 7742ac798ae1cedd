import { provideChunks } from '../../gl/sources.ts';
import { SURFACE_SHADERS } from '../surface-shaders.ts';
/**
 * The accuracy scene's program beyond the lit surface and the exact sphere (the reference): the
 * error image. A file of its own: as a branch of exact-sphere.frag it cost every lit-sphere
 * panel 176 B gzip, and the ray it shares with the reference (chunks/exact-sphere.glsl) 75 B.
 * The benchmark's fill comes with bench/lab.ts, not with the panel.
 */
import ACCURACY_SHADERS from 'virtual:glsl/programs/error-image.frag';

/** Make the accuracy scene's sources available to the assembler (the panel and the benchmark page). */
export function provideAccuracyShaders(): void {
  provideChunks(SURFACE_SHADERS);
  provideChunks(ACCURACY_SHADERS);
}
