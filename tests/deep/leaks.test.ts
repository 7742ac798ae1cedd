/**
 * The long leak run (`npm run deep`, not part of `npm test`): 100 switches between the panels
 * after eight warm-up rounds, and the JS heap after a full collection no more than 2 MB or 10 %
 * larger. It catches what no object count names: a closure or an array that grows per switch.
 * `npm test` has the exact counts instead (tests/browser/robust.test.ts, "no leaks": GL objects,
 * canvases, contexts, observers, listeners over three rounds), in a quarter of the time.
 */
import { describe, expect, it } from 'vitest';
import { navigate, openPage } from '../browser/harness.ts';
import { liveTotal, panelIds, SMALL, stats } from '../browser/robust-util.ts';

describe('no leaks', () => {
  it('switching between all panels 100 times leaves live GL objects and the JS heap flat', async () => {
    const p = await openPage('#/', SMALL);
    const ids = await panelIds(p.page);
    const cdp = await p.page.createCDPSession();
    const heap = async (): Promise<number> => {
      await cdp.send('HeapProfiler.collectGarbage');
      return (await cdp.send('Runtime.getHeapUsage')).usedSize;
    };
    // one switch opens the next panel in turn (round-robin over all of them, with the home page
    // between rounds), so every panel is opened and closed many times
    let k = 0;
    const switches = async (n: number): Promise<void> => {
      for (let i = 0; i < n; i++, k++) await navigate(p.page, k % (ids.length + 1) === ids.length ? '#/' : `#/${ids[k % (ids.length + 1)]}`);
    };
    // warm up: caches, JIT (eleven panels now: each needs a few visits before V8 settles).
    // Measured on 640×400, heap after each 96 switches following 4 warm-up rounds: 7.46, 9.20,
    // 9.37, 9.46 MB: it settles (no leak), but after 4 rounds it still grew 1.7 MB of the 2 MB
    // margin; after 8 rounds the growth left is a few hundred kB
    await switches(8 * (ids.length + 1));
    await navigate(p.page, '#/');
    const heap0 = await heap();
    const live0 = await stats(p.page);
    await switches(100);
    await navigate(p.page, '#/');
    const heap1 = await heap();
    const live1 = await stats(p.page);
    console.log(`heap before ${(heap0 / 1e6).toFixed(2)} MB, after 100 more switches ${(heap1 / 1e6).toFixed(2)} MB; live GL objects ${liveTotal(live0)} → ${liveTotal(live1)}`);
    expect(live1.live).toEqual(live0.live);
    expect(liveTotal(live1)).toBe(0);
    // margin: 2 MB or 10 %, whichever is larger. Two runs of the same code grew by 0.22 and 0.85 MB
    // (V8's caches settling); a leak of 20 kB per switch (one canvas or program kept) exceeds it
    expect(heap1 - heap0).toBeLessThan(Math.max(2e6, heap0 * 0.1));
    await p.close();
  }, 15 * 60_000);
});
