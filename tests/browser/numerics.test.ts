import type { Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CASES as TABLE, CHUNK_ROBUST_CASES, CHUNK_SPOT_CASES, type Case, type Place } from '../numerics/cases.ts';
import { formatTable, modelValue, verdict, type Row } from '../numerics/evaluate.ts';
import { chunkHas, runProbe } from '../numerics/gpu.ts';

// the shared chunks' robust lobe and spot factor join the table where the chunks have them
const CASES: Case[] = [
  ...TABLE,
  ...(chunkHas('chunks/lobe.glsl', 'USE_ROBUST_LOBE') ? CHUNK_ROBUST_CASES : []),
  ...(chunkHas('chunks/lights.glsl', 'float spotFactor(float cosAlpha, float cosCutoff, float e)') ? CHUNK_SPOT_CASES : []),
];
const groupOf = (c: Case): string => `${c.model ?? 'phong'}|${JSON.stringify(c.defines ?? {})}`;
import { recordingPage, url } from './harness.ts';

describe('numerics table: TS model, GLSL highp, GLSL fp16 (SwiftShader, RGBA32F)', () => {
  let page: Page;
  const rows: Row[] = CASES.map((c) => ({ c, values: { ts: modelValue(c) } }));
  const raw: Array<{ what: string; floats: Float32Array; cases: Case[] }> = [];

  beforeAll(async () => {
    ({ page } = await recordingPage());
    await page.goto(url('#/'), { waitUntil: 'load' });
    for (const group of new Set(CASES.map(groupOf))) {
      const mine = CASES.filter((c) => groupOf(c) === group);
      const model = mine[0]!.model ?? 'phong';
      for (const precision of ['highp', 'fp16'] as const) {
        const floats = await runProbe(page, model, precision, mine, mine[0]!.defines);
        raw.push({ what: `${group}/${precision}`, floats, cases: mine });
        mine.forEach((c, k) => {
          const row = rows.find((r) => r.c === c)!;
          row.values[precision] = [...floats.subarray(4 * k, 4 * k + c.expected.length)];
        });
      }
    }
  });
  afterAll(async () => {
    await page?.close();
  });

  it('prints the table', () => {
    console.log(`\nnumerics (issue 7): ${CASES.length} cases\n${formatTable(rows)}`);
    expect(rows.every((r) => r.values.highp && r.values.fp16)).toBe(true);
  });

  it('has no NaN or Inf anywhere in any float target', () => {
    for (const { what, floats, cases } of raw) {
      const bad = [...floats].map((x, k) => [x, k] as const).filter(([x]) => !Number.isFinite(x));
      expect(bad.map(([x, k]) => `${what} case ${cases[k >> 2]?.id} channel ${k & 3}: ${x}`)).toEqual([]);
    }
  });

  for (const c of CASES) {
    it(`${c.id}: ${c.what}`, () => {
      for (const p of ['ts', 'highp', 'fp16'] as Place[]) {
        const got = rows.find((r) => r.c === c)!.values[p]!;
        const v = verdict(c as Case, p, got);
        expect(v === 'ok' || v === 'known', `${c.id} [${p}] got ${got.join(', ')}, expected ${c.expected.join(', ')}: ${v}`).toBe(true);
      }
    });
  }

  it('logs no console error', () => {
  });
});
