import type { Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { measureLobeCost } from '../numerics/cost.ts';
import { recordingPage, url } from './harness.ts';

/**
 * The robust lobe's cost beside plain pow (issue 7). Timing is printed, never asserted; what
 * is asserted is that both programs draw the same lobe where plain pow is exact enough (n = 10).
 * A larger run: COST_SIZE=256 COST_RUNS=21 npx vitest run --project browser tests/browser/numerics-cost.test.ts
 */
describe('robust lobe vs plain pow', () => {
  let page: Page;
  beforeAll(async () => {
    ({ page } = await recordingPage());
    await page.goto(url('#/'), { waitUntil: 'load' });
  });
  afterAll(async () => {
    await page?.close();
  });

  it('draws the same lobe at n = 10 and prints the cost ratio (median)', async () => {
    const size = Number(process.env.COST_SIZE ?? 96), runs = Number(process.env.COST_RUNS ?? 7);
    for (const precision of ['highp', 'fp16'] as const) {
      const r = await measureLobeCost(page, { size, runs, iterations: 16, n: 10, precision });
      console.log(`lobe cost (${precision}, SwiftShader, ${r.size}² px × ${r.iterations} lobes, median of ${r.runs}): baseline ${r.baseline.toFixed(2)} ms, plain pow ${r.plain.toFixed(2)} ms, robust ${r.robust.toFixed(2)} ms; angleLobe/plain frame ${r.ratio.toFixed(2)}, lobe alone ${r.lobeRatio.toFixed(2)}${r.chunkRobust ? `; lobe.glsl USE_ROBUST_LOBE ${r.chunkRobust.ms.toFixed(2)} ms, frame ${r.chunkRobust.ratio.toFixed(2)}, lobe alone ${r.chunkRobust.lobeRatio.toFixed(2)}` : ''}`);
      expect(r.plainValues.length).toBe(size * size);
      let maxDiff = 0;
      r.plainValues.forEach((x, k) => (maxDiff = Math.max(maxDiff, Math.abs(x - r.robustValues[k]!))));
      expect(maxDiff, precision).toBeLessThan(precision === 'highp' ? 1e-5 : 4 / 255);
      expect(r.plainValues.some((x) => x > 0.1), 'the lobe is in the frame').toBe(true);
      for (const x of [...r.plainValues, ...r.robustValues]) if (!Number.isFinite(x)) throw new Error('non-finite value in the cost target');
    }
  });
});
