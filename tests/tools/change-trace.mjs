// Where one panel's input-to-frame time goes, change by change: the same changes as
// input-latency.mjs (a real `input` event on the first slider, until data-ready and the next
// frame), recorded with Chromium's tracing, then for each change the renderer main thread's work
// by kind (script, layout, paint, commit; nested kinds overlap) and the GPU process's main thread.
// With --slowest N it lists the slowest N changes' main-thread tasks in order, with their largest
// parts and the other threads' long tasks, and any performance.mark() the page made meanwhile.
// A measurement, not a test. Usage:
//   npm run build && node tests/tools/change-trace.mjs <panel> [--changes 30] [--slowest 3] [--dist dir]
import { readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { inPage } from '../../bench/input-latency.mjs';
import { launchBench, serve } from '../../bench/run.mjs';

const { values: opt, positionals } = parseArgs({ allowPositionals: true, options: { changes: { type: 'string', default: '30' }, slowest: { type: 'string', default: '0' }, dist: { type: 'string' } } });
const id = positionals[0] ?? 'mach';
const N = Number(opt.changes);
const server = await serve(resolve(opt.dist ?? resolve(import.meta.dirname, '../../dist')));
// as input-latency.mjs: the bench's browser, the page composited on the CPU, WebGL from SwiftShader
const browser = await launchBench({ softwareCompositing: true });
const page = await browser.newPage();
await page.setViewport({ width: 1280, height: 720 });
await page.goto(`${server.url}/index.html#/${id}`);
await page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation' });
await new Promise((r) => setTimeout(r, 500));
const file = join(tmpdir(), `change-trace-${process.pid}.json`);
await page.tracing.start({ path: file, categories: ['devtools.timeline', 'toplevel', 'disabled-by-default-devtools.timeline', 'blink.user_timing', 'gpu', 'v8.execute'] });
// the same changes as input-latency.mjs, from the panel already open, each between two marks
const run = await page.evaluate(inPage, id, N, { open: false, marks: true });
const times = run.times.map((total, i) => ({ total, ready: run.ready[i] }));
await page.tracing.stop();
await browser.close();
await server.close();
if (!times.length) {
  console.log(`#/${id} has no slider`);
  process.exit(0);
}
const ev = JSON.parse(readFileSync(file, 'utf8')).traceEvents;
rmSync(file);
const thread = new Map();
for (const e of ev) if (e.ph === 'M' && e.name === 'thread_name') thread.set(`${e.pid}:${e.tid}`, e.args.name);
const marks = ev.filter((e) => e.cat?.includes('blink.user_timing'));
const own = marks.filter((e) => /^change \d+ (start|end)$/.test(e.name));
const main = `${own[0].pid}:${own[0].tid}`;
const at = new Map();
for (const m of own) if (!at.has(m.name)) at.set(m.name, m.ts);
const onMain = ev.filter((e) => e.ph === 'X' && `${e.pid}:${e.tid}` === main);
const gpuMain = [...thread].find(([, name]) => name === 'CrGpuMain')?.[0];
const KINDS = ['FunctionCall', 'RunMicrotasks', 'FireAnimationFrame', 'TimerFire', 'EventDispatch', 'UpdateLayoutTree', 'Layout', 'PrePaint', 'Paint', 'Layerize', 'Commit'];
const task = (e) => e.name === 'ThreadControllerImpl::RunTask';
const rows = times.map((t, i) => {
  const s = at.get(`change ${i} start`), e = at.get(`change ${i} end`);
  const by = new Map();
  for (const x of onMain) if (x.ts >= s && x.ts <= e && KINDS.includes(x.name)) by.set(x.name, (by.get(x.name) ?? 0) + x.dur / 1000);
  let gpu = 0;
  for (const x of ev) if (x.ph === 'X' && task(x) && `${x.pid}:${x.tid}` === gpuMain && x.ts >= s && x.ts <= e) gpu += x.dur / 1000;
  return { i, ...t, gpu, by, s, e };
});
const sorted = [...rows].sort((a, b) => a.total - b.total);
const q = (p) => sorted[Math.min(sorted.length - 1, Math.floor(p * (sorted.length - 1) + 0.5))].total;
console.log(`#/${id}: ${N} changes, median ${q(0.5).toFixed(1)} ms, p95 ${q(0.95).toFixed(1)} ms (traced: slower than input-latency.mjs)`);
const line = (r) => `change ${r.i}: ${r.total.toFixed(1)} ms (ready at ${r.ready.toFixed(1)}), GPU main ${r.gpu.toFixed(1)} | ` + [...r.by].filter(([, v]) => v >= 0.3).sort((a, b) => b[1] - a[1]).map(([k, v]) => `${k} ${v.toFixed(1)}`).join(', ');
console.log('fastest, median, slowest:');
for (const r of [sorted[0], sorted[Math.floor(sorted.length / 2)], sorted[sorted.length - 1]]) console.log(`  ${line(r)}`);
for (const r of sorted.slice(-Number(opt.slowest)).reverse()) {
  if (!Number(opt.slowest)) break;
  console.log(`\n${line(r)}`);
  const parts = onMain.filter((x) => !task(x) && x.dur >= 500);
  for (const t of onMain.filter(task)) {
    if (t.ts + t.dur < r.s || t.ts > r.e || t.dur < 300) continue;
    const big = parts.filter((k) => k.ts >= t.ts && k.ts <= t.ts + t.dur).sort((a, b) => b.dur - a.dur).slice(0, 3).map((k) => `${k.name} ${(k.dur / 1000).toFixed(1)}`);
    console.log(`  main +${((t.ts - r.s) / 1000).toFixed(1)} ms: ${(t.dur / 1000).toFixed(1)} ms  ${big.join(', ')}`);
  }
  for (const t of ev) if (t.ph === 'X' && task(t) && `${t.pid}:${t.tid}` !== main && t.dur > 2000 && t.ts + t.dur >= r.s && t.ts <= r.e) console.log(`    ${thread.get(`${t.pid}:${t.tid}`) ?? t.tid} +${((t.ts - r.s) / 1000).toFixed(1)} ms: ${(t.dur / 1000).toFixed(1)} ms`);
  for (const m of marks) if (!own.includes(m) && m.ts >= r.s - 50_000 && m.ts <= r.e) console.log(`  mark +${((m.ts - r.s) / 1000).toFixed(1)} ms: ${m.name}`);
}
