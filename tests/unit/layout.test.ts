import { describe, expect, it } from 'vitest';
import { bestRowGrid, compactSizes, stageSizes, textScale } from '../../src/shell/layout.ts';

/** The stage's arithmetic (src/shell/layout.ts), checked without a browser. */
describe('stage layout arithmetic', () => {
  const screen = 1920 * 1080;
  it('a square view on a 1920×1080 stage: whole, at least 40 % of the screen, the controls keep their column', () => {
    const body = { width: 1896, height: 990 }; // the screen less the title line and margins
    const s = stageSizes(body, 1, 24);
    expect(s.primary.width).toBe(s.primary.height);
    expect(s.primary.height).toBeLessThanOrEqual(body.height - 24);
    expect(s.primary.width).toBeLessThanOrEqual(body.width - 300);
    expect((s.primary.width * s.primary.height) / screen).toBeGreaterThanOrEqual(0.4);
  });
  it('a wide plot is bounded by the width it leaves the controls, keeping its aspect', () => {
    const s = stageSizes({ width: 1896, height: 990 }, 2, 0);
    expect(s.primary.width).toBeLessThanOrEqual(0.72 * 1896 + 1);
    expect(s.primary.width / s.primary.height).toBeCloseTo(2, 1);
  });
  it('a portrait phone: the picture on top, at most 55 % of the height, the controls below', () => {
    const s = stageSizes({ width: 390, height: 780 }, 1, 0);
    expect(s.primary.width).toBeLessThanOrEqual(390);
    expect(s.primary.height).toBeLessThanOrEqual(0.55 * 780 + 1);
    expect(s.areas).toBe('"primary" "side" "figures"');
  });
  it('five compared spheres take three over two on a 16:9 stage; three stay in one row', () => {
    const fit = (aspect: number, rows: number) => stageSizes({ width: 1896, height: 990 }, aspect, rows * 24, 0.8).primary;
    const five = bestRowGrid(5, fit);
    expect([five.columns, five.rows]).toEqual([3, 2]);
    expect((5 * five.side ** 2) / screen).toBeGreaterThan(0.4);
    const three = bestRowGrid(3, fit);
    expect(three.rows).toBe(1);
  });
  it('figure text for a hall: ticks ≥ 16 px and labels ≥ 20 px at 1920; the plots’ own sizes elsewhere', () => {
    const t = textScale('stage', 1920)!;
    expect(t.tick).toBeGreaterThanOrEqual(16);
    expect(t.label).toBeGreaterThanOrEqual(20);
    expect(textScale('stage', 800)!.tick).toBe(14);
    expect(textScale('document', 1920)).toBeNull();
    expect(textScale('compact', 1920)).toBeNull();
  });
  it('compact: beside its controls in a 600-px column, above them when narrower', () => {
    const c = compactSizes(600, 1);
    expect(c.beside).toBe(true);
    expect(c.primary.width).toBeLessThanOrEqual(440);
    expect(compactSizes(400, 1).beside).toBe(false);
    expect(compactSizes(400, 1).primary.height).toBeLessThanOrEqual(420);
  });
});
