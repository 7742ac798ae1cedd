import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { lambertRatio } from '../../src/model/lambert.ts';
import { LECTURE_STATES } from '../../src/shell/lecture-states.ts';
import { builtInSteps } from '../../src/shell/lecture-query.ts';
import { PANEL_INFO } from '../unit/panels.ts';
import { navigate, navigateLecture, notices, openPage, readout, waitReady, type OpenPage } from './harness.ts';
import type { Page } from 'puppeteer';

const steps = builtInSteps(LECTURE_STATES, (id) => PANEL_INFO.some((p) => p.meta.id === id));

async function title(page: Page): Promise<string> {
  return page.$eval('[data-lecture-title]', (e) => e.textContent ?? '');
}

async function hash(page: Page): Promise<string> {
  return page.evaluate(() => decodeURIComponent(location.hash));
}

/** Press a key and wait until the lecture shows step n (1-based) and the panel is drawn. */
async function press(page: Page, key: Parameters<Page['keyboard']['press']>[0], n: number): Promise<void> {
  await page.keyboard.press(key);
  await page.waitForFunction((k) => document.querySelector('[data-lecture-count]')?.textContent?.startsWith(`${k} /`), { polling: 'mutation' }, n);
  await waitReady(page);
}

/** theta of the lecture state's query (the built-in lambert states all set it) */
function thetaOf(q: string): number {
  return Number(/theta=(-?[\d.]+)/.exec(q)![1]);
}

describe('lecture mode', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/lecture?step=1');
  });
  afterAll(async () => {
    await p.close();
  });

  it('has the lecture’s states in slide order', () => {
    const slides = LECTURE_STATES.filter((s) => steps.some((t) => t.name === s.name)).map((s) => s.slide);
    expect(slides).toEqual([...slides].sort((a, b) => a - b));
    expect(steps.length).toBeGreaterThanOrEqual(4);
  });

  it('shows the first state’s name large and its state', async () => {
    expect(await title(p.page)).toBe(steps[0]!.name);
    const size = await p.page.$eval('[data-lecture-title]', (e) => parseFloat(getComputedStyle(e).fontSize));
    expect(size).toBeGreaterThanOrEqual(28);
    if (steps[0]!.panel === 'lambert') expect(await readout(p.page, 'ratio')).toBe(lambertRatio(thetaOf(steps[0]!.query)));
  });

  it('steps with Page Down, arrows and Space, and back with Page Up and arrows: state and address follow', async () => {
    const keys = [
      ['PageDown', 2],
      ['ArrowRight', 3],
      ['Space', 4],
      ['PageUp', 3],
      ['ArrowLeft', 2],
      ['ArrowDown', 3],
      ['ArrowUp', 2],
    ] as const;
    for (const [key, n] of keys) {
      await press(p.page, key, n);
      const s = steps[n - 1]!;
      expect(await title(p.page), key).toBe(s.name);
      expect(await hash(p.page), key).toBe(`#/lecture?step=${n}`);
      const panel = await p.page.$eval('[data-panel]', (e) => e.getAttribute('data-panel'));
      expect(panel).toBe(s.panel);
      if (s.panel === 'lambert') {
        expect(await readout(p.page, 'ratio'), `${key} → ${s.name}`).toBe(lambertRatio(thetaOf(s.query), !/clamp=0/.test(s.query)));
        expect(await p.page.$eval('input[type=range][name=theta]', (e) => Number((e as HTMLInputElement).value))).toBe(thetaOf(s.query));
      }
    }
  });

  it('leaves arrow keys to a focused slider', async () => {
    const k = steps.findIndex((s) => s.panel === 'lambert') + 1;
    await navigateLecture(p.page, `#/lecture?step=${k}`, k);
    await p.page.focus('input[type=range][name=theta]');
    const before = await readout(p.page, 'ratio');
    await p.page.keyboard.press('ArrowRight');
    await p.page.waitForFunction((b) => document.querySelector('[data-readout=ratio]')?.getAttribute('data-value') !== String(b), { polling: 'mutation' }, before);
    expect(await hash(p.page)).toBe(`#/lecture?step=${k}`);
    await p.page.evaluate(() => (document.activeElement as HTMLElement).blur());
  });

  it('stops at the last state and reports a step beyond it', async () => {
    await p.page.evaluate((n) => {
      location.hash = `#/lecture?step=${n + 5}`;
    }, steps.length);
    await p.page.waitForFunction((n) => document.querySelector('[data-lecture-count]')?.textContent === `${n} / ${n}`, { polling: 'mutation' }, steps.length);
    expect((await notices(p.page)).some((m) => m.includes('step') && m.includes(String(steps.length + 5)))).toBe(true);
    await p.page.keyboard.press('PageDown');
    expect(await hash(p.page)).toBe(`#/lecture?step=${steps.length}`);
  });

});

describe('my lecture', () => {
  it('builds a sequence from panel states and shares it as one link', async () => {
    const p = await openPage('#/lambert?theta=45&kd=0.5');
    await p.page.evaluate(() => localStorage.clear());
    for (const [route, name] of [
      ['#/lambert?theta=45&kd=0.5', 'Forty-five degrees'],
      ['#/lambert?theta=-20&clamp=0', 'Minus twenty & no clamp'],
    ] as const) {
      await navigate(p.page, route); // the hash alone reads as set before the panel has its state
      await p.page.click('[data-action="add-to-lecture"]');
      const box = await p.page.waitForSelector('form.snippet:not([hidden]) input[type=text]');
      await box!.evaluate((e) => ((e as HTMLInputElement).value = ''));
      await box!.type(name);
      await p.page.keyboard.press('Enter');
      await p.page.waitForFunction(() => document.querySelector('.status')?.textContent?.startsWith('Added'), { polling: 'mutation' });
    }
    await p.page.evaluate(() => {
      location.hash = '#/';
    });
    const link = await p.page.waitForSelector('#my-lecture-link');
    const shared = await link!.evaluate((e) => (e as HTMLInputElement).value);
    expect(shared).toContain('#/lecture?s=');
    await p.page.evaluate(() => localStorage.clear()); // the link alone must carry the sequence
    await p.close();

    const q = await openPage(shared.slice(shared.indexOf('#')));
    expect(await title(q.page)).toBe('Forty-five degrees');
    expect(await readout(q.page, 'diffuse')).toBe(0.5 * lambertRatio(45));
    await press(q.page, 'PageDown', 2);
    expect(await title(q.page)).toBe('Minus twenty & no clamp');
    expect(await readout(q.page, 'ratio')).toBe(lambertRatio(-20, false));
    expect(await hash(q.page)).toContain('step=2');
    expect(await q.page.$eval('[data-lecture-count]', (e) => e.textContent)).toBe('2 / 2');
    await q.close();
  });
});

describe('the shell in a lecture hall', () => {
  it('F toggles full screen (not while typing in a box)', async () => {
    const p = await openPage('#/lambert');
    await p.page.keyboard.press('f');
    await p.page.waitForFunction(() => document.fullscreenElement === document.documentElement, { timeout: 5000 });
    await p.page.keyboard.press('f');
    await p.page.waitForFunction(() => document.fullscreenElement === null, { timeout: 5000 });
    await p.page.focus('input[type=number][name=theta]');
    await p.page.keyboard.press('f');
    await new Promise((r) => setTimeout(r, 200));
    expect(await p.page.evaluate(() => document.fullscreenElement)).toBeNull();
    await p.close();
  });

  it('text scales with the window', async () => {
    const p = await openPage('#/lambert', { width: 900, height: 700 });
    const small = await p.page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize));
    await p.page.setViewport({ width: 1600, height: 1000, deviceScaleFactor: 1 });
    const large = await p.page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize));
    expect(large).toBeGreaterThan(small);
    await p.close();
  });

  it('embed=1 is the bare panel: no navigation', async () => {
    const p = await openPage('#/lambert?embed=1&theta=10');
    expect(await p.page.$eval('.site-nav', (e) => getComputedStyle(e).display)).toBe('none');
    expect(await readout(p.page, 'ratio')).toBe(lambertRatio(10));
    await p.close();
  });
});

describe('motion', () => {
  it('prefers-reduced-motion: reduce turns transitions and animations off', async () => {
    const p = await openPage('#/lambert');
    const probe = (): Promise<string> =>
      p.page.evaluate(() => {
        const e = document.createElement('div');
        e.style.transition = 'opacity 2s';
        document.body.append(e);
        const d = getComputedStyle(e).transitionDuration;
        e.remove();
        return d;
      });
    expect(await probe()).toBe('2s');
    await p.page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
    expect(parseFloat(await probe())).toBeLessThan(0.001);
    // …and adds none where there was none: a size set now is the size on the page now. (A
    // 0.01 ms duration on every element, the usual snippet, turned every change into a
    // transition: each relayout showed a frame late, after data-ready.)
    const applied = await p.page.evaluate(() => {
      const e = document.createElement('div');
      e.style.width = '10px';
      document.body.append(e);
      e.getBoundingClientRect();
      e.style.width = '200px';
      const w = e.getBoundingClientRect().width;
      e.remove();
      return w;
    });
    expect(applied).toBe(200);
    await p.close();
  });
});

describe('lecture buttons', () => {
  it('Next and Previous step like the keys', async () => {
    const p = await openPage('#/lecture?step=1');
    expect(await p.page.$eval('[data-action=previous]', (e) => (e as HTMLButtonElement).disabled)).toBe(true);
    await p.page.click('[data-action=next]');
    await p.page.waitForFunction(() => location.hash === '#/lecture?step=2', { polling: 'mutation' });
    await waitReady(p.page);
    expect(await title(p.page)).toBe(steps[1]!.name);
    await p.page.click('[data-action=previous]');
    await p.page.waitForFunction(() => location.hash === '#/lecture?step=1', { polling: 'mutation' });
    expect(await title(p.page)).toBe(steps[0]!.name);
    await p.close();
  });
});
