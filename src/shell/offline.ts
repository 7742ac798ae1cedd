/**
 * The hall's network drops: once the lab has been opened, it opens again without one. The
 * service worker (dist/sw.js, made by the build) caches the page and every panel's files; it is
 * registered a few seconds after the first frame (main.ts imports this module 3 s after it), and
 * only once the student has paused (no press, drag, key or control change for QUIET_MS), so it
 * never delays what a student sees first and never competes with a slider being moved. Caching
 * the whole site kept both cores of this 2-core machine busy for about half a second: 150 #/phong
 * changes made from 1 s after the page opened had ten in a row at 50–110 ms, the rest at
 * 30–45 ms, and none slow when they started 8 s after (a throwaway probe timing each change as
 * bench/input-latency.mjs's inPage does).
 * A new deployment installs on the next visit (the browser checks sw.js as the page loads); the
 * page then says that the lab was updated (main.ts listens from the start).
 * Not on the dev server, the one-file build or file:// (none of them has a sw.js), and a
 * sandboxed frame that refuses it carries on without.
 */
declare const __SERVICE_WORKER__: boolean | undefined;

/** What the page says when a new version of the lab has taken over (main.ts listens from the start). */
export const UPDATED = 'Shading Lab was updated on this computer: reload the page to use the new version (it works offline too).';

/** how long the page must have had no input before the caching starts (ms) */
export const QUIET_MS = 2000;

/** The events that mean a student is using the page (a pointer move counts with a button down). */
const INPUT_EVENTS = ['pointerdown', 'pointermove', 'keydown', 'input', 'wheel'] as const;

/**
 * Run `work` once `target` has seen no input for `quiet` ms, counted from now: each input moves
 * it on. Returns a cancel function.
 */
export function whenQuiet(target: EventTarget, work: () => void, quiet = QUIET_MS): () => void {
  let last = Date.now();
  let timer: ReturnType<typeof setTimeout> | undefined;
  const seen = (e: Event): void => {
    if (e.type !== 'pointermove' || (e as PointerEvent).buttons) last = Date.now(); // hovering is not using
  };
  const stop = (): void => {
    clearTimeout(timer);
    for (const t of INPUT_EVENTS) target.removeEventListener(t, seen, true);
  };
  const check = (): void => {
    const idle = Date.now() - last;
    if (idle < quiet) timer = setTimeout(check, quiet - idle);
    else {
      stop();
      work();
    }
  };
  for (const t of INPUT_EVENTS) target.addEventListener(t, seen, true);
  timer = setTimeout(check, quiet);
  return stop;
}

/** Register the service worker once the student pauses (see above). main.ts says when a new one takes over. */
export function keepOffline(): void {
  if (typeof __SERVICE_WORKER__ === 'undefined' || !__SERVICE_WORKER__) return;
  if (!('serviceWorker' in navigator) || !/^https?:$/.test(location.protocol)) return;
  whenQuiet(window, () => {
    navigator.serviceWorker.register('./sw.js').catch(() => {
      /* refused (a sandboxed frame, private mode): the lab works, only not offline */
    });
  });
}
