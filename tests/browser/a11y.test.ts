import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { SHELL_PARAMS, withCommon, type ParamSpec } from '../../src/params/schema.ts';
import { defaults } from '../../src/params/url.ts';
import { PANEL_INFO } from '../unit/panels.ts';
import { address, navigate, openPage, type OpenPage, recordingPage, waitReady } from './harness.ts';

const AXE = resolve(import.meta.dirname, '../../node_modules/axe-core/axe.min.js');

interface AxeViolation {
  id: string;
  help: string;
  nodes: Array<{ target: unknown; failureSummary?: string }>;
}

/** Run axe-core (WCAG 2.x A and AA, best practices) on the page, shadow roots included. */
async function axe(page: Page): Promise<string[]> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.addScriptTag({ path: AXE });
  const v = await page.evaluate(async () => {
    const w = window as unknown as { axe: { run(ctx: unknown, o: unknown): Promise<{ violations: AxeViolation[] }> } };
    const r = await w.axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa', 'best-practice'] }, resultTypes: ['violations'] });
    return r.violations.map((x) => ({ id: x.id, help: x.help, nodes: x.nodes.map((n) => ({ target: n.target, failureSummary: n.failureSummary })) }));
  });
  return v.map((x) => `${x.id}: ${x.help} — ${x.nodes.map((n) => `${JSON.stringify(n.target)} ${n.failureSummary ?? ''}`).join(' | ')}`);
}

const THEMES = ['default', 'projector'] as const;

describe('axe-core finds no violations', () => {
  for (const { meta } of PANEL_INFO) {
    // one page per panel: opened in the default theme, then switched by its address, as a
    // lecturer switches it (a page of its own per theme cost about 1.3 s more per panel)
    describe(`#/${meta.id}`, () => {
      let p: OpenPage;
      beforeAll(async () => {
        p = await openPage(`#/${meta.id}`);
      });
      afterAll(async () => {
        await p.close();
      });
      for (const theme of THEMES) {
        it(`#/${meta.id} in the ${theme} theme`, async () => {
          await navigate(p.page, `#/${meta.id}?theme=${theme}`);
          expect(await p.page.evaluate(() => document.documentElement.dataset.theme ?? 'default')).toBe(theme);
          expect(await axe(p.page)).toEqual([]);
        });
      }
    });
  }
  it('(axe is live: it does report a low-contrast paragraph)', async () => {
    const p = await openPage('#/');
    await p.page.evaluate(() => document.querySelector('main')!.append(Object.assign(document.createElement('p'), { textContent: 'too faint', style: 'color:#b0b0b0;background:#ffffff' })));
    expect((await axe(p.page)).some((v) => v.startsWith('color-contrast'))).toBe(true);
    await p.close();
  });

  it('#/lambert with the toolbar’s snippet and lecture forms open, after switching to the projector theme by its button', async () => {
    const p = await openPage('#/lambert');
    await p.page.click('[data-action=theme]');
    await p.page.waitForFunction(() => location.hash.includes('theme=projector') && document.documentElement.dataset.theme === 'projector', { polling: 'raf' });
    await waitReady(p.page);
    // the projector theme puts the panel on a stage: its tools are in the Menu's drawer
    await p.page.click('[data-action=menu]');
    await p.page.click('[data-action=embed]');
    await p.page.waitForSelector('textarea[data-snippet]', { visible: true }); // its code loads when first asked for
    await p.page.click('[data-action=add-to-lecture]');
    await p.page.waitForSelector('form.snippet:not([hidden]) input[type=text]', { visible: true }); // its code loads when first opened
    expect(await p.page.$eval('[data-action=embed]', (e) => e.getAttribute('aria-expanded'))).toBe('true');
    expect(await axe(p.page)).toEqual([]);
    await p.close();
  });

  for (const theme of THEMES) {
    it(`a course page with <shading-lab> elements (shadow DOM), ${theme} theme`, async () => {
      const dir = resolve(inject('distDir'), 'course');
      mkdirSync(dir, { recursive: true });
      const tags = PANEL_INFO.map(({ meta }) => `<shading-lab panel="${meta.id}" params="theme=${theme}" style="--view-size:160px"></shading-lab>`).join('\n');
      writeFileSync(resolve(dir, `a11y-${theme}.html`), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Course page</title><link rel="icon" href="data:,"><script type="module" src="../shading-lab.js"></script></head><body><main><h1>Course page</h1>${tags}</main></body></html>`);
      const { page } = await recordingPage();
      await page.goto(`${inject('baseUrl')}/course/a11y-${theme}.html`, { waitUntil: 'load' });
      await page.waitForFunction(() => !!document.querySelector('shading-lab')?.shadowRoot?.querySelector('[data-panel][data-ready]'), { polling: 50 });
      expect(await axe(page)).toEqual([]);
      await page.close();
    });
  }

  for (const route of ['#/', '#/lecture?step=1', '#/lecture?step=1&theme=projector']) {
    it(`${route}`, async () => {
      const p = await openPage(route);
      expect(await axe(p.page)).toEqual([]);
      await p.close();
    });
  }
});

/** The panel's main control: its first parameter with a control of its own. */
/**
 * The panel's first control that a key changes (a slider, checkbox or select) and that its
 * default state shows: a vector's text box or a colour well takes typing or a picker instead.
 */
function mainControl(schema: readonly ParamSpec[]): ParamSpec {
  const all: readonly ParamSpec[] = withCommon(schema);
  const values = defaults(all);
  return all.find((p) => !SHELL_PARAMS.has(p.name) && ['number', 'integer', 'boolean', 'enum'].includes(p.type) && (!p.when || p.when(values)))!;
}

/** The key that changes a control of this type from the keyboard. */
function keyFor(p: ParamSpec): 'ArrowRight' | 'ArrowDown' | 'Space' {
  if (p.type === 'boolean') return 'Space';
  if (p.type === 'enum') return 'ArrowDown';
  return 'ArrowRight';
}

describe('keyboard only', () => {
  for (const { meta, schema } of PANEL_INFO) {
    const p0 = mainControl(schema);
    it(`#/${meta.id}: Tab reaches ${p0.name} with a visible focus ring, a key changes it, the address follows, the change is announced`, async () => {
      const p = await openPage(`#/${meta.id}`);
      const before = await address(p.page);
      // the browser keeps no form state for the lab (its state is the address): every control
      // says autocomplete="off", or its form does, or every replaceState of a change serialises
      // them all (#/lights: 2.4–4 ms a change instead of 0.7–1.2)
      const kept = await p.page.$$eval('select, textarea, input', (es) =>
        es.filter((e) => (e.getAttribute('autocomplete') ?? (e as HTMLInputElement).form?.getAttribute('autocomplete')) !== 'off').map((e) => e.outerHTML.slice(0, 100)),
      );
      expect(kept).toEqual([]);
      let found = false;
      for (let i = 0; i < 60 && !found; i++) {
        await p.page.keyboard.press('Tab');
        found = await p.page.evaluate((n) => {
          const a = document.activeElement as HTMLInputElement | null;
          return !!a && a.name === n && a.type !== 'number' && a.type !== 'text';
        }, p0.name);
      }
      expect(found, `Tab never reached the ${p0.name} control`).toBe(true);
      const ring = await p.page.evaluate(() => {
        const s = getComputedStyle(document.activeElement!);
        return { style: s.outlineStyle, width: parseFloat(s.outlineWidth), visible: document.activeElement!.matches(':focus-visible') };
      });
      expect(ring.visible).toBe(true);
      expect(ring.style).not.toBe('none');
      expect(ring.width).toBeGreaterThanOrEqual(2);
      await p.page.keyboard.press(keyFor(p0));
      await p.page.waitForFunction((b) => location.hash !== b, { polling: 'raf' }, before);
      await waitReady(p.page);
      expect(await address(p.page)).toContain(`${p0.name}=`);
      // screen readers hear the key readouts, in words, once the change settles
      await p.page.waitForFunction(() => (document.querySelector('[data-announce]')?.textContent ?? '') !== '', { polling: 'mutation', timeout: 5000 });
      const said = await p.page.$eval('[data-announce]', (e) => ({ text: e.textContent ?? '', live: e.getAttribute('aria-live') }));
      expect(said.live).toBe('polite');
      expect(said.text).not.toMatch(/NaN|undefined/);
      await p.close();
    });
  }

  it('#/lambert: the diagram’s light handle moves with the arrow keys, Shift for fine steps, and says so in words', async () => {
    const p = await openPage('#/lambert?theta=60');
    await p.page.$eval('[data-plot=beam] [role=slider]', (e) => (e as SVGElement).focus());
    // count what the live region says during a burst of key presses
    await p.page.evaluate(() => {
      const w = window as unknown as { __said: string[] };
      w.__said = [];
      const region = document.querySelector('[data-announce]')!;
      new MutationObserver(() => w.__said.push(region.textContent ?? '')).observe(region, { childList: true, characterData: true, subtree: true });
    });
    for (let t = 55; t >= 10; t -= 5) {
      await p.page.keyboard.press('ArrowLeft');
      // (θ = 30 is the default: the address then has no theta at all)
      await p.page.waitForFunction((x) => document.querySelector('[data-plot=beam] [role=slider]')?.getAttribute('aria-valuenow') === String(x), { polling: 'mutation' }, t);
      await waitReady(p.page);
    }
    await p.page.waitForFunction(() => document.querySelector('[data-announce]')?.textContent === 'n·l = 0.98, 10 degrees from the normal', { polling: 'mutation', timeout: 5000 });
    const said = await p.page.evaluate(() => (window as unknown as { __said: string[] }).__said);
    expect(said.length, said.join(' / ')).toBeLessThan(10); // throttled: not one announcement per key
    await p.page.$eval('input[type=number][name=theta]', (e) => {
      (e as HTMLInputElement).value = '60';
      e.dispatchEvent(new Event('change'));
    });
    await p.page.waitForFunction(() => location.hash.includes('theta=60'), { polling: 'raf' });
    await waitReady(p.page); // the handle steps from the value it shows
    await p.page.$eval('[data-plot=beam] [role=slider]', (e) => (e as SVGElement).focus());
    await p.page.keyboard.press('ArrowRight');
    await p.page.waitForFunction(() => location.hash.includes('theta=65'), { polling: 'raf' });
    await waitReady(p.page);
    await p.page.keyboard.down('Shift');
    await p.page.keyboard.press('ArrowLeft');
    await p.page.keyboard.up('Shift');
    await p.page.waitForFunction(() => location.hash.includes('theta=64.5'), { polling: 'raf' });
    await waitReady(p.page);
    // throttled: the last value of the burst is the one spoken
    await p.page.waitForFunction(() => document.querySelector('[data-announce]')?.textContent === 'n·l = 0.43, 64.5 degrees from the normal', { polling: 'mutation', timeout: 5000 });
    await p.close();
  });
});
