/**
 * "Save as PNG…" (issue 14): the figures as laid out, and the primary view rendered alone at a
 * slide size — really rendered at that drawing-buffer size, the sphere round and whole.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openPage, readView, waitReady, type OpenPage } from './harness.ts';
import { decodePng } from './png.ts';

const OUT = resolve(import.meta.dirname, '../.out/export');

interface Download {
  name: string;
  png: { width: number; height: number; data: Uint8Array };
}

/** Press a button of the PNG menu and catch the file it offers (the anchor's click). */
async function exportWith(page: Page, action: string, prepare?: () => void): Promise<{ download: Download | null; status: string }> {
  if (prepare) await page.evaluate(prepare);
  await page.evaluate(() => {
    const w = window as unknown as { __download: Promise<{ name: string; base64: string }> | null };
    w.__download = new Promise((resolveDl) => {
      HTMLAnchorElement.prototype.click = function (this: HTMLAnchorElement) {
        const name = this.download;
        void fetch(this.href)
          .then((r) => r.arrayBuffer())
          .then((b) => {
            let s = '';
            const u = new Uint8Array(b);
            for (let i = 0; i < u.length; i += 0x8000) s += String.fromCharCode(...u.subarray(i, i + 0x8000));
            resolveDl({ name, base64: btoa(s) });
          });
      };
    });
  });
  const opener = await page.$('[data-action=png]');
  if ((await opener!.evaluate((e) => e.getAttribute('aria-expanded'))) !== 'true') await opener!.click();
  const before = await page.$eval('.toolbar-wrap [role=status]', (e) => e.textContent ?? '');
  await page.click(`[data-export=${action}]`);
  await page.waitForFunction((b) => {
    const t = document.querySelector('.toolbar-wrap [role=status]')?.textContent ?? '';
    return t !== '' && t !== b;
  }, { polling: 50, timeout: 60_000 }, before);
  const status = await page.$eval('.toolbar-wrap [role=status]', (e) => e.textContent ?? '');
  if (!status.startsWith('Saved') && !status.startsWith('This GPU')) return { download: null, status };
  const dl = await page.evaluate(() => (window as unknown as { __download: Promise<{ name: string; base64: string }> }).__download);
  const bytes = Buffer.from(dl.base64, 'base64');
  mkdirSync(OUT, { recursive: true });
  writeFileSync(resolve(OUT, dl.name), bytes); // to look at
  return { download: { name: dl.name, png: decodePng(bytes) }, status };
}

/** The lit disc's extent: columns and rows with a pixel well above the background's. */
function discExtent(png: Download['png']): { width: number; height: number; cx: number; cy: number } {
  const { width, height, data } = png;
  const bg = [data[0]!, data[1]!, data[2]!];
  let x0 = width, x1 = -1, y0 = height, y1 = -1;
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      const i = (y * width + x) * 4;
      if (Math.abs(data[i]! - bg[0]!) + Math.abs(data[i + 1]! - bg[1]!) + Math.abs(data[i + 2]! - bg[2]!) > 24) {
        if (x < x0) x0 = x;
        if (x > x1) x1 = x;
        if (y < y0) y0 = y;
        if (y > y1) y1 = y;
      }
    }
  return { width: x1 - x0 + 1, height: y1 - y0 + 1, cx: (x0 + x1 + 1) / 2, cy: (y0 + y1 + 1) / 2 };
}

describe('Save as PNG… on #/lambert', () => {
  let o: OpenPage;
  beforeAll(async () => {
    o = await openPage('#/lambert?theta=0');
  });
  afterAll(async () => {
    await o.close();
  });

  it('the button opens a labelled group of native buttons, and Escape closes it', async () => {
    const opener = await o.page.$('[data-action=png]');
    await opener!.focus();
    await o.page.keyboard.press('Enter');
    const menu = await o.page.$eval('.png-menu', (e) => ({ hidden: (e as HTMLElement).hidden, label: e.getAttribute('aria-label'), focused: document.activeElement?.getAttribute('data-export') }));
    expect(menu).toEqual({ hidden: false, label: 'Save as PNG', focused: 'figures' });
    expect(await o.page.$eval('[data-action=png]', (e) => e.getAttribute('aria-expanded'))).toBe('true');
    expect(await o.page.$eval('[data-export-size]', (e) => [(e as HTMLSelectElement).value, document.querySelector(`label[for="${e.id}"]`)?.textContent])).toEqual(['1920x1080', 'Size']);
    await o.page.keyboard.press('Escape');
    expect(await o.page.$eval('.png-menu', (e) => (e as HTMLElement).hidden)).toBe(true);
    expect(await o.page.evaluate(() => document.activeElement?.getAttribute('data-action'))).toBe('png');
  });

  it('"View alone" renders 1920×1080 for real: a round, whole, centred sphere; the view on screen is as before', async () => {
    const before = await readView(o.page, 'sphere');
    const { download, status } = await exportWith(o.page, 'size');
    expect(status).toMatch(/^Saved lambert-1920x1080-theta=0\.png/);
    const png = download!.png;
    expect([png.width, png.height]).toEqual([1920, 1080]);
    const d = discExtent(png);
    // SPHERE_FILL 0.9 of the shorter side; a stretched sphere would be ~1.78 times wider
    expect(Math.abs(d.width - d.height)).toBeLessThanOrEqual(2);
    expect(d.height).toBeGreaterThan(0.85 * 1080);
    expect(d.height).toBeLessThan(0.95 * 1080);
    expect(Math.abs(d.cx - 960)).toBeLessThanOrEqual(1);
    expect(Math.abs(d.cy - 540)).toBeLessThanOrEqual(1);
    // the on-screen size is back, and the same frame is drawn there
    await waitReady(o.page);
    expect(await o.page.$eval('canvas[data-view=sphere]', (c) => [(c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height])).toEqual([before.width, before.height]);
    const after = await readView(o.page, 'sphere');
    expect(Buffer.compare(Buffer.from(after.data), Buffer.from(before.data))).toBe(0);
  });

  it('every size of the chooser comes out at that size', async () => {
    for (const size of ['1280x720', '1080x1080']) {
      await o.page.select('[data-export-size]', size);
      const r = await exportWith(o.page, 'size');
      const [w, h] = size.split('x').map(Number);
      expect([r.download!.png.width, r.download!.png.height], size).toEqual([w, h]);
      expect(r.download!.name).toBe(`lambert-${size}-theta=0.png`);
      const d = discExtent(r.download!.png);
      expect(Math.abs(d.width - d.height), size).toBeLessThanOrEqual(2);
    }
  });

  it('a size beyond what the GPU draws is scaled down with a message; a bad size uses the default', async () => {
    await o.page.select('[data-export-size]', '3840x2160');
    const clamped = await exportWith(o.page, 'size', () => {
      const lab = (window as unknown as { __shadingLab: { panel(): { views: Map<string, { maxRenderSize(): number }> } } }).__shadingLab;
      lab.panel().views.get('sphere')!.maxRenderSize = () => 1000;
    });
    expect(clamped.status).toMatch(/cannot draw 3840 × 2160: saved .* at 1000 × 562/);
    expect([clamped.download!.png.width, clamped.download!.png.height]).toEqual([1000, 562]);
    const bad = await exportWith(o.page, 'size', () => {
      const lab = (window as unknown as { __shadingLab: { panel(): { views: Map<string, { maxRenderSize?: unknown }> } } }).__shadingLab;
      delete lab.panel().views.get('sphere')!.maxRenderSize; // the prototype's again
      const sel = document.querySelector('[data-export-size]') as HTMLSelectElement;
      sel.append(new Option('junk', '99999xabc'));
      sel.value = '99999xabc';
    });
    expect([bad.download!.png.width, bad.download!.png.height]).toEqual([1920, 1080]);
    expect(o.errors).toEqual([]);
  });

  it('"Figures as laid out" composites the view and the SVG diagram and plot at their places', async () => {
    await waitReady(o.page);
    const frame = await readView(o.page, 'sphere');
    const layout = await o.page.evaluate(() => {
      const root = document.querySelector('section[data-panel]')!;
      const els = [...root.querySelectorAll('canvas[data-view], svg')].filter((e) => !e.parentElement?.closest('svg'));
      const rs = els.map((e) => e.getBoundingClientRect());
      const left = Math.min(...rs.map((r) => r.left)), top = Math.min(...rs.map((r) => r.top));
      const right = Math.max(...rs.map((r) => r.right)), bottom = Math.max(...rs.map((r) => r.bottom));
      const c = root.querySelector('canvas[data-view=sphere]')!.getBoundingClientRect();
      return { width: right - left, height: bottom - top, canvas: { x: c.left - left, y: c.top - top }, svgs: els.filter((e) => e instanceof SVGSVGElement).map((e) => { const r = e.getBoundingClientRect(); return { x: r.left - left, y: r.top - top, w: r.width, h: r.height }; }) };
    });
    const { download, status } = await exportWith(o.page, 'figures');
    const pad = 12;
    const png = download!.png;
    expect(status).toMatch(/^Saved lambert-figures-\d+x\d+-theta=0\.png/);
    expect([png.width, png.height]).toEqual([Math.round(layout.width + 2 * pad), Math.round(layout.height + 2 * pad)]);
    // the view's pixels, exactly, where the canvas sits
    const ox = Math.round(layout.canvas.x + pad), oy = Math.round(layout.canvas.y + pad);
    let differ = 0;
    for (let y = 0; y < frame.height; y++)
      for (let x = 0; x < frame.width; x++)
        for (let k = 0; k < 3; k++) if (png.data[((oy + y) * png.width + ox + x) * 4 + k] !== frame.data[(y * frame.width + x) * 4 + k]) differ++;
    expect(differ).toBe(0);
    // each SVG left marks of more than one colour where it sits (strokes, text, fills)
    expect(layout.svgs.length).toBeGreaterThanOrEqual(2);
    for (const s of layout.svgs) {
      const colours = new Set<number>();
      for (let y = Math.round(s.y + pad); y < s.y + pad + s.h; y += 2)
        for (let x = Math.round(s.x + pad); x < s.x + pad + s.w; x += 2) {
          const i = (y * png.width + x) * 4;
          colours.add((png.data[i]! << 16) | (png.data[i + 1]! << 8) | png.data[i + 2]!);
        }
      expect(colours.size, JSON.stringify(s)).toBeGreaterThan(8);
    }
    expect(o.errors).toEqual([]);
  });
});
