import type { Page } from 'puppeteer';
import { afterAll, describe, expect, it } from 'vitest';
import { TEXT_SCALE_EVENT } from '../../src/plot/figure-text.ts';
import { openPage, type OpenPage } from './harness.ts';

/**
 * Issue 14: every figure's text at the page's text scale, and no two labels of one figure on
 * top of each other, with the figures enlarged as the stage layout will (1920×1080).
 */
const TICK = 16, LABEL = 20;
const ROUTES: Record<string, string> = {
  lambert: '#/lambert?theta=30', // "100 %" used to sit on "θ = 30°"
  phong: '#/phong', // v's handle used to hide its own value
  reflect: '#/reflect?step=4&nlen=1.6',
  lights: '#/lights',
  mach: '#/mach',
  accuracy: '#/accuracy?size=64', // the Pareto labels; a small sweep
};

/** What the shell will do in the stage layout: the text scale on the panel root, big figures. */
async function enlarge(page: Page, width = 700): Promise<void> {
  await page.evaluate(
    (tick, label, w, event) => {
      const root = document.querySelector<HTMLElement>('[data-panel]')!;
      root.style.setProperty('--tick-text', `${tick}px`);
      root.style.setProperty('--label-text', `${label}px`);
      root.style.setProperty('--view-size', `${w}px`);
      for (const s of root.querySelectorAll<SVGSVGElement>('svg[data-plot]')) {
        s.style.width = `${w}px`;
        s.style.maxWidth = 'none';
      }
      // as the shell's applyTextScale: every figure hears that the scale changed
      for (const s of root.querySelectorAll('svg')) s.dispatchEvent(new Event(event));
    },
    TICK,
    LABEL,
    width,
    TEXT_SCALE_EVENT,
  );
  await settle(page);
}

/** Two frames: the resize observers have run, and the declutter after them. */
async function settle(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 50)))));
}

interface TextBox {
  svg: string;
  text: string;
  tick: boolean;
  x: number;
  y: number;
  w: number;
  h: number;
  /** computed font-size times the svg's scale, CSS px */
  px: number;
}

/** Every visible, non-empty text of every svg of the panel, with its rendered box. */
function visibleTexts(page: Page): Promise<TextBox[]> {
  return page.evaluate(() => {
    const out: TextBox[] = [];
    document.querySelectorAll<SVGSVGElement>('[data-panel] svg').forEach((s, i) => {
      if (s.ownerSVGElement) return; // nested svgs are measured with their root
      const vb = s.viewBox.baseVal;
      const r = s.getBoundingClientRect();
      const scale = vb && vb.width > 0 ? Math.min(r.width / vb.width, r.height / vb.height) : 1;
      const name = `${s.getAttribute('data-plot') ?? s.getAttribute('data-overlay') ?? 'svg'}#${i}`;
      for (const t of s.querySelectorAll('text')) {
        const text = (t.textContent ?? '').trim();
        if (!text || getComputedStyle(t).visibility !== 'visible') continue;
        const b = t.getBoundingClientRect();
        if (!(b.width > 0 && b.height > 0)) continue;
        out.push({ svg: name, text, tick: t.getAttribute('data-text') === 'tick', x: b.left, y: b.top, w: b.width, h: b.height, px: parseFloat(getComputedStyle(t).fontSize) * scale });
      }
    });
    return out;
  });
}

/** Pairs of one svg whose boxes overlap by more than half a pixel each way. */
function overlaps(texts: TextBox[]): string[] {
  const out: string[] = [];
  for (let i = 0; i < texts.length; i++)
    for (let j = i + 1; j < texts.length; j++) {
      const a = texts[i]!, b = texts[j]!;
      if (a.svg !== b.svg) continue;
      const ox = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
      const oy = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
      if (ox > 0.5 && oy > 0.5) out.push(`${a.svg}: "${a.text}" on "${b.text}"`);
    }
  return out;
}

describe('figure text at 1920×1080, stage-sized (issue 14)', () => {
  let p: OpenPage | null = null;
  afterAll(async () => {
    await p?.close();
  });

  for (const [id, route] of Object.entries(ROUTES)) {
    it(`${id}: no two labels of one figure overlap, and every tick label is ≥ ${TICK} px`, async () => {
      await p?.close();
      p = await openPage(route, { width: 1920, height: 1080 });
      await enlarge(p.page);
      const texts = await visibleTexts(p.page);
      expect(texts.length, 'some figure text is visible').toBeGreaterThan(3);
      expect(overlaps(texts)).toEqual([]);
      const ticks = texts.filter((t) => t.tick);
      expect(ticks.length, 'tick labels are marked data-text="tick"').toBeGreaterThan(0);
      for (const t of ticks) {
        expect(t.px, `${t.svg} "${t.text}" font size`).toBeGreaterThanOrEqual(TICK - 0.01);
        expect(t.h, `${t.svg} "${t.text}" rendered height`).toBeGreaterThanOrEqual(TICK);
      }
      for (const t of texts.filter((x) => !x.tick)) expect(t.px, `${t.svg} "${t.text}" font size`).toBeGreaterThanOrEqual(LABEL - 0.01);
      expect(p.errors).toEqual([]);
    });
  }

  it('lambert: θ’s label and the table’s labels are all shown, none on another', async () => {
    await p?.close();
    p = await openPage(ROUTES.lambert!, { width: 1920, height: 1080 });
    await enlarge(p.page);
    const cosine = (await visibleTexts(p.page)).filter((t) => t.svg.startsWith('cosine'));
    for (const label of ['θ = 30°', '100 %', '87 %', '50 %', '9 %']) expect(cosine.map((t) => t.text), label).toContain(label);
    expect(overlaps(cosine)).toEqual([]);
  });

  it('phong: v’s value is shown and not under v’s handle', async () => {
    await p?.close();
    p = await openPage('#/phong?phi=10', { width: 1920, height: 1080 });
    await enlarge(p.page);
    const r = await p.page.evaluate(() => {
      const svg = document.querySelector('svg[data-plot="reflection"]')!;
      const dot = svg.querySelector('.handle circle')!.getBoundingClientRect();
      const value = [...svg.querySelectorAll('text')].find((t) => /^\d\.\d+$/.test(t.textContent ?? ''))!;
      const b = value.getBoundingClientRect();
      const overlap = Math.min(b.right, dot.right) - Math.max(b.left, dot.left) > 0.5 && Math.min(b.bottom, dot.bottom) - Math.max(b.top, dot.top) > 0.5;
      return { text: value.textContent, visible: getComputedStyle(value).visibility, overlap };
    });
    expect(r.visible).toBe('visible');
    expect(r.overlap, `${r.text} under the handle`).toBe(false);
  });

  it('phong on a 1280×720 stage: slide 74’s four column headers are all shown, each within its cell, set smaller to fit', async () => {
    // the third column is 256 px there: the headers at the stage's label size are wider than
    // their cells; hidden, two of four went missing (data-fit-width sets them smaller instead)
    await p?.close();
    p = await openPage('#/phong?layout=stage', { width: 1280, height: 720 });
    const r = await p.page.$eval('svg[data-plot="intensity"]', (s) => {
      const scale = s.getBoundingClientRect().width / (s as SVGSVGElement).viewBox.baseVal.width;
      return [...s.querySelectorAll('text[data-fit-width]')].map((t) => ({ text: t.textContent, visible: getComputedStyle(t).visibility, w: t.getBoundingClientRect().width, room: Number(t.getAttribute('data-fit-width')) * scale, fitted: t.hasAttribute('data-fitted') }));
    });
    expect(r.map((x) => x.text)).toEqual(['ρ ambient', 'ρ diffuse', 'ρ specular', 'ρ total']);
    for (const x of r) {
      expect(x.visible, x.text!).toBe('visible');
      expect(x.w, x.text!).toBeLessThanOrEqual(x.room + 0.5);
    }
    expect(r.some((x) => x.fitted), 'some header needed setting smaller').toBe(true);
    expect(p.errors).toEqual([]);
  });

  it('colour on a 1920×1080 stage: the small diagrams’ text is at the stage’s sizes, or set smaller to fit, never their own tiny scale', async () => {
    // the third column is about 200 px wide: drawn at their own scale, "light adds" and the
    // hexcone's angles were 6–8 px on screen
    await p?.close();
    p = await openPage('#/colour?layout=stage', { width: 1920, height: 1080 });
    const texts = (await visibleTexts(p.page)).filter((t) => /^(mixing|hexcone|luminance)#/.test(t.svg));
    expect(texts.map((t) => t.text)).toEqual(expect.arrayContaining(['light adds', 'ink subtracts', '0°', '120°', 'Y = 0.30']));
    const tick = 16.5; // textScale('stage', 1920).tick
    const fitted = await p.page.$$eval('svg:is([data-plot=mixing], [data-plot=hexcone], [data-plot=luminance]) text[data-fitted]', (e) => e.map((t) => t.textContent));
    for (const t of texts) expect(t.px, `${t.svg} "${t.text}"`).toBeGreaterThanOrEqual((fitted.includes(t.text) ? 0.6 : 1) * tick - 0.05);
    expect(overlaps(texts)).toEqual([]);
    expect(p.errors).toEqual([]);
  });

  it('lights: a collapsed plot is neither measured nor decluttered while a control changes', async () => {
    // #/lights collapses its spot plot for a point light (the figure is hidden): each change
    // used to measure its box, a layout of the whole page right after the update's writes
    await p?.close();
    p = await openPage('#/lights', { width: 1280, height: 720 });
    const r = await p.page.evaluate(async () => {
      const hidden = [...document.querySelectorAll<SVGSVGElement>('[data-panel] svg[data-plot]')].filter((s) => s.getBoundingClientRect().width === 0);
      let reads = 0;
      const own = SVGElement.prototype.getBoundingClientRect;
      const measured = function (this: Element): DOMRect {
        if (hidden.includes(this as SVGSVGElement) || hidden.some((h) => h.contains(this))) reads++;
        return own.call(this);
      };
      SVGElement.prototype.getBoundingClientRect = measured;
      const slider = document.querySelector<HTMLInputElement>('[data-panel] form.controls input[type=range]')!;
      for (let i = 0; i < 3; i++) {
        slider.value = String(Number(slider.min) + (Number(slider.max) - Number(slider.min)) * (0.3 + 0.2 * i));
        slider.dispatchEvent(new Event('input', { bubbles: true }));
        await new Promise((q) => requestAnimationFrame(() => requestAnimationFrame(() => q(null))));
      }
      SVGElement.prototype.getBoundingClientRect = own;
      return { hidden: hidden.map((s) => s.dataset.plot), reads };
    });
    expect(r.hidden.length, 'some plot is collapsed at the defaults').toBeGreaterThan(0);
    expect(r.reads, `${r.hidden.join(', ')} measured`).toBe(0);
    expect(p.errors).toEqual([]);
  });

  it('a plot redraws to its new width: viewBox = CSS size, the curve still spans the axes', async () => {
    await p?.close();
    p = await openPage(ROUTES.lambert!, { width: 1920, height: 1080 });
    for (const width of [420, 900]) {
      await enlarge(p.page, width);
      const r = await p.page.$eval('svg[data-plot="cosine"]', (s) => {
        const svg = s as SVGSVGElement;
        const frame = svg.querySelector('.axis rect')!.getBoundingClientRect();
        const curve = svg.querySelector('[data-layer="curve"]') as SVGPathElement;
        const c = curve.getBoundingClientRect();
        const point = svg.querySelector('[data-layer="table0"] circle')!.getBoundingClientRect();
        const label = svg.querySelector('[data-layer="table0"] text')!.getBoundingClientRect();
        return { css: svg.getBoundingClientRect().width, vb: svg.viewBox.baseVal.width, frame: [frame.left, frame.right], curve: [c.left, c.right], point: [point.left + point.width / 2, point.top + point.height / 2], label: [label.left, label.top, label.right, label.bottom] };
      });
      expect(r.css).toBeCloseTo(width, 0);
      expect(r.vb).toBeCloseTo(width, 0);
      // the curve runs over θ = −180°…180°, the whole x axis
      expect(Math.abs(r.curve[0]! - r.frame[0]!), `${width}: left end`).toBeLessThan(2);
      expect(Math.abs(r.curve[1]! - r.frame[1]!), `${width}: right end`).toBeLessThan(2);
      // a point's label moved with its point: within its own height of it
      const [lx0, ly0, lx1, ly1] = r.label as [number, number, number, number];
      const dx = Math.max(lx0 - r.point[0]!, 0, r.point[0]! - lx1), dy = Math.max(ly0 - r.point[1]!, 0, r.point[1]! - ly1);
      expect(Math.hypot(dx, dy), `${width}: label beside its point`).toBeLessThanOrEqual(ly1 - ly0);
    }
    expect(p.errors).toEqual([]);
  });
});
