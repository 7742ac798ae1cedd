/**
 * Each panel imports the GLSL its programs use with its own code (src/panels/<id>/shaders.ts,
 * src/panels/surface-shaders.ts): nothing is fetched later, so a missing file would only show
 * as a compile error in the browser. These checks catch it here: every list is closed under
 * #include, and every program a panel's code names is in what that panel provides.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { chunkName } from '../../src/gl/sources.ts';
import { ACCURACY_SHADERS } from '../../src/panels/accuracy/chunks.ts';
import { COLOUR_SHADERS } from '../../src/panels/colour/shaders.ts';
import { MACH_SHADERS } from '../../src/panels/mach/shaders.ts';
import { NPR_SHADERS } from '../../src/panels/npr/shaders.ts';
import { REFLECT_SHADERS } from '../../src/panels/reflect/shaders.ts';
import { SHADER_TASK_SHADERS } from '../../src/panels/shader/shaders.ts';
import { SURFACE_SHADERS } from '../../src/panels/surface-shaders.ts';
import { includesOf } from '../../src/shaderlib/preprocess.ts';

const PANELS = resolve(import.meta.dirname, '../../src/panels');
const SHADERS_DIR = resolve(import.meta.dirname, '../../shaders');
const RECORDS = { SURFACE_SHADERS, ACCURACY_SHADERS, COLOUR_SHADERS, MACH_SHADERS, NPR_SHADERS, REFLECT_SHADERS, SHADER_TASK_SHADERS } as const;

/** Which records each panel provides, read from its code: provideChunks(NAME) or provideAccuracyShaders(). */
function provided(id: string): Map<string, string> {
  const code = readdirSync(join(PANELS, id)).filter((f) => f.endsWith('.ts')).map((f) => readFileSync(join(PANELS, id, f), 'utf8')).join('\n');
  const names = new Set([...code.matchAll(/provideChunks\((\w+)\)/g)].map((m) => m[1]!));
  const out = new Map<string, string>();
  for (const n of names) {
    const rec = RECORDS[n as keyof typeof RECORDS];
    expect(rec, `${id} provides ${n}, which this test does not know`).toBeDefined();
    for (const [path, src] of Object.entries(rec)) out.set(chunkName(path), src);
  }
  return out;
}

const codeOf = (id: string): string => readdirSync(join(PANELS, id)).filter((f) => f.endsWith('.ts')).map((f) => readFileSync(join(PANELS, id, f), 'utf8')).join('\n');
/** panels with WebGL views; an SVG-only panel (raster) provides and names no shaders */
const ids = readdirSync(PANELS, { withFileTypes: true }).filter((e) => e.isDirectory()).map((e) => e.name).filter((id) => /provideChunks\(|host\.view\(|'programs\//.test(codeOf(id)));

describe('panel shader lists', () => {
  it('are read from shaders/ as they are on disk', () => {
    for (const rec of Object.values(RECORDS)) {
      for (const [path, src] of Object.entries(rec)) expect(src, path).toBe(readFileSync(join(SHADERS_DIR, chunkName(path)), 'utf8'));
    }
  });

  it.each(ids)('%s: every include of what it provides is provided too', (id) => {
    const have = provided(id);
    expect(have.size, `${id} provides no shaders`).toBeGreaterThan(0);
    for (const [name, src] of have) for (const inc of includesOf(src)) expect(have.has(inc), `${name} includes ${inc}, which ${id} does not provide`).toBe(true);
  });

  it.each(ids)('%s: every program its code names is provided', (id) => {
    const have = provided(id);
    const code = readdirSync(join(PANELS, id)).filter((f) => f.endsWith('.ts') && f !== 'shaders.ts' && f !== 'chunks.ts').map((f) => readFileSync(join(PANELS, id, f), 'utf8')).join('\n');
    const named = new Set([...code.matchAll(/'(programs\/[\w-]+\.(?:vert|frag))'/g)].map((m) => m[1]!));
    expect(named.size, `${id} names no programs`).toBeGreaterThan(0);
    for (const n of named) expect(have.has(n), `${id} uses ${n} but does not provide it`).toBe(true);
  });
});
