import type { Page } from 'puppeteer';

/** What one address showed, read inside the page once its panel said it was ready. */
export interface RouteReport {
  route: string;
  /** the panel the address opened ('' = the home page, where an unknown panel goes); for a
   * lecture step, the panel the step shows */
  panel: string;
  /** data-ready never came on that panel within the timeout */
  hung: boolean;
  /** the notices shown for this address (cleared before the next one when asked) */
  notices: string[];
  /** visible readouts whose data-value is missing, empty, NaN or infinite, as name=value */
  badReadouts: string[];
  /** views with no lit pixel (only when asked: it draws and reads every view back) */
  blackViews: string[];
  /** the text of every view that says it cannot draw (a .view-message with words in it) */
  viewMessages: string[];
  /** something in the address ran: window.__pwned was set */
  pwned: boolean;
  /** markup from the address became elements: an img src=x, or a script in the panel or a notice */
  injected: boolean;
}

export interface VisitOptions {
  /** draw every view and report the ones with no lit pixel */
  blackViews?: boolean;
  /** remove the notices after reading them, so that one address's notices are not the next's */
  clearNotices?: boolean;
  /** how long one address may take to reach data-ready */
  timeoutMs?: number;
}

/**
 * Visit many addresses in one page, one after another, each checked inside the page: the hash
 * is set, the router's hashchange is awaited (its listener was added first, so it has removed or
 * replaced the panel whose data-ready was set), then data-ready on the panel the address names.
 * The same waits as the harness's navigate(), without the test's round trips to the page for
 * each step (five per address, which cost as much as the address itself here; over WebDriver
 * BiDi to Firefox, tens of ms each: its 79 lecture steps took 35 s that way, 8 s this way).
 * Batches of 25 keep one evaluate short.
 *
 * A lecture step (`#/lecture?step=k`) opens its state after a module load, so there the wait is
 * for the lecture bar to count step k with a panel ready under it. That cannot be the last
 * step's data-ready: lecture mode writes the count and, in the same task, removes the last panel
 * (another panel) or invalidates it (a new state of the same one; src/shell/lecture-mode.ts
 * showStep → main.ts showPanel).
 */
export async function visitRoutes(page: Page, routes: readonly string[], o: VisitOptions = {}): Promise<RouteReport[]> {
  const out: RouteReport[] = [];
  for (let i = 0; i < routes.length; i += 25) {
    out.push(
      ...(await page.evaluate(
        async (batch: string[], o: VisitOptions) => {
          // the panel an address opens, as parseRoute (src/params/url.ts) reads it
          const panelOf = (hash: string): string => {
            let h = hash.startsWith('#') ? hash.slice(1) : hash;
            if (h.startsWith('/')) h = h.slice(1);
            const q = h.indexOf('?');
            const raw = q < 0 ? h : h.slice(0, q);
            let p: string;
            try {
              p = decodeURIComponent(raw.replace(/\+/g, ' '));
            } catch {
              p = raw;
            }
            return p.replace(/\/+$/, '');
          };
          const readyOn = (id: string): boolean => [...document.querySelectorAll('[data-panel][data-ready]')].some((e) => e.getAttribute('data-panel') === id);
          const stepShown = (step: string): boolean => !!document.querySelector('[data-lecture-count]')?.textContent?.startsWith(`${step} /`) && !!document.querySelector('[data-panel][data-ready]');
          const until = (shown: () => boolean): Promise<boolean> =>
            new Promise((resolve) => {
              if (shown()) return resolve(true);
              const mo = new MutationObserver(() => {
                if (!shown()) return;
                clearTimeout(t);
                mo.disconnect();
                resolve(true);
              });
              const t = setTimeout(() => (mo.disconnect(), resolve(false)), o.timeoutMs ?? 60_000);
              mo.observe(document.body, { attributes: true, subtree: true, childList: true, characterData: true });
            });
          type Lab = { panel(): { views: Map<string, { readPixels(): { data: Uint8Array } | null }> } | null };
          const lab = (window as unknown as { __shadingLab: Lab }).__shadingLab;
          const reports = [];
          for (const route of batch) {
            const before = location.hash;
            let onChange = (): void => {};
            const handled = new Promise<void>((resolve) => (onChange = resolve));
            window.addEventListener('hashchange', onChange, { once: true });
            location.hash = route;
            // setting the hash it already has changes nothing: the panel on screen is the one
            if (location.hash !== before) await handled;
            else window.removeEventListener('hashchange', onChange);
            const step = panelOf(location.hash) === 'lecture' ? /[?&]step=(\d+)/.exec(location.hash)?.[1] : undefined;
            const hung = !(await (step ? until(() => stepShown(step)) : until(() => readyOn(panelOf(location.hash)))));
            const panel = step ? (document.querySelector('[data-panel][data-ready]')?.getAttribute('data-panel') ?? '') : panelOf(location.hash);
            const notices = [...document.querySelectorAll('[role="alert"] .notice')].map((e) => e.textContent ?? '');
            if (o.clearNotices) document.querySelectorAll('[role="alert"] .notice').forEach((e) => e.remove());
            const badReadouts = [...document.querySelectorAll('[data-readout]')]
              .filter((e) => !e.closest('[hidden]')) // a hidden readout shows no number
              .map((e) => [e.getAttribute('data-readout') ?? '?', e.getAttribute('data-value')] as const)
              .filter(([, v]) => v === null || v.trim() === '' || !Number.isFinite(Number(v)))
              .map(([n, v]) => `${n}=${v}`);
            const blackViews: string[] = [];
            if (o.blackViews && !hung) {
              for (const [name, view] of lab.panel()?.views ?? []) {
                const px = view.readPixels();
                let lit = false;
                if (px) for (let k = 0; k < px.data.length && !lit; k += 4) lit = px.data[k]! + px.data[k + 1]! + px.data[k + 2]! > 0;
                if (!lit) blackViews.push(name);
              }
            }
            const viewMessages = [...document.querySelectorAll('.view-message')].map((e) => e.textContent ?? '').filter((t) => t.trim());
            const pwned = (window as unknown as { __pwned?: unknown }).__pwned !== undefined;
            const injected = !!document.querySelector('img[src="x"], main script, [role="alert"] script');
            reports.push({ route, panel, hung, notices, badReadouts, blackViews, viewMessages, pwned, injected });
            if (hung) break; // the rest would wait on a panel that does not answer
          }
          return reports;
        },
        routes.slice(i, i + 25) as string[],
        o,
      )),
    );
    if (out.at(-1)?.hung) break;
  }
  return out;
}

