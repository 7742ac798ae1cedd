import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'puppeteer';
import type { Frame } from './harness.ts';
import { decodePng, encodePng } from './png.ts';

export const GOLDEN_DIR = resolve(import.meta.dirname, '../golden');
const OUT_DIR = resolve(import.meta.dirname, '../.out');

export interface GoldenMeta {
  browser: string;
  renderer: string;
  width: number;
  height: number;
}

const infoCache = new WeakMap<Page, { browser: string; renderer: string }>();

/** Browser version and WebGL renderer (once per page: each probe costs a WebGL context). */
export async function rendererInfo(page: Page): Promise<{ browser: string; renderer: string }> {
  const known = infoCache.get(page);
  if (known) return known;
  const info = await probeRenderer(page);
  infoCache.set(page, info);
  return info;
}

async function probeRenderer(page: Page): Promise<{ browser: string; renderer: string }> {
  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const ext = gl?.getExtension('WEBGL_debug_renderer_info');
    return gl && ext ? String(gl.getParameter(ext.UNMASKED_RENDERER_WEBGL)) : 'none';
  });
  return { browser: await page.browser().version(), renderer };
}

export interface GoldenResult {
  /** largest difference of any channel */
  maxDiff: number;
  /** pixels with a channel more than 1 level away */
  badPixels: number;
  message: string;
}

/**
 * Compare a frame with tests/golden/<name>.png: at most 1 level per channel, 0 pixels beyond.
 * UPDATE_GOLDENS=1 (npm run test:golden) writes the frame and its metadata instead. A missing
 * golden is a failure, never a silent pass. On a mismatch the actual frame and a diff image are
 * written to tests/.out/.
 */
export async function compareGolden(page: Page, name: string, frame: Frame): Promise<GoldenResult> {
  const png = resolve(GOLDEN_DIR, `${name}.png`);
  const metaPath = resolve(GOLDEN_DIR, `${name}.json`);
  const info = await rendererInfo(page);
  if (process.env.UPDATE_GOLDENS === '1') {
    mkdirSync(GOLDEN_DIR, { recursive: true });
    writeFileSync(png, encodePng(frame.width, frame.height, frame.data));
    const meta: GoldenMeta = { ...info, width: frame.width, height: frame.height };
    writeFileSync(metaPath, JSON.stringify(meta, null, 2) + '\n');
    return { maxDiff: 0, badPixels: 0, message: `wrote golden ${name}` };
  }
  if (!existsSync(png) || !existsSync(metaPath)) {
    return { maxDiff: 255, badPixels: frame.width * frame.height, message: `golden ${name} is missing: run \`npm run test:golden\` and commit tests/golden/${name}.png` };
  }
  const meta = JSON.parse(readFileSync(metaPath, 'utf8')) as GoldenMeta;
  const g = decodePng(readFileSync(png));
  if (g.width !== frame.width || g.height !== frame.height) {
    return { maxDiff: 255, badPixels: frame.width * frame.height, message: `golden ${name} is ${g.width}×${g.height}, the frame is ${frame.width}×${frame.height}` };
  }
  let maxDiff = 0, badPixels = 0;
  const diff = new Uint8Array(frame.data.length);
  for (let i = 0; i < frame.data.length; i += 4) {
    let m = 0;
    for (let c = 0; c < 4; c++) m = Math.max(m, Math.abs(frame.data[i + c]! - g.data[i + c]!));
    maxDiff = Math.max(maxDiff, m);
    if (m > 1) badPixels++;
    diff[i] = m > 1 ? 255 : 0;
    diff[i + 1] = m === 1 ? 128 : 0;
    diff[i + 3] = 255;
  }
  let message = `golden ${name}: max diff ${maxDiff}, ${badPixels} pixels beyond 1`;
  if (badPixels > 0) {
    mkdirSync(OUT_DIR, { recursive: true });
    writeFileSync(resolve(OUT_DIR, `${name}.actual.png`), encodePng(frame.width, frame.height, frame.data));
    writeFileSync(resolve(OUT_DIR, `${name}.diff.png`), encodePng(frame.width, frame.height, diff));
    if (meta.browser !== info.browser || meta.renderer !== info.renderer) {
      message += ` (golden made with ${meta.browser} / ${meta.renderer}, this is ${info.browser} / ${info.renderer}: re-bless deliberately with npm run test:golden)`;
    }
  }
  return { maxDiff, badPixels, message };
}

/**
 * A golden of an SVG diagram's markup (tests/golden/<name>.svg): the geometry and labels it
 * draws, numbers rounded to 0.01 and generated ids renumbered. Screenshots of SVG in this
 * Chromium differ by an anti-aliased pixel or two between identical runs; the markup does not.
 * UPDATE_GOLDENS=1 writes it; a missing golden fails.
 */
export function compareMarkupGolden(name: string, markup: string): { equal: boolean; message: string } {
  const ids = new Map<string, string>();
  const norm = markup
    .replace(/\bid="([^"]+)"/g, (_m, id: string) => {
      if (!ids.has(id)) ids.set(id, `id${ids.size}`);
      return `id="${ids.get(id)}"`;
    })
    .replace(/url\(#([^)]+)\)/g, (_m, id: string) => `url(#${ids.get(id) ?? id})`)
    .replace(/-?\d+\.\d+/g, (x) => String(Math.round(Number(x) * 100) / 100))
    .replace(/></g, '>\n<');
  const file = resolve(GOLDEN_DIR, `${name}.svg`);
  if (process.env.UPDATE_GOLDENS === '1') {
    mkdirSync(GOLDEN_DIR, { recursive: true });
    writeFileSync(file, norm + '\n');
    return { equal: true, message: `wrote golden ${name}.svg` };
  }
  if (!existsSync(file)) return { equal: false, message: `golden ${name}.svg is missing: run \`npm run test:golden\`` };
  const want = readFileSync(file, 'utf8').replace(/\n$/, '');
  if (want === norm) return { equal: true, message: `golden ${name}.svg: equal` };
  const a = want.split('\n'), b = norm.split('\n');
  const i = a.findIndex((l, k) => l !== b[k]);
  mkdirSync(OUT_DIR, { recursive: true });
  writeFileSync(resolve(OUT_DIR, `${name}.actual.svg`), norm + '\n');
  return { equal: false, message: `golden ${name}.svg differs first at line ${i + 1}: want ${a[i]?.slice(0, 160)} got ${b[i]?.slice(0, 160)}` };
}
