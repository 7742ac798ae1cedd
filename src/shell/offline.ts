/**
 * The hall's network drops: once the lab has been opened, it opens again without one. The
 * service worker (dist/sw.js, made by the build) caches the page and every panel's files; it is
 * registered a few seconds after the first frame, and only once the student has paused (no
 * press, drag, key or control change for QUIET_MS), so it never delays what a student sees
 * first and never competes with a slider being moved: fetching and storing the whole site kept
 * both cores of a small laptop busy for about half a second, and a drag at that moment lost
 * frames (input to frame up to 110 ms on #/phong, against 30–45 ms before and after:
 * `node tests/tools/input-latency.mjs --only phong`, the changes 3 s after the page opened).
 * A new deployment installs on the next visit; the page then says that the lab was updated.
 * Not on the dev server, the one-file build or file:// (none of them has a sw.js), and a
 * sandboxed frame that refuses it carries on without.
 */
declare const __SERVICE_WORKER__: boolean | undefined;

/** after the first frame, the least wait before the caching starts (ms) */
export const FIRST_MS = 3000;
/** and how long the page must have had no input by then (ms) */
export const QUIET_MS = 2000;

/** The events that mean a student is using the page (a pointer move counts with a button down). */
const INPUT_EVENTS = ['pointerdown', 'pointermove', 'keydown', 'input', 'wheel'] as const;

/**
 * Run `work` once, FIRST_MS after now at the earliest and once `target` has seen no input for
 * QUIET_MS: each input moves it on. Returns a cancel function.
 */
export function whenQuiet(target: EventTarget, work: () => void, o: { first?: number; quiet?: number; now?: () => number } = {}): () => void {
  const first = o.first ?? FIRST_MS, quiet = o.quiet ?? QUIET_MS, now = o.now ?? (() => performance.now());
  let last = -Infinity;
  let timer: ReturnType<typeof setTimeout> | undefined;
  const seen = (e: Event): void => {
    if (e.type === 'pointermove' && !(e as PointerEvent).buttons) return; // hovering is not using
    last = now();
  };
  const stop = (): void => {
    clearTimeout(timer);
    for (const t of INPUT_EVENTS) target.removeEventListener(t, seen, true);
  };
  const check = (): void => {
    const idle = now() - last;
    if (idle < quiet) {
      timer = setTimeout(check, quiet - idle);
      return;
    }
    stop();
    work();
  };
  for (const t of INPUT_EVENTS) target.addEventListener(t, seen, { capture: true, passive: true });
  timer = setTimeout(check, first);
  return stop;
}

export function keepOffline(say: (message: string) => void): void {
  if (typeof __SERVICE_WORKER__ === 'undefined' || !__SERVICE_WORKER__) return;
  if (!('serviceWorker' in navigator) || !/^https?:$/.test(location.protocol)) return;
  const hadController = !!navigator.serviceWorker.controller;
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    // the first install takes control quietly; a later one is a new version of the lab
    if (hadController) say('Shading Lab was updated on this computer: reload the page to use the new version (it works offline too).');
  });
  whenQuiet(window, () => {
    navigator.serviceWorker.register('./sw.js').catch(() => {
      /* refused (a sandboxed frame, private mode): the lab works, only not offline */
    });
  });
}
