/**
 * What a first visit needs before the first frame (issue 19, "first frame over a real network";
 * the figures: `node bench/first-frame-network.mjs`). Each check holds one response back with
 * request interception and looks at what the page does meanwhile: no timing. The lit views of
 * #/phong and #/lights draw before KaTeX has arrived; data-ready waits for the equation; KaTeX
 * failing to load leaves a working panel and says so in the figure.
 */
import type { HTTPRequest } from 'puppeteer';
import { describe, expect, it } from 'vitest';
import { hookFirstDraw } from '../../bench/first-frame-network.mjs';
import { recordingPage, url, waitReady, type OpenPage } from './harness.ts';

/**
 * A page whose responses for URLs matching `hold` wait until release() (or are failed, with
 * fail: true).
 */
async function holdingPage(hold: RegExp, o: { fail?: boolean } = {}): Promise<OpenPage & { held: () => Promise<void>; release: () => void }> {
  const p = await recordingPage();
  // a first visit: nothing from the caches (the suite's server lets hashed assets be cached, and a
  // page handed on from an earlier test may hold KaTeX's chunk in its renderer's memory cache)
  await p.page.setCacheEnabled(false);
  const waiting: HTTPRequest[] = [];
  let released = false;
  let onHeld = (): void => {};
  const held = new Promise<void>((resolve) => (onHeld = resolve));
  await p.page.setRequestInterception(true);
  p.page.on('request', (r) => {
    if (!hold.test(r.url())) return void r.continue();
    if (o.fail) return void r.abort('failed');
    if (released) return void r.continue();
    waiting.push(r);
    onHeld();
  });
  return {
    ...p,
    held: () => held,
    release: () => {
      released = true;
      for (const r of waiting.splice(0)) void r.continue();
    },
  };
}

describe('KaTeX arrives after the first frame', () => {
  it.each(['phong', 'lights'])('#/%s draws its views while KaTeX is held back; data-ready waits for the equation', async (id) => {
    const p = await holdingPage(/\/assets\/katex-render-[^/]+\.js$/);
    await p.page.evaluateOnNewDocument(hookFirstDraw);
    await p.page.goto(url(`#/${id}`), { waitUntil: 'load' });
    await p.held();
    await p.page.waitForFunction(() => (window as unknown as { __firstDraw?: number }).__firstDraw !== undefined, { polling: 50, timeout: 30_000 });
    expect(await p.page.$eval('[data-equation-figure]', (e) => e.getAttribute('aria-busy'))).toBe('true');
    expect(await p.page.$('[data-panel][data-ready]'), 'not ready before the equation is typeset').toBeNull();
    p.release();
    await waitReady(p.page);
    expect(await p.page.$eval('[data-equation-figure]', (e) => e.hasAttribute('aria-busy'))).toBe(false);
    expect(await p.page.$eval('[data-equation="numbers"] .katex-html', (e) => e.textContent ?? '')).toContain('=');
    await p.close();
  });

  it('KaTeX failing to load: the panel works and the figure says why it has no equation', async () => {
    const p = await holdingPage(/\/assets\/katex-render-[^/]+\.js$/, { fail: true });
    p.expectErrors(); // the browser logs the failed request itself
    await p.page.goto(url('#/phong?n=40'), { waitUntil: 'load' });
    await waitReady(p.page);
    const text = await p.page.$eval('[data-equation="symbolic"]', (e) => e.textContent ?? '');
    expect(text).toMatch(/could not be typeset: KaTeX did not load/);
    expect(await p.page.$eval('[data-readout="phong"]', (e) => e.getAttribute('data-value'))).not.toBeNull();
    expect(p.errors.every((e) => /Failed to load resource|katex-render/.test(e)), p.errors.join('\n')).toBe(true);
    await p.close();
  });
});
