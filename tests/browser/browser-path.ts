import { accessSync, constants } from 'node:fs';

/** A path to a file this process may run. */
function ok(p: string | undefined): p is string {
  if (!p) return false;
  try {
    accessSync(p, constants.X_OK);
    return true;
  } catch {
    return false;
  }
}

/** Where a Chromium is, in the order the README gives; undefined when there is none. */
export async function findBrowser(): Promise<string | undefined> {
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

/** Where Debian's package `chromium-headless-shell` puts it. */
const HEADLESS_SHELLS = ['/usr/lib/chromium/chromium-headless-shell', '/usr/bin/chromium-headless-shell'];

/**
 * The browser the test suite drives: Chromium's headless shell when it is installed, otherwise
 * the Chromium of findBrowser(). The shell is the same engine (Blink, V8, ANGLE, SwiftShader of
 * one build) without the browser's own window: no tab strip, throbber or history to keep up
 * while pages load. Every pixel a test checks is read from a WebGL drawing buffer or computed in
 * the page, so the two give the same results; the shell opens a page in about three quarters of
 * the time (a throwaway script, one page reopened on five panels, alternating: median 360–377 ms
 * against 476–490 ms). The bench keeps the full browser, as students have it.
 */
export async function findTestBrowser(): Promise<string | undefined> {
  // a browser named in the environment wins, as in findBrowser()
  if (process.env.PUPPETEER_EXECUTABLE_PATH) return findBrowser();
  return HEADLESS_SHELLS.find(ok) ?? findBrowser();
}

/** puppeteer's `headless` for this executable: 'shell' for a headless shell, else the new headless mode. */
export function headlessFor(executable: string): true | 'shell' {
  return /headless[-_]shell/.test(executable) ? 'shell' : true;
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
