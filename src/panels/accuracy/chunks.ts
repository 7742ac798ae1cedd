import { loadChunks } from '../../gl/sources.ts';

/**
 * Every GLSL file the surface, exact-sphere and fill programs include, transitively. Each is its
 * own lazily loaded module; asking for all of them at once loads them in parallel instead of one
 * include level after another (loadChunks still follows any include missing here).
 */
export const ACCURACY_CHUNKS = [
  'programs/surface.vert',
  'programs/surface.frag',
  'programs/exact-sphere.vert',
  'programs/exact-sphere.frag',
  'programs/fill.vert',
  'programs/fill.frag',
  'chunks/common.glsl',
  'chunks/fp16.glsl',
  'chunks/lights.glsl',
  'chunks/lambert.glsl',
  'chunks/phong.glsl',
  'chunks/blinn.glsl',
  'chunks/lobe.glsl',
  'chunks/encode.glsl',
] as const;

export function loadAccuracyChunks(names: readonly string[] = ACCURACY_CHUNKS): Promise<void> {
  return Promise.all(names.map((n) => loadChunks([n]))).then(() => undefined);
}
