// How long the accuracy panel takes, on this machine, from opening to its first point
// (data-ready) and to its whole sweep (data-sweep="done"), in a fresh page per run, and the
// time to ready after a control change that needs a new timing (size). A measurement, not a
// test: nothing asserts a time. Usage: npm run build && node tests/tools/sweep-time.mjs [--runs 3]
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import puppeteer from 'puppeteer';
import { serve } from '../../bench/run.mjs';

const { values: opt } = parseArgs({ options: { runs: { type: 'string', default: '3' } } });
const server = await serve(resolve(import.meta.dirname, '../../dist'));
const exe = process.env.PUPPETEER_EXECUTABLE_PATH ?? '/usr/lib/chromium/chromium';
const args = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu-compositing', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--hide-scrollbars'];
if (process.getuid?.() === 0) args.push('--no-sandbox');
const browser = await puppeteer.launch({ headless: true, executablePath: exe, args });
const rows = [];
for (let i = 0; i < Number(opt.runs); i++) {
  const context = await browser.createBrowserContext();
  const page = await context.newPage();
  await page.setViewport({ width: 1280, height: 720 });
  const t0 = Date.now();
  await page.goto(`${server.url}/index.html#/accuracy`, { waitUntil: 'load' });
  await page.waitForFunction(() => !!document.querySelector('[data-panel="accuracy"][data-ready]'), { polling: 'mutation' });
  const ready = Date.now() - t0;
  await page.waitForFunction(() => document.querySelector('[data-panel="accuracy"]')?.getAttribute('data-sweep') === 'done', { polling: 50, timeout: 300_000 });
  const done = Date.now() - t0;
  // a change mid-sweep of the new state: the time until its selected point is shown
  const change = await page.evaluate(async () => {
    const ready = () => new Promise((res) => {
      const ok = () => !!document.querySelector('[data-panel="accuracy"][data-ready]');
      if (ok()) return res(undefined);
      const mo = new MutationObserver(() => ok() && (mo.disconnect(), res(undefined)));
      mo.observe(document.body, { attributes: true, subtree: true, childList: true });
    });
    const t = [];
    for (const size of [200, 160, 128, 96]) {
      const el = document.querySelector('form.controls input[name=size]');
      await new Promise((r) => setTimeout(r, 300)); // let the last state's sweep get going
      const t0 = performance.now();
      el.value = String(size);
      el.dispatchEvent(new Event('input', { bubbles: true }));
      await ready();
      t.push(performance.now() - t0);
    }
    return t;
  });
  rows.push({ ready, done, change });
  await context.close();
}
const med = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
console.log('#/accuracy at 1280×720 (ms): open → first point, open → sweep done, size change mid-sweep → its point shown');
for (const r of rows) console.log(`${String(r.ready).padStart(6)} ${String(r.done).padStart(7)}   ${r.change.map((x) => x.toFixed(0)).join(' ')}`);
console.log(`median: first point ${med(rows.map((r) => r.ready))}, sweep ${med(rows.map((r) => r.done))}, change ${med(rows.flatMap((r) => r.change)).toFixed(0)}`);
await browser.close();
await server.close();
