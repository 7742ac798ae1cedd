import type { Page } from 'puppeteer';

/** mulberry32: a small seeded PRNG, so that a fuzz failure can be replayed from its seed. */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export function pick<T>(r: () => number, xs: readonly T[]): T {
  return xs[Math.floor(r() * xs.length)]!;
}

/** Panel ids as the home page lists them. */
export async function panelIds(page: Page): Promise<string[]> {
  return page.$$eval('.panel-list a[href^="#/"]', (as) => as.map((a) => a.getAttribute('href')!.slice(2)));
}

/** Readouts whose data-value is missing, NaN or infinite. */
export async function badReadouts(page: Page): Promise<string[]> {
  return page.$$eval('[data-readout]', (els) =>
    els
      .filter((e) => !e.closest('[hidden]')) // a hidden readout shows no number
      .map((e) => [e.getAttribute('data-readout') ?? '?', e.getAttribute('data-value')] as const)
      .filter(([, v]) => v === null || !Number.isFinite(Number(v)))
      .map(([n, v]) => `${n}=${v}`),
  );
}

/** Junk that people and fuzzers type into number boxes and addresses. */
export const JUNK = [
  '',
  ' ',
  'abc',
  'NaN',
  'Infinity',
  '-Infinity',
  '1e999',
  '-1e999',
  '1e-999',
  '0x1F',
  '1,5',
  '١٢٣',
  '∞',
  '"><img src=x onerror="window.__pwned=1">',
  '<script>window.__pwned=1</script>',
  "'; window.__pwned=1; '",
  'javascript:window.__pwned=1',
  '${window.__pwned=1}',
  '{{constructor.constructor("window.__pwned=1")()}}',
  '%3Cscript%3Ewindow.__pwned%3D1%3C%2Fscript%3E',
  '%',
  '%E0%A4%A',
  '\u0000',
  '\u202e1',
  '🙂',
  '9'.repeat(400),
  '-0',
  '1e308',
  '5e-324',
  '__proto__',
  'constructor',
];
