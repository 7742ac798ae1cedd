import { writeFileSync, mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { encodeColour, toByte } from '../../src/model/encode.ts';
import { lambertRatio } from '../../src/model/lambert.ts';
import { dot, normalize } from '../../src/model/vec.ts';
import { lightDirView } from '../../src/panels/lambert/model.ts';
import { SPHERE_FILL } from '../../src/panels/lambert/scene.ts';
import { compareGolden } from './golden.ts';
import { recordingPage, type Frame } from './harness.ts';
import { decodePng } from './png.ts';

/** A course page in a sub-folder of the built site, loading ../shading-lab.js. */
function writePage(name: string, body: string): string {
  const dir = resolve(inject('distDir'), 'course');
  mkdirSync(dir, { recursive: true });
  writeFileSync(
    resolve(dir, name),
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A course page</title><link rel="icon" href="data:,">
<style>body { font-family: serif; margin: 1rem; } shading-lab { --view-size: 160px; margin: 0 0 1.5rem; max-width: 980px; border: 1px solid #999; }</style>
<script type="module" src="../shading-lab.js"></script></head>
<body><main><h1>Lambert's law, twenty ways</h1>
${body}
</main></body></html>`,
  );
  return `${inject('baseUrl')}/course/${name}`;
}

interface Case {
  theta: number;
  kd: number;
  light: [number, number, number];
  clamp: boolean;
}

const CASES: Case[] = Array.from({ length: 20 }, (_, i) => ({
  theta: -85 + 9 * i,
  kd: [1, 0.8, 0.6, 0.45][i % 4]!,
  light: (i % 5 === 3 ? [1, 0.6, 0.2] : [1, 1, 1]) as [number, number, number],
  clamp: i % 7 !== 6,
}));

function paramsOf(c: Case): string {
  return `theta=${c.theta}&kd=${c.kd}${c.light[1] !== 1 ? `&light=${c.light.join(',')}` : ''}${c.clamp ? '' : '&clamp=0'}`;
}

interface Opened {
  page: Page;
  errors: string[];
  warnings: string[];
  requests: string[];
}

async function open(url: string): Promise<Opened> {
  const { page, errors, requests } = await recordingPage({ width: 1100, height: 800 });
  const warnings: string[] = [];
  page.on('console', (m) => {
    if (m.type() !== 'error') warnings.push(m.text());
  });
  await page.goto(url, { waitUntil: 'load' });
  return { page, errors, warnings, requests };
}

/**
 * Wait until element i has its panel mounted and drawn. `live` (its views hold contexts) is
 * needed too: a suspended panel is ready as a picture, until it comes back on screen.
 */
async function elementReady(page: Page, i: number, live = true): Promise<void> {
  await page.waitForFunction((k, l) => {
    const e = document.querySelectorAll('shading-lab')[k];
    return !!e?.shadowRoot?.querySelector('[data-panel][data-ready]') && (!l || e.live);
  }, { polling: 50, timeout: 60_000 }, i, live);
}

async function readElementView(page: Page, i: number, view: string): Promise<Frame> {
  const r = await page.evaluate((k, v) => document.querySelectorAll('shading-lab')[k]!.readView(v), i, view);
  if (!r) throw new Error(`element ${i}: view ${view} could not be read`);
  return { width: r.width, height: r.height, data: new Uint8Array(Buffer.from(r.base64, 'base64')) };
}

async function elementReadout(page: Page, i: number, name: string): Promise<number> {
  return page.evaluate((k, n) => Number(document.querySelectorAll('shading-lab')[k]!.shadowRoot!.querySelector(`[data-readout="${n}"]`)?.getAttribute('data-value')), i, name);
}

/** elements whose views hold GL contexts now */
async function liveCount(page: Page): Promise<number> {
  return page.evaluate(() => [...document.querySelectorAll('shading-lab')].filter((e) => e.live).length);
}

/** The picture a suspended view leaves on screen, or null when the view is live. */
async function readSnapshot(page: Page, i: number, view: string): Promise<Frame | null> {
  const r = await page.evaluate(
    (k, v) => {
      const c = document.querySelectorAll('shading-lab')[k]!.shadowRoot!.querySelector(`canvas[data-snapshot="${v}"]`) as HTMLCanvasElement | null;
      if (!c) return null;
      const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let s = '';
      for (let j = 0; j < d.length; j += 0x8000) s += String.fromCharCode(...d.subarray(j, j + 0x8000));
      return { width: c.width, height: c.height, base64: btoa(s) };
    },
    i,
    view,
  );
  return r && { width: r.width, height: r.height, data: new Uint8Array(Buffer.from(r.base64, 'base64')) };
}

describe('a course page with 20 <shading-lab> elements', () => {
  let o: Opened;
  beforeAll(async () => {
    o = await open(writePage('twenty.html', CASES.map((c) => `<shading-lab panel="lambert" params="${paramsOf(c).replace(/&/g, '&amp;')}"></shading-lab>`).join('\n')));
  });
  afterAll(async () => {
    await o.page.close();
  });

  it('shows each of the 20 panels correctly when it is on screen (its own golden), with far fewer than 16 live contexts', async () => {
    let most = 0;
    for (let i = 0; i < CASES.length; i++) {
      await o.page.evaluate((k) => document.querySelectorAll('shading-lab')[k]!.scrollIntoView({ block: 'start' }), i);
      await elementReady(o.page, i);
      const f = await readElementView(o.page, i, 'sphere');
      expect([f.width, f.height]).toEqual([160, 160]);
      const r = await compareGolden(o.page, `embed-${String(i).padStart(2, '0')}`, f);
      expect(r.badPixels, `element ${i}: ${r.message}`).toBe(0);
      // and the centre pixel against the model, k_d · I · (n·l) at its pixel centre's normal
      // (so the golden cannot bless a wrong frame)
      const c = CASES[i]!;
      const off = 0.5 / ((f.width / 2) * SPHERE_FILL);
      const n = normalize([off, -off, Math.sqrt(1 - 2 * off * off)]);
      const nl = dot(n, lightDirView(c.theta));
      const v = c.kd * (c.clamp ? Math.max(0, nl) : nl);
      const centre = ((f.height / 2) * f.width + f.width / 2) * 4;
      if (v >= 0) {
        const want = encodeColour([v * c.light[0], v * c.light[1], v * c.light[2]], { gamma: false });
        for (let ch = 0; ch < 3; ch++) expect(Math.abs(f.data[centre + ch]! - toByte(want[ch]!)), `element ${i} channel ${ch}`).toBeLessThanOrEqual(1);
      }
      expect(await elementReadout(o.page, i, 'ratio')).toBe(lambertRatio(c.theta, c.clamp));
      most = Math.max(most, await liveCount(o.page));
    }
    expect(most).toBeLessThanOrEqual(8);
    expect(most).toBeGreaterThanOrEqual(1);
  });

  it('rebuilds a panel that comes back on screen, still correct', async () => {
    await o.page.evaluate(() => document.querySelectorAll('shading-lab')[0]!.scrollIntoView({ block: 'start' }));
    await elementReady(o.page, 0);
    const f = await readElementView(o.page, 0, 'sphere');
    expect((await compareGolden(o.page, 'embed-00', f)).badPixels).toBe(0);
    expect(await o.page.evaluate(() => document.querySelectorAll('shading-lab')[19]!.live)).toBe(false);
  });

  it('over the context budget, an on-screen panel shows a correct picture and comes back live when touched', async () => {
    await o.page.evaluate(() => {
      (customElements.get('shading-lab') as unknown as { maxLive: number }).maxLive = 2;
    });
    await o.page.setViewport({ width: 1100, height: 3300, deviceScaleFactor: 1 }); // four panels on screen at once
    await o.page.evaluate(() => window.scrollTo(0, 0));
    await o.page.waitForFunction(() => [...document.querySelectorAll('shading-lab')].filter((e) => e.live).length === 2, { polling: 50 });
    const onScreen = await o.page.evaluate(() => [...document.querySelectorAll('shading-lab')].map((e, i) => [i, e.getBoundingClientRect()] as const).filter(([, r]) => r.bottom > 0 && r.top < innerHeight).map(([i]) => i));
    expect(onScreen.length).toBeGreaterThanOrEqual(3);
    let pictures = 0;
    for (const i of onScreen) {
      await elementReady(o.page, i, false);
      const live = await o.page.evaluate((k) => document.querySelectorAll('shading-lab')[k]!.live, i);
      const f = live ? await readElementView(o.page, i, 'sphere') : await readSnapshot(o.page, i, 'sphere');
      expect(f, `element ${i} shows neither a view nor a picture`).not.toBeNull();
      if (!live) pictures++;
      const r = await compareGolden(o.page, `embed-${String(i).padStart(2, '0')}`, f!);
      expect(r.badPixels, `element ${i} (${live ? 'live' : 'picture'}): ${r.message}`).toBe(0);
    }
    expect(pictures).toBeGreaterThanOrEqual(1);
    // touch a suspended one: it gets a context back (another one gives its up) and is still right
    const sleeping = await o.page.evaluate((ids) => ids.find((k) => !document.querySelectorAll('shading-lab')[k]!.live) ?? -1, onScreen);
    expect(sleeping).toBeGreaterThanOrEqual(0);
    await o.page.evaluate((k) => document.querySelectorAll('shading-lab')[k]!.dispatchEvent(new PointerEvent('pointerdown', { bubbles: true })), sleeping);
    await o.page.waitForFunction((k) => document.querySelectorAll('shading-lab')[k]!.live && !document.querySelectorAll('shading-lab')[k]!.shadowRoot!.querySelector('canvas[data-snapshot]'), { polling: 50 }, sleeping);
    await elementReady(o.page, sleeping);
    const f = await readElementView(o.page, sleeping, 'sphere');
    expect((await compareGolden(o.page, `embed-${String(sleeping).padStart(2, '0')}`, f)).badPixels).toBe(0);
    expect(await liveCount(o.page)).toBe(2);
    await o.page.setViewport({ width: 1100, height: 800, deviceScaleFactor: 1 });
  });

  it('never ran out of WebGL contexts and had no errors', () => {
    expect(o.warnings.filter((w) => /too many active webgl contexts|context lost/i.test(w))).toEqual([]);
  });

  it('loaded only the lambert panel’s chunk, and not the lab’s own page script', () => {
    const panels = new Set(o.requests.map((u) => /\/assets\/panel-([a-z0-9_]+)-/.exec(u)?.[1]).filter(Boolean));
    expect([...panels]).toEqual(['lambert']);
    expect(o.requests.filter((u) => /\/assets\/index-/.test(u))).toEqual([]);
    expect(o.requests.some((u) => u.endsWith('/shading-lab.js'))).toBe(true);
    expect(o.requests.every((u) => u.startsWith(inject('baseUrl')))).toBe(true);
  });
});

describe('one <shading-lab> element driven by the page’s script', () => {
  let o: Opened;
  beforeAll(async () => {
    o = await open(writePage('one.html', '<shading-lab panel="lambert" params="theta=60&amp;kd=1"></shading-lab><div style="height: 4000px"></div><p id="end">end</p>'));
    await elementReady(o.page, 0);
  });
  afterAll(async () => {
    await o.page.close();
  });

  const setAttr = (name: string, value: string): Promise<void> =>
    o.page.evaluate(
      (n, v) => {
        const el = document.querySelector('shading-lab')!;
        el.shadowRoot?.querySelector('[data-panel]')?.removeAttribute('data-ready');
        el.setAttribute(n, v);
      },
      name,
      value,
    );

  it('follows a change of its params attribute', async () => {
    expect(await elementReadout(o.page, 0, 'ratio')).toBe(lambertRatio(60));
    await setAttr('params', 'theta=0&kd=0.5');
    await elementReady(o.page, 0);
    expect(await elementReadout(o.page, 0, 'ratio')).toBe(1);
    expect(await elementReadout(o.page, 0, 'diffuse')).toBe(0.5);
    expect(await o.page.evaluate(() => (document.querySelector('shading-lab')!.shadowRoot!.querySelector('input[type=range][name=kd]') as HTMLInputElement).value)).toBe('0.5');
  });

  it('follows a change of its panel attribute, with a notice for an unknown panel', async () => {
    await setAttr('panel', 'nosuchpanel');
    await o.page.waitForFunction(() => document.querySelector('shading-lab')!.shadowRoot!.querySelector('[role=alert]')?.textContent?.includes('nosuchpanel'), { polling: 50 });
    expect(await o.page.evaluate(() => document.querySelector('shading-lab')!.shadowRoot!.querySelector('[data-panel]'))).toBeNull();
    await setAttr('panel', 'lambert');
    await elementReady(o.page, 0);
    expect(await elementReadout(o.page, 0, 'ratio')).toBe(1);
  });

  it('keeps the reader’s own change while it is off screen', async () => {
    await o.page.evaluate(() => {
      const box = document.querySelector('shading-lab')!.shadowRoot!.querySelector('input[type=number][name=theta]') as HTMLInputElement;
      box.value = '45';
      box.dispatchEvent(new Event('change'));
    });
    await elementReady(o.page, 0);
    expect(await elementReadout(o.page, 0, 'ratio')).toBe(lambertRatio(45));
    await o.page.evaluate(() => document.getElementById('end')!.scrollIntoView());
    await o.page.waitForFunction(() => !document.querySelector('shading-lab')!.live, { polling: 50 });
    const height = await o.page.evaluate(() => document.querySelector('shading-lab')!.getBoundingClientRect().height);
    expect(height).toBeGreaterThan(200); // it kept its place on the page
    await o.page.evaluate(() => window.scrollTo(0, 0));
    await elementReady(o.page, 0);
    expect(await elementReadout(o.page, 0, 'ratio')).toBe(lambertRatio(45));
  });

  it('exports its view as a PNG identical to the drawn frame', async () => {
    await o.page.evaluate(() => {
      const w = window as unknown as { __download?: Promise<{ name: string; base64: string }> };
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
      const root = document.querySelector('shading-lab')!.shadowRoot!;
      (root.querySelector('[data-action=png]') as HTMLButtonElement).click(); // opens the PNG menu
      (root.querySelector('[data-export=view]') as HTMLButtonElement).click();
    });
    const dl = await o.page.evaluate(() => (window as unknown as { __download: Promise<{ name: string; base64: string }> }).__download);
    expect(dl.name).toMatch(/^lambert-.*theta=45.*\.png$/);
    const png = decodePng(Buffer.from(dl.base64, 'base64'));
    const f = await readElementView(o.page, 0, 'sphere');
    expect([png.width, png.height]).toEqual([f.width, f.height]);
    let differ = 0;
    for (let i = 0; i < f.data.length; i++) if (png.data[i] !== f.data[i]) differ++;
    expect(differ).toBe(0);
  });

  it('offers the embed snippets of its current state', async () => {
    await o.page.evaluate(() => (document.querySelector('shading-lab')!.shadowRoot!.querySelector('[data-action=embed]') as HTMLButtonElement).click());
    // the snippets' code loads when first asked for
    await o.page.waitForFunction(() => document.querySelector('shading-lab')!.shadowRoot!.querySelectorAll('textarea[data-snippet]').length === 2, { polling: 20 }); // a shadow root: no mutation events reach the page
    const s = await o.page.evaluate(() => [...document.querySelector('shading-lab')!.shadowRoot!.querySelectorAll('textarea[data-snippet]')].map((t) => (t as HTMLTextAreaElement).value));
    expect(s[0]).toContain(`<script type="module" src="${inject('baseUrl')}/shading-lab.js"></script>`);
    expect(s[0]).toContain('<shading-lab panel="lambert" params="theta=45&amp;kd=0.5"></shading-lab>');
    expect(s[1]).toContain(`src="${inject('baseUrl')}/index.html#/lambert?theta=45&amp;kd=0.5&amp;embed=1"`);
    expect(s[1]).toContain('allowfullscreen');
  });

});
