import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { parseArgs, runBench, table } from '../../bench/run.mjs';
import { PANEL_INFO } from '../unit/panels.ts';

/**
 * `npm run bench` in smoke mode (one small size, one repeat), so that it keeps working. It is
 * a benchmark, not a timed test: the times are only checked to be there; the errors are checked
 * because they say whether both renderers draw the lecture's formula.
 */
describe('npm run bench -- --smoke', () => {
  it('writes results.json in the issue’s shape, with comparable errors for the lab and three.js', async () => {
    expect(parseArgs(['--quick']).quick).toBe(true);
    const dir = mkdtempSync(join(tmpdir(), 'accuracy-bench-'));
    const out = join(dir, 'results.json');
    try {
      const r = await runBench({ smoke: true, out, browserWSEndpoint: inject('wsEndpoint'), log: () => {} });
      const saved = JSON.parse(readFileSync(out, 'utf8'));
      expect(saved).toEqual(JSON.parse(JSON.stringify(r)));
      expect(typeof saved.device).toBe('string');
      expect(saved.device).toMatch(/SwiftShader/i);
      for (const row of saved.rows) expect(Object.keys(row).sort()).toEqual(['height', 'maxerr', 'method', 'ms_iqr', 'ms_median', 'renderer', 'rmse', 'triangles', 'width']);
      expect(Object.keys(saved.ratios).sort()).toEqual(['first_frame_network_gzip_vs_three', 'first_frame_network_vs_three', 'first_frame_vs_three', 'frame_vs_floor', 'frame_vs_three', 'js_vs_three']);
      for (const v of Object.values(saved.ratios)) expect(Number.isFinite(v) && (v as number) > 0).toBe(true);
      const row = (renderer: string, method: string) => saved.rows.find((x: { renderer: string; method: string }) => x.renderer === renderer && x.method === method);
      for (const m of ['flat', 'gouraud', 'phong']) for (const s of ['diffuse', 'specular']) expect(row('lab', `${m}-${s}`), `${m}-${s}`).toBeDefined();
      expect(row('fill', 'fill').rmse).toBeNull();
      expect(row('three.js', 'phong-specular').rmse).toBeNull(); // timed only: not the lecture's lobe
      // three.js's Lambert with the light scaled by π draws the lecture's k_d (n·l): its error
      // against the reference is the tessellation's, as the lab's per-pixel Phong shading is
      const three = row('three.js', 'phong-diffuse'), lab = row('lab', 'phong-diffuse');
      expect(three.triangles).toBe(lab.triangles);
      expect(three.rmse).toBeLessThan(0.03);
      expect(Math.abs(three.rmse - lab.rmse)).toBeLessThan(2 / 255);
      expect(row('lab', 'flat-diffuse').rmse).toBeGreaterThan(lab.rmse);
      expect(saved.js_gzip_bytes.three_minimal_scene).toBeGreaterThan(saved.js_gzip_bytes.lab_panel);
      // The JavaScript the site downloads to show #/accuracy, against three.js's minimal lit
      // sphere (deterministic for one lockfile). The goal is ¼; it held at 0.249 until the shell
      // of issue 14 (layouts, the figure text scale and label placement, the export menu, the
      // remembered presentation) added about 13 kB gzip to every panel: measured 0.349
      // (45,331 B, `npm run build && node tests/tools/load-metrics.mjs '#/accuracy'`). Not met;
      // this bound keeps it from growing further until the shell is split (see README). It was
      // 0.36 until the panels' one-line summaries left the other routes (45,996 B, 0.354), and
      // 0.357 until the PNG menu's three pictures and the embed box's form moved into the chunks
      // their first click loads (45,995 B with the label fitting of figure text, 0.3543). The
      // offline cache's module, fetched 3 s after the first panel instead of with it, gave back
      // 187 B (45,880 B), and drawing a view only when what it shows changed took 89 of them
      // (GLView.drawUnlessShown, on every route): 45,969 B, 0.3541; 45,990 B (0.3543) once its
      // key came from the scene (ViewScene.stateKey).
      expect(saved.ratios.js_vs_three, `${saved.js_gzip_bytes.lab_panel} B vs ${saved.js_gzip_bytes.three_minimal_scene} B gzip`).toBeLessThanOrEqual(0.355);
      // the interior's error, followed away from the silhouette: per-pixel Phong falls below 1/255
      const edge = saved.interior_maxerr_by_edge_px.find((x: { renderer: string; method: string }) => x.renderer === 'lab' && x.method === 'phong-diffuse');
      expect(edge.maxerr_by_edge_px[0]).toBeCloseTo(lab.maxerr, 6);
      expect(edge.maxerr_by_edge_px[edge.maxerr_by_edge_px.length - 1]).toBeLessThan(edge.maxerr_by_edge_px[0]);
      expect(table(r)).toContain('| lab | phong-specular |');
      // the comparison shaders (bench/shader-floor.ts) draw the lab's picture, so their times compare
      const labSpec = row('lab', 'phong-specular');
      for (const name of ['bare-shader', 'guarded-shader']) {
        const x = row(name, 'phong-specular');
        expect(x, name).toBeDefined();
        expect(Math.abs(x.rmse - labSpec.rmse), name).toBeLessThan(1e-4);
        expect(Math.abs(x.maxerr - labSpec.maxerr), name).toBeLessThan(1e-3);
      }
      expect(saved.shader_floors.bare_vs_three).toBeGreaterThan(0);
      // input to frame: one row per panel of the home page, each opened and its first slider
      // moved (the shader panel has no slider: no times); only the shape is checked, never a time
      const itf = saved.input_to_frame;
      // measured in the suite's browser, which composites on the CPU: the SwiftShader-composited
      // figure needs a browser of the bench's own (`npm run bench`), so it is null here
      expect(itf.compositing).toMatch(/^software/);
      expect(saved.input_to_frame_swiftshader_compositing).toBeNull();
      expect(itf.rows.map((x: { panel: string }) => x.panel).sort()).toEqual(PANEL_INFO.map((p) => p.meta.id).sort());
      for (const x of itf.rows) {
        expect(x.open_ms, x.panel).toBeGreaterThan(0);
        if (x.control === null) continue;
        expect(x.changes, x.panel).toBe(itf.changes);
        expect(x.median_ms, x.panel).toBeGreaterThan(0);
        expect(x.p95_ms, x.panel).toBeGreaterThanOrEqual(x.median_ms);
        // the drag: the browser's own mouse input moved the thumb, and every move changed the slider
        expect(x.drag_changes, x.panel).toBe(itf.changes);
        expect(x.drag_median_ms, x.panel).toBeGreaterThan(0);
        expect(x.drag_p95_ms, x.panel).toBeGreaterThanOrEqual(x.drag_median_ms);
      }
      // the cold round on the first panel, kept beside the warm rows
      expect(itf.warmup.panel).toBe(itf.rows[0].panel);
      expect(itf.warmup.changes).toBe(itf.changes);
      expect(itf.warmup.p95_ms).toBeGreaterThanOrEqual(itf.warmup.median_ms);
      // the floor, both ways, on a page that draws nothing (a shape, not a time)
      expect(itf.floor.median_ms).toBeGreaterThan(0);
      expect(itf.floor.drag_median_ms).toBeGreaterThan(0);
      expect(itf.rows.filter((x: { control: string | null }) => x.control !== null).length).toBeGreaterThanOrEqual(9);
      // first frame over the throttled network: both pages drew, the lab's panel became ready after
      // its first frame, and more than the HTML crossed the throttled link (gzip-compressed: fewer bytes than the files)
      const net = saved.first_frame_network.served.gzip.throttled;
      expect(net.lab.first_frame_ms).toBeGreaterThan(0);
      expect(net.lab.ready_ms).toBeGreaterThanOrEqual(net.lab.first_frame_ms);
      expect(net['three.js'].first_frame_ms).toBeGreaterThan(0);
      expect(net.lab.requests).toBeGreaterThan(5);
      expect(net['three.js'].bytes).toBeLessThan(saved.js_gzip_bytes.three_minimal_scene * 1.2);
      expect(net['three.js'].bytes).toBeGreaterThan(saved.js_gzip_bytes.three_minimal_scene * 0.8);
      expect(table(r)).toMatch(/first frame #\/phong over the network, gzip/);

    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
