/**
 * The GLSL sources the assembler reads, by name ("chunks/lambert.glsl"). A panel brings its own
 * with its code: `src/panels/<id>/shaders.ts` imports exactly the files its programs use, with
 * their includes, so they arrive in the panel's chunk instead of in a second round of requests
 * after it (tests/unit/panel-shaders.test.ts checks that each list is closed under #include).
 */
const cache = new Map<string, string>();

/** "chunks/lambert.glsl" from an import path such as "../../../shaders/chunks/lambert.glsl". */
export function chunkName(path: string): string {
  return path.replace(/^(\.\.\/)+shaders\//, '');
}

/**
 * Make sources available to the assembler: `modules` as `import.meta.glob(…, { eager: true,
 * query: '?raw', import: 'default' })` returns them. A chunk already there (an override) stays.
 */
export function provideChunks(modules: Record<string, string>): void {
  for (const [path, src] of Object.entries(modules)) if (!cache.has(chunkName(path))) cache.set(chunkName(path), src);
}

/** The source of a provided chunk by name ("chunks/lambert.glsl"), or undefined. */
export function chunkSource(name: string): string | undefined {
  return cache.get(name);
}

/** Test and error-injection hook: replace a chunk's text for later compiles. */
export function overrideChunk(name: string, source: string): void {
  cache.set(name, source);
}
