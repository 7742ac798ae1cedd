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
 * In the page: open a panel from the home page, then n slider changes, each timed to the frame
 * after data-ready (`times`; `ready`: to data-ready itself). Options: `open: false` starts on the
 * panel already shown (tests/tools/change-trace.mjs traces from there); `marks: true` brackets
 * each change with performance marks "change i start" and "change i end".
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
 * Every panel the home page at `siteUrl` lists (or those in `only`), in one page of `browser`
 * at width × height. Returns one row per panel; median and p95 are null for a panel without a slider.
 */
export async function inputToFrame(browser, siteUrl, { changes = 30, width = 1280, height = 720, only = null, onPanel = null } = {}) {
  const page = await browser.newPage();
  try {
    await page.setViewport({ width, height, deviceScaleFactor: 1 });
    await page.goto(`${siteUrl}#/`);
    await page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation' });
    const ids = (await page.$$eval('.panel-list a[href^="#/"]', (as) => as.map((a) => a.getAttribute('href').slice(2)))).filter((id) => !only || only.includes(id));
    const rows = [];
    for (const id of ids) {
      const stop = onPanel ? await onPanel(page, id) : null;
      const r = await page.evaluate(inPage, id, changes);
      rows.push({ panel: id, control: r.control, changes: r.times.length, open_ms: r.open, median_ms: r.times.length ? quantile(r.times, 0.5) : null, p95_ms: r.times.length ? quantile(r.times, 0.95) : null });
      if (stop) await stop();
    }
    return { width, height, rows };
  } finally {
    await page.close();
  }
}
