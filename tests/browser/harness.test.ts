import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { assertNoPageErrors, navigate, openPage, readout, recordingPage, url, waitReady, type OpenPage } from './harness.ts';

/** The harness's own promises: each of these checks could fail if the harness regressed. */
describe('the browser test harness', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/lambert?theta=0');
  });
  afterAll(async () => {
    await p.close();
  });

  it('navigate() returns only once the new state is shown, on the same panel and on another', async () => {
    await navigate(p.page, '#/lambert?theta=60');
    expect(await readout(p.page, 'ratio')).toBeCloseTo(0.5, 15);
    await navigate(p.page, '#/phong');
    expect(await p.page.$eval('[data-panel][data-ready]', (e) => e.getAttribute('data-panel'))).toBe('phong');
    await navigate(p.page, '#/nosuch?x=1'); // an unknown panel shows the home page
    expect(await p.page.$eval('[data-panel][data-ready]', (e) => e.getAttribute('data-panel'))).toBe('');
    await navigate(p.page, '#/lambert?theta=0');
    await navigate(p.page, '#/lambert?theta=0'); // the same address again changes nothing
    expect(await readout(p.page, 'ratio')).toBe(1);
  });

  it('readout() throws for a readout that is missing or has no number, never reads 0', async () => {
    await expect(readout(p.page, 'no-such-readout')).rejects.toThrow(/no \[data-readout="no-such-readout"\]/);
    for (const v of ['', ' ', 'abc']) {
      await p.page.$eval('[data-readout="ratio"]', (e, v) => e.setAttribute('data-value', v), v);
      await expect(readout(p.page, 'ratio'), JSON.stringify(v)).rejects.toThrow(/is not a number/);
    }
    await p.page.$eval('[data-readout="ratio"]', (e) => e.removeAttribute('data-value'));
    await expect(readout(p.page, 'ratio')).rejects.toThrow(/has no data-value/);
    await navigate(p.page, '#/lambert?theta=60'); // the panel writes its readouts again
    expect(await readout(p.page, 'ratio')).toBeCloseTo(0.5, 15);
  });

  it('a console error or an uncaught exception on a harness page fails the check after the test', async () => {
    await p.page.evaluate(() => {
      console.error('planted error');
      setTimeout(() => {
        throw new Error('planted exception');
      });
    });
    await vi.waitFor(() => expect(p.errors.length).toBeGreaterThanOrEqual(2));
    expect(() => assertNoPageErrors()).toThrow(/console\.error: planted error[\s\S]*uncaught: .*planted exception/);
    // the check has now seen them: the one after this test passes
  });

  it('expectErrors() leaves this test’s errors to the test', async () => {
    p.expectErrors();
    await p.page.evaluate(() => console.error('expected error'));
    await vi.waitFor(() => expect(p.errors.at(-1)).toBe('console.error: expected error'));
    expect(() => assertNoPageErrors()).not.toThrow();
  });
});

describe('fresh pages', () => {
  const write = (p: OpenPage, key: string): Promise<void> => p.page.evaluate((k) => localStorage.setItem(k, 'x'), key);
  const keys = (p: OpenPage): Promise<string[]> => p.page.evaluate(() => Object.keys(localStorage));

  it('start with empty storage after a page that wrote to it has closed', async () => {
    const a = await openPage('#/');
    await write(a, 'from-a');
    await a.close();
    const b = await openPage('#/');
    expect(await keys(b)).toEqual([]);
    await b.close();
  });

  it('never share storage while both are open', async () => {
    const a = await openPage('#/');
    const b = await openPage('#/');
    await write(a, 'from-a');
    await write(b, 'from-b');
    expect(await keys(a)).toEqual(['from-a']);
    expect(await keys(b)).toEqual(['from-b']);
    await a.close();
    await b.close();
  });

  it('a page handed to the next test keeps none of the last test’s listeners, errors or init scripts', async () => {
    const a = await openPage('#/');
    const seen: string[] = [];
    a.page.on('console', (m) => void seen.push(m.text()));
    await a.close();
    const b = await openPage('#/');
    // the same tab, handed on (a new tab costs ~150 ms), at the new address, not "closed"
    expect(b.page).toBe(a.page);
    expect(b.page.isClosed()).toBe(false);
    await b.page.evaluate(() => console.log('for b only'));
    await b.page.evaluate(() => console.error('an error of b’s'));
    expect(seen).toEqual([]);
    expect(a.errors).toEqual([]);
    expect(b.errors).toEqual(['console.error: an error of b’s']);
    b.expectErrors();
    await b.close();
  });

  it('a page given an init script is closed, never handed on', async () => {
    const a = await openPage('#/');
    await a.page.evaluateOnNewDocument(() => ((window as unknown as { mark: number }).mark = 1));
    await a.close();
    expect(a.page.isClosed()).toBe(true);
    const b = await openPage('#/');
    expect(b.page).not.toBe(a.page);
    expect(await b.page.evaluate(() => 'mark' in window)).toBe(false);
    await b.close();
  });
});

describe('the suite’s server, as a web host serves a Vite build', () => {
  it('sends the hashed assets once (the next page takes them from its cache) and the HTML every time', async () => {
    const load = async (): Promise<Array<{ path: string; cached: boolean }>> => {
      const p = await recordingPage();
      const seen: Array<{ path: string; cached: boolean }> = [];
      p.page.on('response', (r) => void seen.push({ path: new URL(r.url()).pathname, cached: r.fromCache() }));
      await p.page.goto(url('#/lambert'), { waitUntil: 'load' });
      await waitReady(p.page);
      await p.close();
      return seen;
    };
    await load();
    const second = await load();
    const chunks = second.filter((r) => /^\/assets\/panel-lambert-[\w-]+\.js$/.test(r.path));
    expect(chunks.length, 'the panel’s chunk was asked for').toBe(1);
    expect(chunks[0]!.cached, 'the panel’s chunk came from the cache').toBe(true);
    const html = second.filter((r) => r.path === '/index.html');
    expect(html).toEqual([{ path: '/index.html', cached: false }]);
    // what a test changes in the built site must be seen: only content-hashed names are cached
    expect(second.filter((r) => r.cached && !r.path.startsWith('/assets/'))).toEqual([]);
  });
});
