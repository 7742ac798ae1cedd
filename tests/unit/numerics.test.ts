import { describe, expect, it } from 'vitest';
import { CASES } from '../numerics/cases.ts';
import { formatTable, modelValue, verdict } from '../numerics/evaluate.ts';
import { attenuation } from '../../src/model/lights.ts';
import { specularLobe } from '../../src/model/phong.ts';
import { angleLobe, ATTENUATION_MIN_DENOMINATOR, cappedAttenuation, safeNormalize, softEdge, normalMatrix } from '../../src/model/robust.ts';
import { encodeColour } from '../../src/model/encode.ts';

describe('numerics table: the double-precision model', () => {
  const rows = CASES.map((c) => ({ c, values: { ts: modelValue(c) } }));

  it('has every family of issue 7 with several cases, unique ids', () => {
    const ids = new Set(CASES.map((c) => c.id));
    expect(ids.size).toBe(CASES.length);
    for (const fam of ['exponent', 'degenerate', 'attenuation', 'spot', 'grazing', 'interpolation'] as const) {
      expect(CASES.filter((c) => c.family === fam).length, fam).toBeGreaterThanOrEqual(3);
    }
  });

  for (const { c, values } of rows) {
    it(`${c.id}: ${c.what}`, () => {
      const v = verdict(c, 'ts', values.ts);
      expect(v === 'ok' || v === 'known', `${c.id}: got ${values.ts.join(', ')}, expected ${c.expected.join(', ')}: ${v}`).toBe(true);
      for (const x of values.ts) expect(Number.isNaN(x), `${c.id} NaN`).toBe(false);
    });
  }

  it('prints the model column', () => {
    const t = formatTable(rows);
    console.log(`\nnumerics, TS model only (the browser suite adds GLSL highp and fp16):\n${t}`);
    expect(t).toContain('exp/n0-edge');
  });
});

describe('guards do not change well-defined answers', () => {
  it('the capped attenuation equals attenuation() wherever the denominator is ≥ the cap', () => {
    for (const [r, a, b, c] of [[3, 0.25, 0.5, 1], [0.5, 1, 0, 0], [100, 0, 0, 1], [0.01, 0, 1, 0], [2, 0, 0, 0], [1e300, 1, 0, 0]] as const) {
      expect(cappedAttenuation(r, a, b, c)).toBe(attenuation(r, a, b, c));
    }
    expect(cappedAttenuation(1e-3, 1, 0, 0)).toBe(1 / ATTENUATION_MIN_DENOMINATOR);
    expect(attenuation(1e-3, 1, 0, 0)).toBeCloseTo(1e6, 6);
    expect(cappedAttenuation(2, 0, -0.25, 1)).toBe(1);
    // continuous at r = 0 where attenuation() jumps to 1
    expect(cappedAttenuation(0, 0, 1, 0)).toBe(1e4);
    expect(attenuation(0, 0, 1, 0)).toBe(1);
  });

  it('the robust lobe equals the plain lobe away from stiff inputs', () => {
    for (const phi of [0, 5, 20, 45, 80]) {
      for (const n of [0.5, 1, 10, 100]) {
        const p = (phi * Math.PI) / 180;
        const got = angleLobe([0, 0, 1], [Math.sin(p), 0, Math.cos(p)], n);
        expect(Math.abs(got - specularLobe(Math.cos(p), n))).toBeLessThan(1e-12);
      }
    }
    expect(angleLobe([0, 0, 1], [1, 0, 0], 10)).toBe(0);
    expect(angleLobe([0, 0, 1], [0.6, 0, -0.8], 0)).toBe(0);
  });

  it('the robust lobe keeps precision where the plain one cannot (φ = 0.001°, n = 10⁶)', () => {
    const p = (0.001 * Math.PI) / 180;
    const exact = Math.exp(1e6 * Math.log1p(-2 * Math.sin(p / 2) ** 2));
    expect(Math.abs(angleLobe([0, 0, 1], [Math.sin(p), 0, Math.cos(p)], 1e6) / exact - 1)).toBeLessThan(1e-9);
  });

  it('safeNormalize equals plain normalisation for ordinary vectors and returns the fallback otherwise', () => {
    const v = safeNormalize([3, 0, 4]);
    expect(v[0]).toBeCloseTo(0.6, 15);
    expect(v[2]).toBeCloseTo(0.8, 15);
    expect(safeNormalize([0, 0, 0], [0, 0, 1])).toEqual([0, 0, 1]);
    expect(safeNormalize([Infinity, 0, 0])).toEqual([0, 0, 0]);
    expect(safeNormalize([1e-300, 0, 1e-300])[0]).toBeCloseTo(Math.SQRT1_2, 15);
  });

  it('softEdge is smoothstep for e0 < e1 and a step when they meet', () => {
    expect(softEdge(0, 1, 0.25)).toBeCloseTo(0.15625, 15);
    expect(softEdge(0.5, 0.5, 0.5)).toBe(1);
    expect(softEdge(0.5, 0.5, 0.4999)).toBe(0);
  });

  it('the normal matrix is the inverse transpose (identity for a singular matrix)', () => {
    const m = normalMatrix([2, 0, 0, 0, 4, 0, 0, 1, 1]);
    // M = [[2,0,0],[0,4,1],[0,0,1]]; (M⁻¹)ᵀ column-major
    const want = [0.5, 0, 0, 0, 0.25, -0.25, 0, 0, 1];
    m.forEach((x, k) => expect(x).toBeCloseTo(want[k]!, 15));
    expect(normalMatrix([1, 0, 0, 0, 0, 0, 0, 0, 1])).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it('encodeColour shows a NaN channel as 0 and leaves others as before', () => {
    expect(encodeColour([NaN, 0.25, 3], { gamma: false })).toEqual([0, 0.25, 1]);
    expect(encodeColour([0.1, 0.2, 0.3], { gamma: false })).toEqual([0.1, 0.2, 0.3]);
  });
});
