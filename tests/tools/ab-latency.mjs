// Two builds side by side: input to frame of one panel (as input-latency.mjs measures it), in
// one browser, the builds taking turns (A B, B A, …) so that the machine's drift falls on both.
// Each round opens the build's home page in a new tab, warms the shell on #/raster, then times
// the panel's first slider: the script's `input` event and a drag. Prints each round and, per
// build, the median over the rounds of each figure. A measurement, not a test.
// Usage: npm run build && node tests/tools/ab-latency.mjs <panel> <distA> <distB> [--rounds 6] [--changes 60] [--no-drag]
//   (a second build: `npx vite build --outDir /tmp/b --emptyOutDir` on the other code)
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { dragSlider, inPage, quantile } from '../../bench/input-latency.mjs';
import { launchBench, serve } from '../../bench/run.mjs';

const { values: opt, positionals } = parseArgs({ allowPositionals: true, options: { rounds: { type: 'string', default: '6' }, changes: { type: 'string', default: '60' }, 'no-drag': { type: 'boolean' } } });
const [id, ...dists] = positionals;
if (!id || dists.length !== 2) {
  console.error('usage: node tests/tools/ab-latency.mjs <panel> <distA> <distB> [--rounds 6] [--changes 60] [--no-drag]');
  process.exit(2);
}
const N = Number(opt.changes);
const servers = await Promise.all(dists.map((d) => serve(resolve(d))));
// the bench's browser for input_to_frame: the page composited on the CPU, WebGL from SwiftShader
const browser = await launchBench({ softwareCompositing: true });
const names = ['A', 'B'];
const rows = [[], []];
const f = (x) => (x ?? NaN).toFixed(1).padStart(7);
console.log(`#/${id}, ${N} changes a round (ms): script median, p95; drag median, p95`);
for (let round = 0; round < Number(opt.rounds); round++) {
  for (const k of round % 2 ? [1, 0] : [0, 1]) {
    const page = await browser.newPage();
    try {
      await page.setViewport({ width: 1280, height: 720, deviceScaleFactor: 1 });
      await page.goto(`${servers[k].url}/index.html#/`);
      await page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation' });
      await page.evaluate(inPage, 'raster', N); // the shell's code warm, as the bench's warm-up round
      const r = await page.evaluate(inPage, id, N);
      const d = opt['no-drag'] ? [] : await dragSlider(page, id, N);
      const row = [quantile(r.times, 0.5), quantile(r.times, 0.95), d.length ? quantile(d, 0.5) : null, d.length ? quantile(d, 0.95) : null];
      rows[k].push(row);
      console.log(`${names[k]} ${dists[k].padEnd(24)} ${row.map(f).join('')}`);
    } finally {
      await page.close();
    }
  }
}
for (const k of [0, 1]) console.log(`${names[k]} median of rounds ${''.padEnd(9)}${[0, 1, 2, 3].map((j) => f(rows[k][0][j] === null ? null : quantile(rows[k].map((r) => r[j]), 0.5))).join('')}`);
await browser.close();
await Promise.all(servers.map((s) => s.close()));
