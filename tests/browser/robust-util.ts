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

/**
 * How deep and with which seed the UI fuzzer runs. `npm test` runs 1,000 actions with the day's
 * seed (the UTC date as YYYYMMDD): every day explores a new sequence, and a failure replays all
 * day, and later, from the printed seed. FUZZ_SEED (a number, or `random`) and FUZZ_ACTIONS
 * override; `npm run fuzz -- --actions N --seed S` sets both for long runs.
 */
export function fuzzSettings(env: Record<string, string | undefined>, now = new Date()): { actions: number; seed: number } {
  const actions = Number(env.FUZZ_ACTIONS ?? 1000);
  if (!Number.isInteger(actions) || actions < 1) throw new Error(`FUZZ_ACTIONS must be a positive whole number, not ${JSON.stringify(env.FUZZ_ACTIONS)}`);
  const today = now.getUTCFullYear() * 10000 + (now.getUTCMonth() + 1) * 100 + now.getUTCDate();
  const seed = env.FUZZ_SEED === undefined || env.FUZZ_SEED === '' ? today : env.FUZZ_SEED === 'random' ? Math.floor(Math.random() * 1e9) : Number(env.FUZZ_SEED);
  if (!Number.isInteger(seed)) throw new Error(`FUZZ_SEED must be a whole number or "random", not ${JSON.stringify(env.FUZZ_SEED)}`);
  return { actions, seed };
}

/** Resolve after the page has rendered two more frames (ResizeObserver callbacks included). */
export async function afterNextFrame(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
}

/** Panel ids as the home page lists them. */
export async function panelIds(page: Page): Promise<string[]> {
  return page.$$eval('.panel-list a[href^="#/"]', (as) => as.map((a) => a.getAttribute('href')!.slice(2)));
}

/** Readouts whose data-value is missing, empty, NaN or infinite (Number('') would read 0). */
export async function badReadouts(page: Page): Promise<string[]> {
  return page.$$eval('[data-readout]', (els) =>
    els
      .filter((e) => !e.closest('[hidden]')) // a hidden readout shows no number
      .map((e) => [e.getAttribute('data-readout') ?? '?', e.getAttribute('data-value')] as const)
      .filter(([, v]) => v === null || v.trim() === '' || !Number.isFinite(Number(v)))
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

/**
 * A small window for the tests of robustness (addresses, context loss, leaks): what they check
 * does not depend on the size. It saves little (the 500 addresses: 59 → 51 s): their cost is
 * opening panels and compiling shaders, not filling pixels
 */
export const SMALL = { width: 640, height: 400 };

export type Stats = { draws: number; live: Record<string, number> };
/** The lab's count of draws and of live GL objects by kind (src/gl/stats.ts, window.__shadingLab.stats). */
export const stats = (page: Page): Promise<Stats> => page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __shadingLab: { stats: Stats } }).__shadingLab.stats)) as Stats);
export const liveTotal = (s: Stats): number => Object.values(s.live).reduce((a, b) => a + b, 0);
