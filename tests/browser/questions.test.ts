import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'puppeteer';
import { lambertRatio } from '../../src/model/lambert.ts';
import { builtInSteps, formatLectureQuery } from '../../src/shell/lecture-query.ts';
import { LECTURE_STATES } from '../../src/shell/lecture-states.ts';
import { PANEL_INFO } from '../unit/panels.ts';
import { openPage, readout, waitReady, type OpenPage } from './harness.ts';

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
    await p.page.waitForFunction((b) => document.querySelector('[data-readout=attenuation]')?.getAttribute('data-value') !== String(b), { polling: 'mutation', timeout: 10_000 }, before);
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
