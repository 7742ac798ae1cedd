import { describe, expect, it } from 'vitest';
import { belowOneLevel, highlightWidthPx, honestyNotes, lobeStep, needsRobustLobe, resolvesLobe, ulpBelowOne } from '../../src/model/honesty.ts';
import { halfMaxAngle } from '../../src/model/phong.ts';

describe('honesty: when a view cannot show a parameter', () => {
  it('highlight width: Phong is half as wide as Blinn-Phong, and n = 10⁶ is sub-pixel on a 200 px sphere', () => {
    const p = highlightWidthPx('phong', 100, 200), b = highlightWidthPx('blinn', 100, 200);
    expect(b / p).toBeCloseTo(2, 2);
    // n = 100: θ½ = acos(2^(−1/100)) ≈ 6.75°; Blinn: 2 · 200 · sin 6.75° ≈ 47 px
    expect(b).toBeCloseTo(2 * 200 * Math.sin((halfMaxAngle(100) * Math.PI) / 180), 10);
    expect(highlightWidthPx('phong', 1e6, 200)).toBeLessThan(1);
    expect(highlightWidthPx('phong', 1e3, 200)).toBeGreaterThan(1);
    expect(highlightWidthPx('blinn', 0, 200)).toBeCloseTo(400, 10);
  });

  it('below one 8-bit level: 0.001 is black, 0.002 is level 1, gamma lifts small values', () => {
    expect(belowOneLevel(0.001)).toBe(true);
    expect(belowOneLevel(0.002)).toBe(false);
    expect(belowOneLevel(0)).toBe(false);
    expect(belowOneLevel(0.001, true)).toBe(false); // 0.001^(1/2.2) ≈ 0.043
  });

  it('precision: plain pow at n = 10⁶ in highp is a staircase of about a dozen levels', () => {
    // steps across the lobe: the base moves 2⁻²⁴ per step, the half-max band spans ln 2 / n
    const levels = Math.LN2 / 1e6 / ulpBelowOne('highp');
    expect(levels).toBeGreaterThan(10);
    expect(levels).toBeLessThan(13);
    expect(resolvesLobe(1e6, 'highp', false)).toBe(false);
    expect(resolvesLobe(1e4, 'highp', false)).toBe(true);
    expect(resolvesLobe(1e6, 'highp', true)).toBe(true);
  });

  it('precision: mediump cannot resolve plain pow beyond n ≈ 16, the robust lobe beyond n ≈ 186, nor any lobe at 10⁶', () => {
    expect(resolvesLobe(16, 'mediump', false)).toBe(true);
    expect(resolvesLobe(17, 'mediump', false)).toBe(false);
    expect(resolvesLobe(180, 'mediump', true)).toBe(true);
    expect(resolvesLobe(200, 'mediump', true)).toBe(false);
    expect(resolvesLobe(1e6, 'mediump', true)).toBe(false);
    expect(lobeStep(0, 'mediump', false)).toBe(0);
  });

  it('the robust lobe is asked for only where plain pow fails', () => {
    expect(needsRobustLobe(100, 'highp')).toBe(false);
    expect(needsRobustLobe(2e5, 'highp')).toBe(true);
    expect(needsRobustLobe(50, 'mediump')).toBe(true);
  });

  it('notes: none for an ordinary view, one of each kind for an impossible one', () => {
    expect(honestyNotes({ model: 'phong', n: 50, radiusPx: 200, precision: 'highp', robust: false, peak: 1 })).toEqual([]);
    const notes = honestyNotes({ model: 'phong', n: 1e6, radiusPx: 200, precision: 'highp', robust: false, peak: 0.001 });
    expect(notes.map((x) => x.kind).sort()).toEqual(['below-8bit', 'precision', 'subpixel']);
    for (const x of notes) expect(x.message).not.toMatch(/NaN|undefined/);
    expect(notes[0]!.param).toBe('n');
  });
});
