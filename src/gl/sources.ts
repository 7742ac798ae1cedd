/**
 * The GLSL sources the assembler reads, by name ("chunks/lambert.glsl"). A panel brings its own
 * with its code: it names its programs in an `import … from 'virtual:glsl/programs/…'`, and the
 * build adds every chunk they include (scripts/glsl-closure.ts), so they arrive in the panel's
 * chunk instead of in a second round of requests after it.
 */
const cache = new Map<string, string>();

/**
 * Make sources available to the assembler: a record by chunk name, as a `virtual:glsl/…` import
 * gives it. A chunk already there (an override) stays.
 */
export function provideChunks(sources: Readonly<Record<string, string>>): void {
  for (const [name, src] of Object.entries(sources)) if (!cache.has(name)) cache.set(name, src);
}

/** The source of a provided chunk by name ("chunks/lambert.glsl"), or undefined. */
export function chunkSource(name: string): string | undefined {
  return cache.get(name);
}

/** Test and error-injection hook: replace a chunk's text for later compiles. */
export function overrideChunk(name: string, source: string): void {
  cache.set(name, source);
}
