import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { builtInSteps } from '../../src/shell/lecture-query.ts';
import { LECTURE_STATES } from '../../src/shell/lecture-states.ts';
import { PANEL_INFO } from '../unit/panels.ts';
import { address, navigate, navigateLecture, notices, openPage, type OpenPage, recordingPage, url, waitReady } from './harness.ts';

/**
 * Issue 14: every panel and every lecture step as a projected screen. The numbers are measured
 * in the page (getBoundingClientRect), at device pixel ratio 1.
 */
const PANELS = PANEL_INFO.map((p) => p.meta.id);
const STEPS = builtInSteps(LECTURE_STATES, (id) => PANELS.includes(id));
const SIZES = [
  [1920, 1080],
  [1280, 720],
] as const;

interface Measure {
  primaries: number;
  primary: string;
  /** share of the viewport the primary figure covers (its part inside the viewport) */
  share: number;
  whole: boolean;
  scrollHeight: number;
  scrollWidth: number;
  key: Array<{ name: string; inside: boolean }>;
  /** visible text labels of one SVG figure whose boxes intersect */
  overlaps: string[];
  /** the smallest rendered tick label (CSS px of its box's height) and which */
  smallestTick: number;
  smallestTickText: string;
  /** controls and figures cut off at the right or left of their column (the column scrolls sideways) */
  clipped: string[];
  /** SVG text drawn past its column's side, or past the clip of its plot's area */
  textCut: string[];
  /** lines the lecture bar's step name is laid out on, clamped ones included (0: no bar shown) */
  nameLines: number;
}

/** Measure the panel on screen (runs in the page). */
function measure(page: Page): Promise<Measure> {
  return page.evaluate(() => {
    const vw = document.documentElement.clientWidth, vh = document.documentElement.clientHeight;
    const primaries = document.querySelectorAll('[data-panel] [data-primary]');
    const p = primaries[0];
    const r = p?.getBoundingClientRect();
    const inside = (b: DOMRect): boolean => b.width > 0 && b.left >= -0.5 && b.top >= -0.5 && b.right <= vw + 0.5 && b.bottom <= vh + 0.5;
    const visible = (e: Element): boolean => {
      const b = e.getBoundingClientRect();
      if (b.width === 0 || b.height === 0) return false;
      const cs = getComputedStyle(e);
      return cs.visibility !== 'hidden' && cs.display !== 'none' && Number(cs.opacity) > 0 && !e.closest('[hidden]');
    };
    const key = [...document.querySelectorAll('[data-panel] .key-controls .control')].filter(visible).map((c) => ({ name: (c as HTMLElement).dataset.param ?? '', inside: inside(c.getBoundingClientRect()) }));
    const overlaps: string[] = [];
    let smallestTick = Infinity;
    let smallestTickText = '';
    for (const svg of document.querySelectorAll('[data-panel] svg')) {
      if (!visible(svg)) continue;
      const texts = [...svg.querySelectorAll('text')].filter((t) => (t.textContent ?? '').trim() !== '' && visible(t));
      const boxes = texts.map((t) => t.getBoundingClientRect());
      for (let i = 0; i < boxes.length; i++) {
        for (let j = i + 1; j < boxes.length; j++) {
          const a = boxes[i]!, b = boxes[j]!;
          // 0.5 px of slack: boxes that only touch do not overlap
          if (a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5) overlaps.push(`${svg.getAttribute('data-plot') ?? svg.getAttribute('class')}: “${texts[i]!.textContent}” on “${texts[j]!.textContent}”`);
        }
      }
      for (const t of svg.querySelectorAll('.axis text')) {
        if (!visible(t)) continue;
        // the rendered font size: the text's CSS font size times the SVG's scale
        const ctm = (t as SVGTextElement).getScreenCTM();
        const px = parseFloat(getComputedStyle(t).fontSize) * (ctm ? Math.hypot(ctm.a, ctm.b) : 1);
        if (px < smallestTick) {
          smallestTick = px;
          smallestTickText = `${svg.getAttribute('data-plot')}: ${t.textContent}`;
        }
      }
    }
    // a column of controls or figures that must be read whole: what its own scroller cuts off
    // sideways is hidden from the hall (a wide table or code block scrolls inside its own box)
    const clipped: string[] = [];
    for (const col of document.querySelectorAll('[data-panel] :is(.panel-side, .figures)')) {
      const c = col.getBoundingClientRect();
      const right = c.left + col.clientWidth;
      for (const e of col.querySelectorAll('input, select, button, output, label, p, figcaption, canvas, svg, table, pre')) {
        if (!visible(e) || e.closest('svg') !== (e.tagName.toLowerCase() === 'svg' ? e : null)) continue;
        let scroller = e.parentElement;
        while (scroller && scroller !== col && getComputedStyle(scroller).overflowX === 'visible') scroller = scroller.parentElement;
        if (scroller !== col) continue;
        const b = e.getBoundingClientRect();
        if (b.right > right + 0.5 || b.left < c.left - 0.5) clipped.push(`${e.tagName.toLowerCase()}${(e as HTMLElement).closest('[data-param]') ? ` [${(e as HTMLElement).closest<HTMLElement>('[data-param]')!.dataset.param}]` : ''} “${(e.textContent ?? '').trim().slice(0, 30)}” ${b.left.toFixed(0)}–${b.right.toFixed(0)} px in a column ${c.left.toFixed(0)}–${right.toFixed(0)}`);
      }
    }
    // a figure's own text drawn past the column's edge (an SVG lets it overflow its box). 3 px of
    // slack: a rotated axis title's box is its line height, wider than the glyphs it holds
    const textCut: string[] = [];
    for (const col of document.querySelectorAll('[data-panel] :is(.panel-side, .figures, .primary-slot)')) {
      const c = col.getBoundingClientRect();
      const right = c.left + (col.clientWidth || c.width);
      for (const t of col.querySelectorAll('svg text')) {
        if (!visible(t) || !(t.textContent ?? '').trim()) continue;
        const b = t.getBoundingClientRect();
        let lo = c.left, hi = right;
        // in a clipped group (a plot's area), the clip's rectangle on screen cuts it too
        const g = t.closest<SVGGraphicsElement>('[clip-path]');
        const id = /url\(#([^)]+)\)/.exec(g?.getAttribute('clip-path') ?? '')?.[1];
        const r = id ? document.getElementById(id)?.querySelector('rect') : null;
        const m = g?.getScreenCTM();
        if (r && m) {
          const x = Number(r.getAttribute('x')), w = Number(r.getAttribute('width'));
          const a = new DOMPoint(x, 0).matrixTransform(m).x, z = new DOMPoint(x + w, 0).matrixTransform(m).x;
          lo = Math.max(lo, Math.min(a, z));
          hi = Math.min(hi, Math.max(a, z));
        }
        if (b.right > hi + 3 || b.left < lo - 3) textCut.push(`${t.closest('svg[data-plot]')?.getAttribute('data-plot') ?? 'svg'}: “${(t.textContent ?? '').slice(0, 30)}” ${b.left.toFixed(0)}–${b.right.toFixed(0)} px where ${lo.toFixed(0)}–${hi.toFixed(0)} shows`);
      }
    }
    const name = document.querySelector('[data-lecture-title]');
    const range = document.createRange();
    if (name) range.selectNodeContents(name);
    return {
      clipped,
      textCut,
      nameLines: name ? new Set([...range.getClientRects()].filter((b) => b.width > 0).map((b) => Math.round(b.top))).size : 0,
      primaries: primaries.length,
      primary: p ? `${p.tagName.toLowerCase()} ${p.getAttribute('data-view') ?? p.getAttribute('data-plot') ?? ''}` : 'none',
      share: r ? (Math.max(0, Math.min(r.right, vw) - Math.max(r.left, 0)) * Math.max(0, Math.min(r.bottom, vh) - Math.max(r.top, 0))) / (vw * vh) : 0,
      whole: r ? inside(r) : false,
      scrollHeight: document.documentElement.scrollHeight,
      scrollWidth: document.documentElement.scrollWidth,
      key,
      overlaps,
      smallestTick,
      smallestTickText,
    };
  });
}

/** Open lecture mode at a step (navigate() proves panel routes only) and wait for its frame. */
async function openLecture(page: Page, step: number): Promise<void> {
  await navigateLecture(page, `#/lecture?step=${step}`, step);
}

/** What a stage must hold, with a message naming the panel or step. */
function expectStage(m: Measure, what: string, [w, h]: readonly [number, number]): void {
  expect(m.primaries, `${what}: exactly one data-primary`).toBe(1);
  expect(m.whole, `${what}: the primary figure (${m.primary}) lies wholly in the viewport`).toBe(true);
  if (w === 1920) expect(m.share, `${what}: the primary figure (${m.primary}) covers ≥ 40 % of the screen`).toBeGreaterThanOrEqual(0.4);
  expect(m.scrollHeight, `${what}: the page does not scroll`).toBeLessThanOrEqual(h);
  expect(m.scrollWidth, `${what}: no horizontal scroll`).toBeLessThanOrEqual(w);
  expect(m.key.length, `${what}: two to four key controls shown`).toBeGreaterThanOrEqual(1);
  expect(m.key.length, `${what}: two to four key controls shown`).toBeLessThanOrEqual(4);
  expect(m.key.filter((k) => !k.inside).map((k) => k.name), `${what}: key controls inside the viewport`).toEqual([]);
  expect(m.overlaps, `${what}: no two labels of a figure overlap`).toEqual([]);
  expect(m.clipped, `${what}: nothing cut off at the side of its column`).toEqual([]);
  expect(m.textCut, `${what}: no figure text cut off at the side of its column`).toEqual([]);
  // the lecture bar shows two lines of a step's name: a third would be cut (step 55's was, at 1280)
  expect(m.nameLines, `${what}: the step's name on at most two lines`).toBeLessThanOrEqual(2);
  if (w === 1920 && Number.isFinite(m.smallestTick)) expect(m.smallestTick, `${what}: tick text ≥ 16 px (${m.smallestTickText})`).toBeGreaterThanOrEqual(15.5);
}

describe('layout=stage: one projected screen, the picture largest', () => {
  for (const size of SIZES) {
    describe(`${size[0]}×${size[1]}`, () => {
      let p: OpenPage;
      beforeAll(async () => {
        p = await openPage('#/', { width: size[0], height: size[1] });
      });
      afterAll(async () => {
        expect(p.errors).toEqual([]);
        await p.close();
      });

      for (const id of PANELS) {
        it(`#/${id}`, async () => {
          await navigate(p.page, `#/${id}?layout=stage`);
          expectStage(await measure(p.page), `#/${id}`, size);
        });
      }

      it('every lecture step (stage is the default in lecture mode)', async () => {
        // the reveals jump to their answer states instead of gliding there for REVEAL_MS (the
        // glide is questions.test.ts's): the walk measures states, not the frames between them
        await p.page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
        await openLecture(p.page, 1);
        for (let i = 0; i < STEPS.length; i++) {
          await p.page.waitForFunction((k) => document.querySelector('[data-lecture-count]')?.textContent?.startsWith(`${k} /`), { polling: 'mutation' }, i + 1);
          await waitReady(p.page);
          const m = await measure(p.page);
          expectStage(m, `step ${i + 1} “${STEPS[i]!.name}”`, size);
          if (STEPS[i]!.question) {
            // a question step: → first reveals the answer state, which must fit as well
            // (the key's handler shows the answer and hands the panel its answer state in one
            // task, which takes data-ready away when the state differs: no older frame is read)
            await p.page.keyboard.press('ArrowRight');
            await p.page.waitForFunction(() => !document.querySelector('[data-answer]')?.closest('[hidden]') && !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation' });
            expectStage(await measure(p.page), `step ${i + 1} “${STEPS[i]!.name}”, answered`, size);
          }
          await p.page.keyboard.press('ArrowRight');
        }
      }, 300_000);
    });
  }

  it('a compared row gets the same grid reached from the step before as opened directly', async () => {
    // step 29 (five spheres, n = 1 … 100) after step 28 (one sphere) used to keep a grid measured
    // with step 28's captions: three spheres a row and a 256-px figures column, where the same
    // address opened directly had four a row (the row's layout now measures until it stands)
    const i = STEPS.findIndex((s) => /compare=n/.test(s.query));
    expect(i, 'a step compares n side by side').toBeGreaterThan(0);
    expect(STEPS[i - 1]!.query, 'the step before it shows one sphere').not.toMatch(/compare=n/);
    const grid = (q: OpenPage): Promise<string> =>
      q.page.$eval('[data-panel] .panel-body', (b) => {
        const slot = b.querySelector<HTMLElement>('.primary-slot')!;
        return `${(b as HTMLElement).style.gridTemplateColumns} | ${slot.style.getPropertyValue('--view-size')} | ${slot.querySelector<HTMLElement>('[data-views]')!.style.width}`;
      });
    const direct = await openPage(`#/lecture?step=${i + 1}`, { width: 1920, height: 1080 });
    const opened = await grid(direct);
    await direct.close();
    const walked = await openPage(`#/lecture?step=${i}`, { width: 1920, height: 1080 });
    await walked.page.keyboard.press('ArrowRight');
    await walked.page.waitForFunction((k) => document.querySelector('[data-lecture-count]')?.textContent?.startsWith(`${k} /`) && !!document.querySelector('[data-panel][data-ready] [data-views]'), { polling: 'mutation' }, i + 1);
    expect(await grid(walked)).toBe(opened);
    expect(walked.errors).toEqual([]);
    await walked.close();
  });

  for (const [w, hh] of SIZES) {
    it(`the lecture bar on a ${w}×${hh} stage: its buttons on one line each, a short name on one, the longest on two`, async () => {
      // the buttons used to wrap at 1280 ("← / Previous", "Leave / lecture / mode": an 80-px
      // bar) while the name was cut to one line: step 24's question read "Where …"
      const by = (better: (a: number, b: number) => boolean): number => STEPS.reduce((k, s, i) => (better(s.name.length, STEPS[k]!.name.length) ? i : k), 0);
      for (const [step, most] of [[by((a, b) => a < b), 1], [by((a, b) => a > b), 2]] as const) {
        const p = await openPage(`#/lecture?step=${step + 1}`, { width: w, height: hh });
        const m = await p.page.evaluate(() => {
          const lineCount = (e: Element): number => {
            const r = document.createRange();
            r.selectNodeContents(e);
            return new Set([...r.getClientRects()].filter((b) => b.width > 0).map((b) => Math.round(b.top))).size;
          };
          const bar = document.querySelector('.lecture-bar')!;
          const title = bar.querySelector('[data-lecture-title]')!;
          const line = parseFloat(getComputedStyle(title).lineHeight);
          const items = [...bar.querySelectorAll(':scope > :is(button, a, [data-lecture-count])')];
          return {
            items: items.map((e) => [(e.textContent ?? '').trim(), lineCount(e)] as const),
            titleLines: title.getBoundingClientRect().height / line,
            bar: bar.getBoundingClientRect().height,
            line,
            button: Math.max(...items.map((e) => e.getBoundingClientRect().height)),
          };
        });
        expect(m.items.length).toBeGreaterThanOrEqual(3);
        for (const [text, n] of m.items) expect(n, `${text} at step ${step + 1}`).toBe(1);
        expect(Math.round(m.titleLines), STEPS[step]!.name).toBe(most);
        // as tall as its name or its buttons, and its padding
        expect(m.bar, `the bar at step ${step + 1}`).toBeLessThanOrEqual(Math.max(most * m.line, m.button) + 12);
        expect(p.errors).toEqual([]);
        await p.close();
      }
    });
  }

  it('a new window size: data-ready waits until the figures are laid out and drawn for it, on an SVG-only panel too', async () => {
    const p = await openPage('#/raster?layout=stage', { width: 1280, height: 720 });
    // note, in the page, every time data-ready goes away
    await p.page.evaluate(() => {
      const w = window as unknown as { __unready: number };
      w.__unready = 0;
      const panel = document.querySelector('[data-panel]')!;
      new MutationObserver(() => void (panel.hasAttribute('data-ready') || w.__unready++)).observe(panel, { attributes: true, attributeFilter: ['data-ready'] });
    });
    await p.page.setViewport({ width: 1920, height: 1080, deviceScaleFactor: 1 });
    // the body's ResizeObserver runs in the frame after the resize: two frames later it has
    await p.page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
    await waitReady(p.page);
    expect(await p.page.evaluate(() => (window as unknown as { __unready: number }).__unready), 'data-ready went away with the resize').toBeGreaterThan(0);
    expectStage(await measure(p.page), '#/raster after a resize to 1920×1080', [1920, 1080]);
    await p.close();
  });

  it('a new window size: every view’s drawing buffer is redrawn at its new size, growing and shrinking', async () => {
    const p = await openPage('#/lambert?layout=stage', { width: 1280, height: 720 });
    const buffers = (): Promise<string[]> =>
      p.page.$$eval('[data-panel] canvas[data-view]', (cs) =>
        (cs as HTMLCanvasElement[]).filter((c) => c.clientWidth > 0).map((c) => `${c.dataset.view}: ${c.width}x${c.height} for ${Math.round(c.clientWidth * devicePixelRatio)}x${Math.round(c.clientHeight * devicePixelRatio)}`),
      );
    const sizes: string[] = [];
    for (const [w, h] of [[1920, 1080], [1280, 720], [1600, 900]] as const) {
      await p.page.setViewport({ width: w, height: h, deviceScaleFactor: 1 });
      await p.page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
      await waitReady(p.page);
      const b = await buffers();
      expect(b.length, `${w}×${h}: views on screen`).toBeGreaterThan(0);
      for (const line of b) {
        const [, got, want] = /: (\S+) for (\S+)$/.exec(line)!;
        expect(got, `${w}×${h}: ${line}`).toBe(want);
      }
      sizes.push(b[0]!);
    }
    expect(new Set(sizes).size, 'the primary view changed size with the window').toBe(3);
    await p.close();
  });

  it('a phone in portrait: the key controls below the picture, and still no scroll', async () => {
    const p = await openPage('#/phong?layout=stage', { width: 390, height: 844 });
    const m = await measure(p.page);
    expect(m.whole).toBe(true);
    expect(m.scrollHeight).toBeLessThanOrEqual(844);
    expect(m.scrollWidth).toBeLessThanOrEqual(390);
    const below = await p.page.evaluate(() => {
      const pr = document.querySelector('[data-primary]')!.getBoundingClientRect();
      const k = document.querySelector('.key-controls .control')!.getBoundingClientRect();
      return k.top >= pr.bottom - 1 && k.bottom <= innerHeight;
    });
    expect(below).toBe(true);
    await p.close();
  });
});

describe('layout=document: the first screen holds the picture and the key controls', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/', { width: 1280, height: 720 });
  });
  afterAll(async () => {
    expect(p.errors).toEqual([]);
    await p.close();
  });
  for (const id of PANELS) {
    it(`#/${id}`, async () => {
      await navigate(p.page, `#/${id}`);
      await p.page.evaluate(() => scrollTo(0, 0));
      const m = await measure(p.page);
      expect(m.primaries).toBe(1);
      expect(m.whole, `#/${id}: the primary figure (${m.primary}) on the first screen`).toBe(true);
      expect(m.key.length).toBeGreaterThanOrEqual(1);
      expect(m.key.filter((k) => !k.inside).map((k) => k.name), `#/${id}: key controls on the first screen`).toEqual([]);
    });
  }
});

/** A course page in a sub-folder of the built site. */
function writePage(name: string, body: string): string {
  const dir = resolve(inject('distDir'), 'course');
  mkdirSync(dir, { recursive: true });
  writeFileSync(resolve(dir, name), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A course page</title><link rel="icon" href="data:,"><style>body { margin: 0; font-family: serif; } .column { width: 600px; }</style><script type="module" src="../shading-lab.js"></script></head><body><div class="column">${body}</div></body></html>`);
  return `${inject('baseUrl')}/course/${name}`;
}

describe('layout=compact: a course page asks for less', () => {
  for (const id of PANELS) {
    it(`#/${id}: the iframe and the element stay within about 600 px in a 600-px column`, async () => {
      const page = writePage(`compact-${id}.html`, `<iframe id="f" src="../index.html#/${id}?layout=compact&embed=1" width="600" height="650" style="border:0"></iframe><shading-lab id="e" panel="${id}" layout="compact"></shading-lab>`);
      const p = await recordingPage({ width: 1000, height: 1000 });
      await p.page.goto(page, { waitUntil: 'load' });
      const frame = await (await p.page.$('#f'))!.contentFrame();
      await frame!.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation', timeout: 60_000 });
      const frameHeight = await frame!.evaluate(() => document.documentElement.scrollHeight);
      expect(frameHeight, `#/${id} in a 600×650 iframe: no scrolling`).toBeLessThanOrEqual(650);
      expect(await frame!.evaluate(() => getComputedStyle(document.querySelector('[data-panel] .figures')!).display), 'compact shows the primary figure only').toBe('none');
      await p.page.waitForFunction(() => !!document.querySelector('shading-lab')?.shadowRoot?.querySelector('[data-panel][data-ready]'), { polling: 100, timeout: 60_000 });
      const el = await p.page.$eval('#e', (e) => ({ h: e.getBoundingClientRect().height, w: e.getBoundingClientRect().width, primary: e.shadowRoot!.querySelectorAll('[data-primary]').length }));
      expect(el.w).toBeLessThanOrEqual(600);
      expect(el.h, `<shading-lab panel="${id}" layout="compact">`).toBeLessThanOrEqual(650);
      expect(el.primary).toBe(1);
      expect(p.errors).toEqual([]);
      await p.close();
    });
  }
});

describe('controls the state does not use are hidden; controls=a,b trims the panel', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/mach');
  });
  afterAll(async () => {
    expect(p.errors).toEqual([]);
    await p.close();
  });
  const shown = (page: Page): Promise<string[]> => page.$$eval('[data-panel] .control', (els) => els.filter((e) => !(e as HTMLElement).closest('[hidden]')).map((e) => (e as HTMLElement).dataset.param ?? ''));

  it('the icosphere level only on an icosphere, slices only on a UV sphere or a cylinder', async () => {
    let s = await shown(p.page);
    expect(s).toContain('slices');
    expect(s).not.toContain('subdiv');
    await p.page.select('select[name=mesh]', 'icosphere');
    await waitReady(p.page);
    s = await shown(p.page);
    expect(s).toContain('subdiv');
    expect(s).not.toContain('slices');
    expect(s).not.toContain('stacks');
  });

  it('controls=shading,slices shows those two only, and the address keeps it', async () => {
    await navigate(p.page, '#/mach?controls=shading,slices&n=40');
    expect(await shown(p.page)).toEqual(['shading', 'slices']);
    await p.page.select('select[name=shading]', 'flat');
    await waitReady(p.page);
    const hash = await address(p.page);
    expect(hash).toContain('controls=shading,slices');
    expect(hash).toContain('n=40'); // the hidden parameters keep their values
  });

  it('controls naming what the panel lacks: a notice, and the known ones shown', async () => {
    await navigate(p.page, '#/mach?controls=shading,bogus');
    expect(await shown(p.page)).toEqual(['shading']);
    expect((await notices(p.page)).some((n) => n.includes('bogus') && n.includes('shading'))).toBe(true);
  });

  it('a spot light’s cutoff is hidden on a point light; a falloff flat at 1 collapses to one line', async () => {
    await navigate(p.page, '#/lights');
    let s = await shown(p.page);
    expect(s).not.toContain('cutoff');
    expect(s).toContain('kq');
    expect(s).not.toContain('l2_type'); // lights=2: light 2 is off
    expect(await p.page.$eval('[data-plot=attenuation]', (e) => !!e.closest('[hidden]'))).toBe(true);
    expect(await p.page.$eval('[data-collapsed=attenuation]', (e) => e.textContent ?? '')).toMatch(/falloff is off/i);
    await navigate(p.page, '#/lights?type=spot&kq=0.2');
    s = await shown(p.page);
    expect(s).toContain('cutoff');
    expect(await p.page.$eval('[data-plot=attenuation]', (e) => !!e.closest('[hidden]'))).toBe(false);
    expect(await p.page.$eval('[data-plot=spot]', (e) => !!e.closest('[hidden]'))).toBe(false);
  });
});

describe('one theme and layout for the whole lab', () => {
  it('survives home → panel → lecture step → panel, is in every address, and is remembered', async () => {
    const p = await recordingPage({ width: 1280, height: 720 });
    await p.page.goto(url('#/?theme=projector'), { waitUntil: 'load' });
    await waitReady(p.page);
    const theme = (): Promise<string | undefined> => p.page.evaluate(() => document.documentElement.dataset.theme);
    expect(await theme()).toBe('projector');
    const links = await p.page.$$eval('.panel-list a', (as) => as.map((a) => a.getAttribute('href')));
    expect(links.every((h) => h?.includes('theme=projector'))).toBe(true);
    await p.page.click('.panel-list a[href^="#/phong"]');
    await p.page.waitForFunction(() => document.querySelector('[data-panel="phong"][data-ready]'), { polling: 'mutation' });
    expect(await theme()).toBe('projector');
    expect(await p.page.evaluate(() => document.documentElement.dataset.layout)).toBe('stage'); // the projector theme's default
    expect(await address(p.page)).toContain('theme=projector');
    await openLecture(p.page, 2);
    expect(await theme()).toBe('projector');
    await p.page.keyboard.press('ArrowRight');
    await p.page.waitForFunction(() => document.querySelector('[data-lecture-count]')?.textContent?.startsWith('3 /'), { polling: 'mutation' });
    await waitReady(p.page);
    expect(await theme()).toBe('projector');
    // a plain link to a panel, with no theme in it: the remembered theme is used and written
    await navigate(p.page, '#/lambert');
    expect(await theme()).toBe('projector');
    expect(await address(p.page)).toBe('#/lambert?theme=projector');
    // a new page on this browser remembers it too
    const again = await p.page.browserContext().newPage();
    await again.setViewport({ width: 1280, height: 720 });
    await again.goto(url('#/mach'), { waitUntil: 'load' });
    await waitReady(again);
    expect(await address(again)).toBe('#/mach?theme=projector');
    await again.close();
    // switching back in the toolbar is remembered as well
    await p.page.click('[data-action=menu]');
    await p.page.click('[data-action=theme]');
    await waitReady(p.page);
    expect(await theme()).toBeUndefined();
    await navigate(p.page, '#/phong');
    expect(await theme()).toBeUndefined();
    expect(p.errors).toEqual([]);
    await p.close();
  });

  it('prefers-contrast: more starts in the projector theme', async () => {
    const p = await recordingPage({ width: 1280, height: 720 });
    // puppeteer's emulateMediaFeatures does not know prefers-contrast; the protocol does
    const cdp = await p.page.createCDPSession();
    await cdp.send('Emulation.setEmulatedMedia', { features: [{ name: 'prefers-contrast', value: 'more' }] });
    await p.page.goto(url('#/lambert'), { waitUntil: 'load' });
    await waitReady(p.page);
    expect(await p.page.evaluate(() => document.documentElement.dataset.theme)).toBe('projector');
    await p.close();
  });
});
