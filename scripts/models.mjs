// `npm run models`: the Utah teapot and the Stanford bunny as lab model files in public/models/.
//
// Sources (build time only; nothing of this is shipped or imported under src/):
// - the teapot: three.js's TeapotGeometry (three/examples/jsm/geometries/TeapotGeometry.js),
//   which tessellates Newell's Bézier patches (body, lid, and a bottom three.js adds);
// - the bunny: the `bunny` npm package (positions and cells of the Stanford bunny scan).
// The lab's own mesh code (src/mesh, loaded through Vite's module runner because it is
// TypeScript) welds, drops degenerate triangles, fits the model in the unit sphere and checks
// the indices; model-file.ts documents the file layout. Writes public/models/<name>.bin and
// public/models/models.json (what the raw data had and what was done).
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { runnerImport } from 'vite';

const root = resolve(import.meta.dirname, '..');
const { module: build } = await runnerImport(resolve(root, 'src/mesh/build-models.ts'), { root, logLevel: 'warn' });
const { TeapotGeometry } = await import('three/examples/jsm/geometries/TeapotGeometry.js');
const bunny = (await import('bunny')).default;

// TeapotGeometry(size, segments, bottom, lid, body, fitLid, blinn): three.js's defaults but the
// size, which does not matter (the lab fits every model in the unit sphere)
const g = new TeapotGeometry(1, 10, true, true, true, true, true);
const teapotRaw = { positions: Array.from(g.getAttribute('position').array), indices: Array.from(g.getIndex().array) };
const bunnyRaw = { positions: bunny.positions.flat(), indices: bunny.cells.flat() };

const out = resolve(root, 'public/models');
mkdirSync(out, { recursive: true });
const index = {};
for (const [name, raw] of [['teapot', teapotRaw], ['bunny', bunnyRaw]]) {
  const r = build.buildModel(raw);
  writeFileSync(resolve(out, `${name}.bin`), r.bytes);
  index[name] = r.report;
  console.log(`${name}: raw ${r.report.raw.vertices} vertices, ${r.report.raw.triangles} triangles → ${r.report.result.vertices} vertices, ${r.report.result.triangles} triangles; ` +
    `merged ${r.report.merged}, collapsed ${r.report.collapsed}, degenerate dropped ${r.report.dropped}, unused removed ${r.report.unused}; boundary edges ${r.report.result.boundaryEdges} in ${r.report.result.boundaryLoops} loops, non-manifold ${r.report.result.nonManifoldEdges}, misoriented ${r.report.result.misorientedEdges}; closed ${r.report.result.closed}; ${r.bytes.length} bytes`);
}
writeFileSync(resolve(out, 'models.json'), JSON.stringify(index, null, 2) + '\n');
