/**
 * Every panel's primary view renders alone at a 16:9 slide size (GLView.renderAt) with no
 * error, a picture (more than its background), and the view on screen is left as it was. With
 * EXPORT_PNGS=1 the pictures also go to tests/.out/export-panels to look at (a stretched or
 * cut-off object shows there); moving 8 MB per picture out of the page and encoding it took
 * most of this test's 17 s, so by default the pixels stay in the page.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { navigate, openPage } from './harness.ts';
import { encodePng } from './png.ts';

const OUT = resolve(import.meta.dirname, '../.out/export-panels');
const KEEP = process.env.EXPORT_PNGS === '1';

describe('renderAt(1920, 1080) on every panel', () => {
  it('draws the primary view at that size and restores the on-screen one', async () => {
    const o = await openPage('#/');
    const ids = await o.page.$$eval('a[href^="#/"]', (as) => [...new Set(as.map((a) => a.getAttribute('href')!.slice(2)).filter((id) => /^[a-z]+$/.test(id) && id !== 'lecture'))]);
    expect(ids.length).toBeGreaterThan(4);
    if (KEEP) mkdirSync(OUT, { recursive: true });
    for (const id of ids) {
      await navigate(o.page, `#/${id}`);
      const r = await o.page.evaluate((keep: boolean) => {
        const m = (window as unknown as { __shadingLab: { panel(): { views: Map<string, { canvas: HTMLCanvasElement; renderAt(w: number, h: number): { width: number; height: number; data: Uint8Array } | null }> } } }).__shadingLab.panel();
        const views = [...m.views.values()];
        const v = views.find((x) => x.canvas.hasAttribute('data-primary')) ?? views[0];
        if (!v) return null;
        const size = [v.canvas.width, v.canvas.height];
        const px = v.renderAt(1920, 1080);
        if (!px) return { size, after: [v.canvas.width, v.canvas.height], px: null };
        // pixels that differ from the top-left one (the background) by more than 2 levels
        const d = px.data;
        let drawn = 0;
        for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i]! - d[0]!) + Math.abs(d[i + 1]! - d[1]!) + Math.abs(d[i + 2]! - d[2]!) > 6) drawn++;
        let base64 = '';
        if (keep) {
          let s = '';
          for (let i = 0; i < d.length; i += 0x8000) s += String.fromCharCode(...d.subarray(i, i + 0x8000));
          base64 = btoa(s);
        }
        return { size, after: [v.canvas.width, v.canvas.height], px: { width: px.width, height: px.height, drawn, base64 } };
      }, KEEP);
      if (!r) continue; // a panel without a WebGL view
      expect(r.px, id).not.toBeNull();
      expect([r.px!.width, r.px!.height], id).toEqual([1920, 1080]);
      expect(r.after, id).toEqual(r.size);
      // the object is drawn, not only the background: at least 5 % of the slide
      expect(r.px!.drawn / (1920 * 1080), `${id}: share of the slide drawn`).toBeGreaterThan(0.05);
      if (KEEP) writeFileSync(resolve(OUT, `${id}-1920x1080.png`), encodePng(1920, 1080, new Uint8Array(Buffer.from(r.px!.base64, 'base64'))));
    }
    expect(o.errors).toEqual([]);
    await o.close();
  });
});
