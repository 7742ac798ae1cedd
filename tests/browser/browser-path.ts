import { accessSync, constants } from 'node:fs';

/** Where a Chromium is, in the order the README gives; undefined when there is none. */
export async function findBrowser(): Promise<string | undefined> {
  const ok = (p: string | undefined): p is string => {
    if (!p) return false;
    try {
      accessSync(p, constants.X_OK);
      return true;
    } catch {
      return false;
    }
  };
  const env = process.env.PUPPETEER_EXECUTABLE_PATH;
  if (ok(env)) return env;
  try {
    const puppeteer = (await import('puppeteer')).default;
    const own = puppeteer.executablePath();
    if (ok(own)) return own;
  } catch {
    // puppeteer has no browser of its own here
  }
  for (const p of ['/usr/lib/chromium/chromium', '/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome']) if (ok(p)) return p;
  return undefined;
}

export const NO_BROWSER =
  'No Chromium found: set PUPPETEER_EXECUTABLE_PATH, or run `npx puppeteer browsers install chrome`, or install one (Debian: `apt-get install chromium`).';

/**
 * Chromium flags for the tests: WebGL2 from SwiftShader, nothing from the network, and the page
 * composited in software. WebGL still draws in SwiftShader, and every pixel a test checks is read
 * from the WebGL drawing buffer (no test takes a screenshot), so compositing decides no result;
 * composited by SwiftShader too, it cost the software GPU a quarter of its time: six fresh pages
 * with ten changes each took 23.6 s, against 17.0–18.6 s with software compositing (a throwaway
 * script, alternating runs; the browser files as a whole: 216 → 180 s for five of them). The
 * bench (bench/run.mjs) keeps Chromium's default, as users have it. No back/forward cache: a
 * page a test closes is handed to the next test on about:blank (harness.ts, freshPage), and
 * the lab page it leaves must be gone, not kept frozen with its WebGL contexts.
 */
export function chromiumArgs(extra: string[] = []): string[] {
  const args = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu-compositing', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-features=Translate,MediaRouter,BackForwardCache', '--hide-scrollbars', '--force-color-profile=srgb', ...extra];
  if (process.getuid?.() === 0) args.push('--no-sandbox');
  return args;
}
