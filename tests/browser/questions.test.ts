import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'puppeteer';
import { lambertRatio } from '../../src/model/lambert.ts';
import { builtInSteps, formatLectureQuery } from '../../src/shell/lecture-query.ts';
import { LECTURE_STATES } from '../../src/shell/lecture-states.ts';
import { PANEL_INFO } from '../unit/panels.ts';
import { navigateLecture, openPage, readout, waitReady, type OpenPage } from './harness.ts';

const steps = builtInSteps(LECTURE_STATES, (id) => PANEL_INFO.some((p) => p.meta.id === id));
/** 1-based step of the first built-in question on the lambert panel (60°: how bright?) */
const lambertStep = steps.findIndex((s) => s.panel === 'lambert' && s.question) + 1;
const lambertQ = steps[lambertStep - 1]!.question!;

function thetaOf(q: string): number {
  return Number(/theta=(-?[\d.]+)/.exec(q)![1]);
}

async function count(page: Page): Promise<string> {
  return page.$eval('[data-lecture-count]', (e) => e.textContent ?? '');
}

/** rendered, and not inside a hidden element (the question's section itself has no height on the stage: its box lies over the side column) */
async function visible(page: Page, selector: string): Promise<boolean> {
  return page.$eval(selector, (e) => !e.closest('[hidden]') && e.checkVisibility({ visibilityProperty: true }) && [e, ...e.children].some((c) => c.getBoundingClientRect().height > 0));
}

async function pressed(page: Page): Promise<string[]> {
  return page.$$eval('[data-question] [data-choice]', (bs) => bs.map((b) => b.getAttribute('aria-pressed') ?? ''));
}

/** the mounted panel's whole state, as its query */
async function panelQuery(page: Page): Promise<string> {
  return page.evaluate(() => (window as unknown as { __shadingLab: { panel(): { query(): string } | null } }).__shadingLab.panel()?.query() ?? '');
}

/** Press a key and wait until the lecture shows step n (1-based) and its panel is drawn. */
async function pressTo(page: Page, key: Parameters<Page['keyboard']['press']>[0], n: number): Promise<void> {
  await page.keyboard.press(key);
  await page.waitForFunction((k) => document.querySelector('[data-lecture-count]')?.textContent?.startsWith(`${k} /`), { polling: 'mutation' }, n);
  await waitReady(page);
}

/** After a reveal: the glide to the answer state is over (no data-moving) and its frame is drawn. */
async function answered(page: Page): Promise<void> {
  await page.waitForFunction(() => !document.querySelector('[data-question][data-moving]') && !!document.querySelector('[data-panel][data-ready]') && !document.querySelector('[data-answer]')?.closest('[hidden]'), { polling: 'mutation', timeout: 20_000 });
}

/** Show lecture step k (1-based) afresh and wait until its panel is drawn. */
async function showStep(page: Page, k: number): Promise<void> {
  await navigateLecture(page, `#/lecture?step=${k}&x=${Math.random()}`, k);
}

/** Wait until the lambert panel's ratio readout shows the cosine of theta. */
async function ratioIs(page: Page, theta: number): Promise<void> {
  await page.waitForFunction((v) => document.querySelector('[data-readout=ratio]')?.getAttribute('data-value') === String(v), { polling: 'mutation', timeout: 10_000 }, lambertRatio(theta));
}

describe('a lecture step with a question', () => {
  let p: OpenPage;
  beforeAll(async () => {
    expect(lambertStep).toBeGreaterThan(0);
    p = await openPage(`#/lecture?step=${lambertStep}`, { width: 1280, height: 720 });
  });
  afterAll(async () => {
    await p.close();
  });

  it('shows the question, its choices and a hidden answer, over the state before the answer', async () => {
    expect(await visible(p.page, '[data-question]')).toBe(true);
    expect(await p.page.$eval('[data-question]', (e) => e.textContent ?? '')).toContain(lambertQ.text);
    expect(await pressed(p.page)).toEqual(lambertQ.choices.map(() => 'false'));
    expect(await visible(p.page, '[data-reveal]')).toBe(true);
    expect(await p.page.$('[data-answer]')).not.toBeNull();
    expect(await visible(p.page, '[data-answer]')).toBe(false);
    expect(await readout(p.page, 'ratio')).toBe(lambertRatio(thetaOf(steps[lambertStep - 1]!.query)));
  });

  it('leaves number keys to a focused input', async () => {
    await p.page.focus('input[type=number][name=kd]');
    await p.page.keyboard.press('2');
    expect(await pressed(p.page)).toEqual(lambertQ.choices.map(() => 'false'));
    await p.page.evaluate(() => (document.activeElement as HTMLElement).blur());
    await p.page.evaluate((s) => {
      location.hash = `#/lecture?step=${s}&theme=default`; // the same step again, in its own state
    }, lambertStep);
    await p.page.waitForFunction(() => (document.querySelector('input[type=number][name=kd]') as HTMLInputElement | null)?.value === '1', { polling: 'mutation' });
    await waitReady(p.page);
  });

  it('key 2 picks choice 2; Enter reveals: the answer appears and the panel shows the reveal state', async () => {
    await p.page.keyboard.press('2');
    expect(await pressed(p.page)).toEqual(lambertQ.choices.map((_, i) => String(i === 1)));
    await p.page.keyboard.press('Enter');
    await ratioIs(p.page, thetaOf(lambertQ.reveal));
    expect(await visible(p.page, '[data-answer]')).toBe(true);
    const answer = await p.page.$eval('[data-answer]', (e) => e.textContent ?? '');
    expect(answer).toContain(lambertQ.correct === 1 ? 'Right' : 'Not quite');
    expect(answer).toContain(lambertQ.answer);
    expect(await panelQuery(p.page)).toContain(`theta=${thetaOf(lambertQ.reveal)}`);
    expect(await count(p.page)).toMatch(new RegExp(`^${lambertStep} /`)); // still the same step
  });

  it('→ after the reveal goes on, and the next step has no stale answer', async () => {
    await pressTo(p.page, 'ArrowRight', lambertStep + 1);
    const next = steps[lambertStep]!;
    if (next.question) expect(await visible(p.page, '[data-answer]')).toBe(false);
    else expect(await visible(p.page, '[data-question]')).toBe(false);
  });

  it('← goes back, and the question is asked afresh; a clicker alone reveals, then steps on', async () => {
    await pressTo(p.page, 'ArrowLeft', lambertStep);
    expect(await visible(p.page, '[data-question]')).toBe(true);
    expect(await visible(p.page, '[data-answer]')).toBe(false);
    expect(await pressed(p.page)).toEqual(lambertQ.choices.map(() => 'false'));
    await ratioIs(p.page, thetaOf(steps[lambertStep - 1]!.query));
    await p.page.keyboard.press('PageDown'); // what a clicker sends
    await ratioIs(p.page, thetaOf(lambertQ.reveal));
    expect(await count(p.page)).toMatch(new RegExp(`^${lambertStep} /`));
    expect(await p.page.$eval('[data-answer]', (e) => e.textContent ?? '')).toContain('The answer');
    await pressTo(p.page, 'PageDown', lambertStep + 1);
  });

  it('the reveal button does what Enter does', async () => {
    const k = steps.findIndex((s) => s.panel === 'lights' && s.question) + 1;
    if (k === 0) return;
    await p.page.evaluate((k) => {
      location.hash = `#/lecture?step=${k}`;
    }, k);
    await p.page.waitForFunction((k) => document.querySelector('[data-lecture-count]')?.textContent?.startsWith(`${k} /`) && !!document.querySelector('[data-panel="lights"][data-ready]'), { polling: 'mutation' }, k);
    const before = await readout(p.page, 'attenuation');
    await p.page.click('[data-reveal]');
    await answered(p.page);
    // the question's claim, checked on screen: twice the distance, a quarter of the light
    expect((await readout(p.page, 'attenuation')) / before).toBeCloseTo(0.25, 2);
    // the box may go once answered, uncovering the controls under it
    await p.page.click('[data-question-close]');
    expect(await visible(p.page, '[data-question]')).toBe(false);
  });

  it('the shader question: the state before passes the check, the answer state fails it', async () => {
    const k = steps.findIndex((s) => s.panel === 'shader' && s.question) + 1;
    if (k === 0) return;
    const status = (want: string) => p.page.waitForFunction((w) => document.querySelector('[data-task-status]')?.textContent?.trim() === w, { polling: 'mutation', timeout: 30_000 }, want);
    await p.page.evaluate((k) => {
      location.hash = `#/lecture?step=${k}`;
    }, k);
    await status('pass');
    await p.page.keyboard.press('Enter');
    await status('fail');
  });

  it('has no console errors', () => {
    expect(p.errors).toEqual([]);
  });
});

/** The first built-in "click where …" question: the Phong highlight after the eye moves (slide 65). */
const whereStep = steps.findIndex((s) => s.question?.where) + 1;
const whereQ = steps[whereStep - 1]!.question!;

/** The brightest pixel of a view (by r + g + b), in view units (src/shell/where.ts). */
async function brightestInView(page: Page, view: string): Promise<[number, number]> {
  const px = await page.evaluate((v) => {
    const w = window as unknown as { __shadingLab: { readView(n: string): { width: number; height: number; base64: string } | null } };
    const r = w.__shadingLab.readView(v)!;
    const b = atob(r.base64);
    let best = -1, at = 0;
    for (let i = 0; i < r.width * r.height; i++) {
      const s = b.charCodeAt(4 * i) + b.charCodeAt(4 * i + 1) + b.charCodeAt(4 * i + 2);
      if (s > best) [best, at] = [s, i];
    }
    // readPixels rows run bottom to top
    return { x: (at % r.width) + 0.5, y: r.height - Math.floor(at / r.width) - 0.5, width: r.width, height: r.height };
  }, view);
  const s = Math.min(px.width, px.height) / 2;
  return [(px.x - px.width / 2) / s, (px.height / 2 - px.y) / s];
}

describe('a “click where …” question', () => {
  let p: OpenPage;
  beforeAll(async () => {
    expect(whereStep).toBeGreaterThan(0);
    p = await openPage(`#/lecture?step=${whereStep}`, { width: 1280, height: 720 });
  });
  afterAll(async () => {
    await p.close();
  });

  const mark = (page: Page) => page.$eval('[data-where]', (e) => [Number((e as HTMLElement).dataset.x), Number((e as HTMLElement).dataset.y)] as [number, number]);

  it('lays an answer area over the view, with no choices, and the answer hidden', async () => {
    expect(await visible(p.page, '[data-question]')).toBe(true);
    expect(await p.page.$$eval('[data-question] [data-choice]', (b) => b.length)).toBe(0);
    expect(await visible(p.page, '[data-answer]')).toBe(false);
    const boxes = await p.page.evaluate((v) => {
      const r = (s: string) => JSON.stringify(document.querySelector(s)!.getBoundingClientRect());
      return [r(`canvas[data-view="${v}"]`), r('[data-where]')];
    }, whereQ.where!.view);
    expect(boxes[1]).toBe(boxes[0]); // exactly over the canvas
  });

  it('a click is marked where it fell; the reveal shows the true place and how far off the click was', async () => {
    const box = await p.page.$eval(`canvas[data-view="${whereQ.where!.view}"]`, (e) => JSON.parse(JSON.stringify(e.getBoundingClientRect())) as DOMRect);
    const s = Math.min(box.width, box.height) / 2;
    // a click 0.05 to the right of the true place: within the tolerance
    const want: [number, number] = [whereQ.where!.at[0] + 0.05, whereQ.where!.at[1]];
    await p.page.mouse.click(box.left + box.width / 2 + want[0] * s, box.top + box.height / 2 - want[1] * s);
    const m = await mark(p.page);
    expect(m[0]).toBeCloseTo(want[0], 2);
    expect(m[1]).toBeCloseTo(want[1], 2);
    expect(await p.page.$eval('.where-mark', (e) => e.hasAttribute('hidden'))).toBe(false);
    expect(await p.page.$eval('.where-true', (e) => e.hasAttribute('hidden'))).toBe(true);
    await p.page.keyboard.press('Enter');
    await answered(p.page);
    const answer = await p.page.$eval('[data-answer]', (e) => ({ text: e.textContent ?? '', d: Number((e as HTMLElement).dataset.distance) }));
    expect(answer.text).toMatch(/^Right: your mark \(the white ring\) is [56] % of the sphere’s radius from the highlight \(the green ring\)/);
    expect(answer.d).toBeCloseTo(0.05, 2);
    expect(await p.page.$eval('.where-true', (e) => e.hasAttribute('hidden'))).toBe(false);
    expect((await panelQuery(p.page)).split('&').sort()).toEqual(whereQ.reveal.split('&').sort());
    // the answer is true on screen: the brightest pixel of the answer state is at the green ring
    const peak = await brightestInView(p.page, whereQ.where!.view);
    expect(Math.hypot(peak[0] - whereQ.where!.at[0], peak[1] - whereQ.where!.at[1]), `brightest pixel at ${peak.join(', ')}`).toBeLessThan(0.03);
    // and the view takes clicks again
    expect(await p.page.$eval('[data-where]', (e) => getComputedStyle(e).pointerEvents)).toBe('none');
  });

  it('keyboard: Tab reaches the answer area, the arrows move the mark, Enter reveals; a miss says how far', async () => {
    await showStep(p.page, whereStep);
    expect(await p.page.$eval('[data-where]', (e) => e.hasAttribute('data-revealed'))).toBe(false);
    // from the question's Reveal button, Tab goes on into the panel and reaches the answer area
    await p.page.focus('[data-reveal]');
    let tabs = 0;
    while (tabs < 30 && !(await p.page.evaluate(() => !!document.activeElement?.matches('[data-where]')))) {
      await p.page.keyboard.press('Tab');
      tabs++;
    }
    expect(await p.page.evaluate(() => document.activeElement?.matches('[data-where]'))).toBe(true);
    for (let i = 0; i < 4; i++) await p.page.keyboard.press('ArrowLeft');
    await p.page.keyboard.press('ArrowUp');
    await p.page.keyboard.down('Shift');
    await p.page.keyboard.press('ArrowDown'); // a fifth of a step
    await p.page.keyboard.up('Shift');
    const m = await mark(p.page);
    expect(m[0]).toBeCloseTo(-0.2, 10);
    expect(m[1]).toBeCloseTo(0.04, 10);
    expect(await count(p.page)).toMatch(new RegExp(`^${whereStep} /`)); // the arrows did not step
    await p.page.keyboard.press('Enter');
    await answered(p.page);
    const text = await p.page.$eval('[data-answer]', (e) => e.textContent ?? '');
    const off = Math.hypot(-0.2 - whereQ.where!.at[0], 0.04 - whereQ.where!.at[1]);
    expect(text).toContain(`Not quite: your mark (the white ring) is ${Math.round((100 * off) / whereQ.where!.unit.size)} % of the sphere’s radius`);
    expect(text).toContain(whereQ.answer);
  });

  it('no mark: the reveal still shows the place; → then goes on', async () => {
    await showStep(p.page, whereStep);
    await p.page.keyboard.press('PageDown');
    await answered(p.page);
    expect(await p.page.$eval('[data-answer]', (e) => e.textContent ?? '')).toMatch(/^The answer: the highlight is at the green ring/);
    await pressTo(p.page, 'PageDown', whereStep + 1);
    expect(await p.page.$('[data-where]')).toBeNull();
  });

  it('has no console errors', () => {
    expect(p.errors).toEqual([]);
  });
});

describe('the reveal glides to the answer state, unless motion is reduced', () => {
  /**
   * Reveal the lambert question and record what happens on the way: every θ the glide hands the
   * panel (its set(), wrapped), every ratio the readout shows, and how long data-moving lasted.
   */
  async function revealAndRecord(page: Page): Promise<{ thetas: number[]; values: number[]; movingMs: number | null }> {
    await showStep(page, lambertStep);
    await page.evaluate(() => {
      const w = window as unknown as { __seen: number[]; __thetas: number[]; __moving: [number, number]; __shadingLab: { panel(): { set(c: Record<string, unknown>): void } } };
      w.__seen = [];
      w.__thetas = [];
      w.__moving = [-1, -1];
      const m = w.__shadingLab.panel();
      const set = m.set;
      m.set = (c) => {
        if (typeof c.theta === 'number') w.__thetas.push(c.theta);
        set(c);
      };
      const r = document.querySelector('[data-readout=ratio]')!;
      new MutationObserver(() => w.__seen.push(Number(r.getAttribute('data-value')))).observe(r, { attributes: true, attributeFilter: ['data-value'] });
      new MutationObserver(() => {
        const on = document.querySelector('[data-question]')!.hasAttribute('data-moving');
        w.__moving[on ? 0 : 1] = performance.now();
      }).observe(document.querySelector('[data-question]')!, { attributes: true, attributeFilter: ['data-moving'] });
    });
    // frames come again (SwiftShader on a loaded machine holds requestAnimationFrame back until the last frame is on screen)
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await page.keyboard.press('Enter');
    await answered(page);
    await ratioIs(page, thetaOf(lambertQ.reveal));
    const r = await page.evaluate(() => {
      const w = window as unknown as { __seen: number[]; __thetas: number[]; __moving: [number, number] };
      return { thetas: w.__thetas, values: w.__seen, moving: w.__moving };
    });
    return { thetas: r.thetas, values: r.values, movingMs: r.moving[0] < 0 ? null : r.moving[1] - r.moving[0] };
  }

  const from = lambertRatio(thetaOf(steps[lambertStep - 1]!.query));
  const to = lambertRatio(thetaOf(lambertQ.reveal));
  const [t0, t1] = [thetaOf(steps[lambertStep - 1]!.query), thetaOf(lambertQ.reveal)];

  it('motion allowed: the panel passes through states in between, for 500 ms, and ends exactly at the answer', async () => {
    const p = await openPage(`#/lecture?step=${lambertStep}`, { width: 1280, height: 720 });
    await p.page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'no-preference' }]);
    const r = await revealAndRecord(p.page);
    // the glide's states: strictly between, in order (a glide, not a jump back and forth)
    expect(r.thetas.length, `θ handed to the panel: ${r.thetas.join(', ')}`).toBeGreaterThanOrEqual(1);
    for (const th of r.thetas) expect(th > t0 && th < t1, String(th)).toBe(true);
    expect(r.thetas).toEqual([...r.thetas].sort((a, b) => a - b));
    // what the readout showed: never outside the two, falling, and last the answer's exact value
    for (const v of r.values) expect(v <= from && v >= to, String(v)).toBe(true);
    expect(r.values).toEqual([...r.values].sort((a, b) => b - a));
    expect(r.values.at(-1)).toBe(to);
    expect(await readout(p.page, 'ratio')).toBe(to);
    expect(r.movingMs).not.toBeNull();
    expect(r.movingMs!).toBeGreaterThanOrEqual(450);
    // REVEAL_MS = 500, ended by a timer; a main thread busy drawing a slow software frame delays it (on a loaded machine by a few hundred ms)
    expect(r.movingMs!).toBeLessThanOrEqual(1200);
    console.log(`glide: ${r.thetas.length} states handed to the panel, ${r.values.length - 1} of them drawn before the answer; data-moving for ${Math.round(r.movingMs!)} ms`);
    expect(p.errors).toEqual([]);
    await p.close();
  });

  it('prefers-reduced-motion: it jumps, no state in between', async () => {
    const p = await openPage(`#/lecture?step=${lambertStep}`, { width: 1280, height: 720 });
    await p.page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
    const r = await revealAndRecord(p.page);
    expect(r.thetas).toEqual([]);
    expect(r.values).toEqual([to]);
    expect(r.movingMs).toBeNull();
    expect(p.errors).toEqual([]);
    await p.close();
  });
});

describe('a lecturer’s own question', () => {
  it('shows from a shared link and reveals its answer state', async () => {
    const steps = [
      {
        name: 'My question',
        panel: 'lambert',
        query: 'theta=0',
        question: { text: 'What at 75°?', choices: ['a lot', 'cos 75° ≈ 26 %'], correct: 1, answer: 'The cosine again.', reveal: 'theta=75' },
      },
    ];
    const p = await openPage(`#/lecture?${formatLectureQuery({ steps, step: 0, theme: 'default', custom: true })}`);
    expect(await p.page.$eval('[data-question]', (e) => e.textContent ?? '')).toContain('What at 75°?');
    expect(await p.page.$$eval('[data-choice]', (bs) => bs.length)).toBe(2);
    await p.page.keyboard.press('1');
    await p.page.keyboard.press('Enter');
    await ratioIs(p.page, 75);
    expect(await p.page.$eval('[data-answer]', (e) => e.textContent ?? '')).toContain('Not quite');
    expect(p.errors).toEqual([]);
    await p.close();
  });

  it('is added with the form, kept in “My lecture” and in its link', async () => {
    const p = await openPage('#/lambert?theta=10');
    await p.page.evaluate(() => {
      location.hash = '#/lambert?theta=80';
    });
    await p.page.waitForFunction(() => document.querySelector('[data-readout=ratio]')?.getAttribute('data-value') === String(Math.cos((80 * Math.PI) / 180)), { polling: 'mutation' });
    await p.page.click('[data-action="add-to-lecture"]');
    await p.page.waitForSelector('form.snippet:not([hidden])');
    await p.page.click('form.snippet details summary');
    await p.page.type('[data-q=text]', 'How bright at 80°?');
    await p.page.type('[data-q=choices]', 'dark\n17 %\nhalf');
    await p.page.$eval('[data-q=correct]', (e) => ((e as HTMLInputElement).value = '2'));
    await p.page.type('[data-q=answer]', 'cos 80° ≈ 0.17');
    expect(await p.page.$eval('[data-q=before]', (e) => (e as HTMLInputElement).value)).toBe('theta=10');
    await p.page.click('form.snippet button[type=submit]');
    await p.page.waitForFunction(() => document.querySelector('.status')?.textContent?.startsWith('Added'), { polling: 'mutation' });
    await p.page.evaluate(() => {
      location.hash = '#/';
    });
    const link = await p.page.waitForSelector('#my-lecture-link');
    const shared = await link!.evaluate((e) => (e as HTMLInputElement).value);
    expect(shared).toContain('&q=');
    await p.page.goto(shared, { waitUntil: 'load' });
    await waitReady(p.page);
    await ratioIs(p.page, 10);
    expect(await p.page.$eval('[data-question]', (e) => e.textContent ?? '')).toContain('How bright at 80°?');
    await p.page.keyboard.press('2');
    await p.page.keyboard.press('Enter');
    await ratioIs(p.page, 80);
    expect(await p.page.$eval('[data-answer]', (e) => e.textContent ?? '')).toContain('Right');
    expect(p.errors).toEqual([]);
    await p.close();
  });
});
