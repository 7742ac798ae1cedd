import { provideChunks } from '../../gl/sources.ts';
import { SURFACE_SHADERS } from '../surface-shaders.ts';
/** The accuracy scene's programs beyond the lit surface and the exact sphere (the reference): the benchmark's fill. */
import ACCURACY_SHADERS from 'virtual:glsl/programs/fill.vert,programs/fill.frag';

/** Make the accuracy scene's sources available to the assembler (the panel and the benchmark page). */
export function provideAccuracyShaders(): void {
  provideChunks(SURFACE_SHADERS);
  provideChunks(ACCURACY_SHADERS);
}
