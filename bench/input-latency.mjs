/**
 * Input to frame, per panel, as a student meets it (issue 19's "speed where users feel it"): a
 * real `input` event on the panel's first slider, until the panel is ready again (data-ready)
 * and the next animation frame has run; median and 95th percentile over `changes` changes, and
 * the time to open the panel from the home page (to its first frame). Used by `npm run bench`
 * (bench/results.json, `input_to_frame`) and by tests/tools/input-latency.mjs. Nothing asserts a time.
 */

/** q-quantile of xs (nearest rank on the sorted samples). */
export function quantile(xs, q) {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * (s.length - 1) + 0.5))];
}

/**
 * In the page: open a panel from the home page, let it settle (its fonts in, two frames), then n
 * slider changes, each timed to the frame after data-ready (`times`; `ready`: to data-ready
 * itself). Options: `open: false` starts on the panel already shown (tests/tools/change-trace.mjs
 * traces from there); `marks: true` brackets each change with performance marks "change i start"
 * and "change i end".
 * Self-contained: puppeteer sends its source to the page.
 */
export function inPage(id, n, o = {}) {
  const ready = () => new Promise((resolve) => {
    const ok = () => !!document.querySelector(`[data-panel="${id}"][data-ready]`);
    if (ok()) return resolve();
    const mo = new MutationObserver(() => ok() && (mo.disconnect(), resolve()));
    mo.observe(document.body, { attributes: true, subtree: true, childList: true });
  });
  const frame = () => new Promise((r) => requestAnimationFrame(() => r()));
  return (async () => {
    let open = 0;
    if (o.open !== false) {
      location.hash = '#/';
      await new Promise((r) => setTimeout(r, 50));
      const t0 = performance.now();
      location.hash = `#/${id}`;
      await new Promise((r) => setTimeout(r, 0));
      await ready();
      await frame();
      open = performance.now() - t0;
    } else await frame();
    // the opening's tail is not a change's: the frame after data-ready still lays out what the
    // panel made last (KaTeX's typesetting, which arrives in a task of its own), and KaTeX's
    // fonts arrive later still and lay the equation out again. Timed from there, the first
    // change of #/lights cost 60–110 ms against 30–45 ms for the rest (a student does not move
    // a slider within a frame of a panel opening). Settled: the fonts in, then two frames.
    await document.fonts.ready;
    await frame();
    await frame();
    const slider = document.querySelector(`[data-panel="${id}"] form.controls input[type=range]`);
    if (!slider) return { open, times: [], ready: [], control: null };
    const lo = Number(slider.min), hi = Number(slider.max);
    const times = [], readyAt = [];
    for (let i = 0; i < n; i++) {
      // a walk over the middle of the range: every change is a real change
      slider.value = String(lo + (hi - lo) * (0.3 + 0.4 * ((i * 0.37) % 1)));
      if (o.marks) performance.mark(`change ${i} start`);
      const t = performance.now();
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      await new Promise((r) => setTimeout(r, 0));
      await ready();
      readyAt.push(performance.now() - t);
      await frame();
      times.push(performance.now() - t);
      if (o.marks) performance.mark(`change ${i} end`);
    }
    return { open, times, ready: readyAt, control: slider.name };
  })();
}

/**
 * In the page: record, for each drag move that changes the slider of panel `id` (data-panel),
 * the time from the pointer event's time stamp to the animation frame after data-ready, into
 * window.__drag.times. Self-contained: puppeteer sends its source to the page.
 */
export function recordDrag(id) {
  const d = (window.__drag = { times: [], start: 0, busy: false });
  const root = () => document.querySelector(`[data-panel="${id}"]`);
  const stamp = (e) => {
    if (e.buttons) d.start = e.timeStamp;
  };
  document.addEventListener('pointerdown', stamp, true);
  document.addEventListener('pointermove', stamp, true);
  document.addEventListener('input', () => {
    if (d.busy) return;
    d.busy = true;
    const t0 = d.start;
    // the change's own handlers run after this one (capture): look for data-ready after them
    setTimeout(() => {
      const done = () => requestAnimationFrame(() => {
        d.times.push(performance.now() - t0);
        d.busy = false;
      });
      if (root().hasAttribute('data-ready')) return done();
      const mo = new MutationObserver(() => root().hasAttribute('data-ready') && (mo.disconnect(), done()));
      mo.observe(root(), { attributes: true, attributeFilter: ['data-ready'] });
    }, 0);
  }, true);
}

/**
 * Drag the first slider of panel `id` through `n` positions (those of inPage()), each move once
 * the last one's frame is in and 0-16 ms later; the times of recordDrag(). A move the slider does
 * not follow (no change within 3 s) is left out.
 */
export async function dragSlider(page, id, n) {
  const sel = `[data-panel="${id}"] form.controls input[type=range]`;
  const box = await page.$eval(sel, (s) => {
    s.scrollIntoView({ block: 'center' });
    const r = s.getBoundingClientRect();
    return { x: r.x, y: r.y + r.height / 2, w: r.width };
  });
  await page.evaluate(recordDrag, id);
  const at = (i) => box.x + box.w * (0.3 + 0.4 * ((i * 0.37) % 1));
  await page.mouse.move(at(n), box.y);
  await page.mouse.down();
  // the press moves the thumb too: two frames for its change to reach the page, then for it to
  // land, so that no untimed sample is counted as the first move's
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.waitForFunction(() => !window.__drag.busy, { polling: 'raf' });
  await page.evaluate(() => (window.__drag.times = []));
  for (let i = 0; i < n; i++) {
    const before = await page.evaluate(() => window.__drag.times.length);
    // a hand does not move in step with the frames: each move lands 0-16 ms into one
    await new Promise((r) => setTimeout(r, (i * 7) % 17));
    await page.mouse.move(at(i), box.y);
    await page.waitForFunction((k) => window.__drag.times.length > k, { polling: 'raf', timeout: 3000 }, before).catch(() => {});
  }
  await page.mouse.up();
  await page.waitForFunction(() => !window.__drag.busy, { polling: 'raf' });
  return page.evaluate(() => window.__drag.times);
}

/**
 * A page that draws nothing: a slider whose change marks the panel ready at the end of its task,
 * as the lab's host runs an input's update (src/shell/host.ts, invalidate) with nothing to draw.
 */
const FLOOR_PAGE = `<!doctype html><meta name="viewport" content="width=device-width"><div data-panel="floor" data-ready><form class="controls"><input type="range" min="0" max="100" value="50" style="width:600px"></form></div>
<script>const root = document.querySelector('[data-panel]');
document.querySelector('input').addEventListener('input', () => { root.removeAttribute('data-ready'); queueMicrotask(() => root.setAttribute('data-ready', '')); });</script>`;

/** Both measures on FLOOR_PAGE: what the measurement itself costs, with nothing to draw. */
export async function floorOf(browser, changes, width, height) {
  const page = await browser.newPage();
  try {
    await page.setViewport({ width, height, deviceScaleFactor: 1 });
    await page.setContent(FLOOR_PAGE);
    const r = await page.evaluate(inPage, 'floor', changes, { open: false });
    const drag = await dragSlider(page, 'floor', changes);
    return { median_ms: quantile(r.times, 0.5), p95_ms: quantile(r.times, 0.95), drag_median_ms: drag.length ? quantile(drag, 0.5) : null, drag_p95_ms: drag.length ? quantile(drag, 0.95) : null };
  } finally {
    await page.close();
  }
}

/**
 * Every panel the home page at `siteUrl` lists (or those in `only`), in one page of `browser`
 * at width × height. Returns one row per panel (median and p95 of the script's `input` events,
 * drag_median and drag_p95 of the drag; null for a panel without a slider; no drag where
 * `onPanel` returned a stop, profiling the script's changes), and the floor of both.
 */
export async function inputToFrame(browser, siteUrl, { changes = 30, width = 1280, height = 720, only = null, onPanel = null } = {}) {
  const page = await browser.newPage();
  try {
    await page.setViewport({ width, height, deviceScaleFactor: 1 });
    await page.goto(`${siteUrl}#/`);
    await page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation' });
    const ids = (await page.$$eval('.panel-list a[href^="#/"]', (as) => as.map((a) => a.getAttribute('href').slice(2)))).filter((id) => !only || only.includes(id));
    // A fresh browser runs the shell's code cold: in three fresh browsers, 60 changes of
    // #/raster (the home page's first panel) each, timed as inPage times them, the first 20-30
    // took 30-55 ms and the rest 15-20. One round of changes on the first panel warms the code;
    // it is kept as `warmup`, not dropped, and every panel (the first too) is then measured warm.
    const first = ids[0];
    const cold = first ? await page.evaluate(inPage, first, changes) : null;
    const warmup = cold?.times.length ? { panel: first, changes: cold.times.length, median_ms: quantile(cold.times, 0.5), p95_ms: quantile(cold.times, 0.95) } : null;
    const rows = [];
    for (const id of ids) {
      const stop = onPanel ? await onPanel(page, id) : null;
      const r = await page.evaluate(inPage, id, changes);
      const drag = r.control && !stop ? await dragSlider(page, id, changes) : [];
      rows.push({
        panel: id,
        control: r.control,
        changes: r.times.length,
        open_ms: r.open,
        median_ms: r.times.length ? quantile(r.times, 0.5) : null,
        p95_ms: r.times.length ? quantile(r.times, 0.95) : null,
        drag_changes: drag.length,
        drag_median_ms: drag.length ? quantile(drag, 0.5) : null,
        drag_p95_ms: drag.length ? quantile(drag, 0.95) : null,
      });
      if (stop) await stop();
    }
    return { width, height, warmup, rows, floor: await floorOf(browser, changes, width, height) };
  } finally {
    await page.close();
  }
}
