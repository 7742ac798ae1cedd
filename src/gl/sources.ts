import { includesOf } from '../shaderlib/preprocess.ts';

/**
 * GLSL sources under shaders/, each its own lazily loaded module: a panel downloads only the
 * chunks its programs include.
 */
const loaders = import.meta.glob('../../shaders/**/*.{glsl,vert,frag}', { query: '?raw', import: 'default' }) as Record<string, () => Promise<string>>;

const cache = new Map<string, string>();

function keyOf(path: string): string {
  return path.replace(/^\.\.\/\.\.\/shaders\//, '');
}

const byName = new Map(Object.entries(loaders).map(([path, load]) => [keyOf(path), load]));

/** Load an entry chunk and everything it includes, transitively. */
export async function loadChunks(entries: readonly string[]): Promise<void> {
  const pending = [...entries];
  while (pending.length) {
    const name = pending.pop()!;
    if (cache.has(name)) continue;
    const load = byName.get(name);
    if (!load) continue; // reported by the assembler as a missing chunk, with its includer
    const src = await load();
    cache.set(name, src);
    pending.push(...includesOf(src));
  }
}

/** The source of a loaded chunk by name ("chunks/lambert.glsl"), or undefined. */
export function chunkSource(name: string): string | undefined {
  return cache.get(name);
}

/** Test and error-injection hook: replace a chunk's text for later compiles. */
export function overrideChunk(name: string, source: string): void {
  cache.set(name, source);
}
