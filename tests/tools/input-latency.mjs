// Input to frame, per panel, as a student meets it: a change of the panel's first slider until
// the panel is ready again (data-ready) and the next animation frame has run, made two ways (an
// `input` event from the page's script; a drag of the thumb with the browser's mouse input: see
// bench/input-latency.mjs). Median and 95th percentile over N changes at 1280×720 (SwiftShader,
// this machine), the time to open the panel from another one, and the floor of both measures on
// a page that draws nothing. A measurement, not a test: nothing asserts a time.
// Usage: npm run build && node tests/tools/input-latency.mjs [--changes 60] [--profile panel]
//   --profile <id>  also records a CPU profile of that panel's changes and prints the heaviest
//                   functions (self time), to see where the time goes
//   --swiftshader-compositing  composite the page through SwiftShader too, as the bench's main
//                   browser does (by default on the CPU, as bench/results.json's input_to_frame)
//   --dist <dir>    the built site to serve (default dist/; `vite build --minify false` for
//                   readable profiles)
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { inputToFrame } from '../../bench/input-latency.mjs';
import { launchBench, serve } from '../../bench/run.mjs';

const { values: opt } = parseArgs({ options: { changes: { type: 'string', default: '60' }, profile: { type: 'string' }, only: { type: 'string' }, 'swiftshader-compositing': { type: 'boolean' }, dist: { type: 'string' } } });
const N = Number(opt.changes);
// the built site, served as the bench serves it
const server = await serve(resolve(opt.dist ?? resolve(import.meta.dirname, '../../dist')));
const base = server.url;
// the bench's own browser (bench/run.mjs), composited on the CPU unless asked otherwise
const browser = await launchBench({ softwareCompositing: !opt['swiftshader-compositing'] });
const onPanel = async (page, id) => {
  if (opt.profile !== id) return null;
  // a CPU profile of this panel's changes: the heaviest functions by self time
  const cdp = await page.createCDPSession();
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
  await cdp.send('Profiler.start');
  return async () => {
    const { profile } = await cdp.send('Profiler.stop');
    const self = new Map();
    const byId = new Map(profile.nodes.map((nd) => [nd.id, nd]));
    profile.samples.forEach((s, i) => {
      const nd = byId.get(s);
      const key = `${nd.callFrame.functionName || '(anon)'} ${nd.callFrame.url.split('/').pop()}:${nd.callFrame.lineNumber}`;
      self.set(key, (self.get(key) ?? 0) + (profile.timeDeltas[i] ?? 0) / 1000);
    });
    console.log(`\nCPU profile of #/${id} (self time, ms):`);
    for (const [k, v] of [...self].sort((a, b) => b[1] - a[1]).slice(0, 25)) console.log(`${v.toFixed(1).padStart(9)}  ${k}`);
  };
};
const W = Number(process.env.W ?? 1280), H = Number(process.env.H ?? 720);
const { rows, floor, warmup } = await inputToFrame(browser, `${base}/index.html`, { changes: N, width: W, height: H, only: opt.only ? opt.only.split(',') : null, onPanel });
console.log(`\ninput to frame at ${W}×${H}, ${N} changes of the first slider (ms; open = from the home page to the first frame)`);
console.log('                                    script input event     mouse drag');
console.log('panel      control        open     median     p95     median     p95');
const f = (x) => (x ?? NaN).toFixed(1).padStart(8);
for (const r of rows) console.log(`${r.panel.padEnd(10)} ${String(r.control).padEnd(12)} ${r.open_ms.toFixed(0).padStart(6)}   ${f(r.median_ms)}${f(r.p95_ms)}   ${f(r.drag_median_ms)}${f(r.drag_p95_ms)}`);
if (warmup) console.log(`${'warm-up'.padEnd(10)} ${`#/${warmup.panel} cold`.padEnd(12)} ${''.padStart(6)}   ${f(warmup.median_ms)}${f(warmup.p95_ms)}   (a fresh browser's first round, before the rows above)`);
console.log(`${'floor'.padEnd(10)} ${'(no drawing)'.padEnd(12)} ${''.padStart(6)}   ${f(floor.median_ms)}${f(floor.p95_ms)}   ${f(floor.drag_median_ms)}${f(floor.drag_p95_ms)}`);
await browser.close();
await server.close();
