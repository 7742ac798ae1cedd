import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { toByte } from '../../src/model/encode.ts';
import { coolToWarm, goochPaper } from '../../src/model/npr.ts';
import type { Vec3 } from '../../src/model/vec.ts';
import { compareGolden } from './golden.ts';
import { navigate, openPage, readout, readView, type OpenPage } from './harness.ts';

/** The centre pixel of the sphere faces the eye: n = (0, 0, 1), so n·l = cos θ (slide 105). */
const centre = (f: { width: number; height: number; data: Uint8Array }): Vec3 => {
  const i = (Math.floor(f.height / 2) * f.width + Math.floor(f.width / 2)) * 4;
  return [f.data[i]!, f.data[i + 1]!, f.data[i + 2]!];
};

describe('#/npr', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/npr');
  });
  afterAll(async () => {
    await p.close();
  });

  it('matches its golden frame at the defaults (≤ 1 per channel, 0 pixels beyond)', async () => {
    const r = await compareGolden(p.page, 'npr-default', await readView(p.page, 'npr'));
    expect(r.badPixels, r.message).toBe(0);
  });

  it('the centre pixel is slide 105’s c = k_w c_w + (1 − k_w) c_c within 1/255, θ beyond 90° included', async () => {
    for (const [theta, cool, warm] of [
      [0, [0.1, 0.25, 0.75], [0.95, 0.75, 0.2]],
      [45, [0.1, 0.25, 0.75], [0.95, 0.75, 0.2]],
      [90, [0, 0, 1], [1, 1, 0]],
      [120, [0.2, 0.6, 0.3], [0.9, 0.1, 0.4]],
      [-150, [0.05, 0.1, 0.5], [1, 0.6, 0]],
      [180, [0.3, 0.3, 0.9], [0.9, 0.9, 0.3]],
    ] as const) {
      await navigate(p.page, `#/npr?theta=${theta}&cool=${cool.join(',')}&warm=${warm.join(',')}`);
      const want = coolToWarm(Math.cos((theta * Math.PI) / 180), cool, warm);
      const got = centre(await readView(p.page, 'npr'));
      for (let c = 0; c < 3; c++) expect(Math.abs(got[c]! - toByte(want[c]!)), `θ=${theta} channel ${c}`).toBeLessThanOrEqual(1);
      // the probe at the centre reads the same formula
      expect(await readout(p.page, 'kw')).toBeCloseTo((1 + Math.cos((theta * Math.PI) / 180)) / 2, 2);
    }
  });

  it('the paper’s form: k_cool = (0,0,b) + α k_d, k_warm = (y,y,0) + β k_d, at the centre within 1/255', async () => {
    for (const [theta, b, y, alpha, beta, kd] of [
      [30, 0.4, 0.4, 0.2, 0.6, [0.75, 0.1, 0.1]],
      [100, 0.55, 0.3, 0.5, 0.25, [0.2, 0.8, 0.4]],
      [160, 0.2, 0.7, 0.1, 0.9, [0.5, 0.5, 0.5]],
    ] as const) {
      await navigate(p.page, `#/npr?gooch=paper&theta=${theta}&b=${b}&y=${y}&alpha=${alpha}&beta=${beta}&surface=${kd.join(',')}`);
      const want = goochPaper(Math.cos((theta * Math.PI) / 180), { b, y, alpha, beta, kd });
      const got = centre(await readView(p.page, 'npr'));
      for (let c = 0; c < 3; c++) expect(Math.abs(got[c]! - toByte(Math.min(1, want[c]!))), `θ=${theta} channel ${c}`).toBeLessThanOrEqual(1);
    }
  });

  it('counts edges: the sphere is closed with one silhouette loop, the cube outlines itself with six', async () => {
    await navigate(p.page, '#/npr');
    expect(await readout(p.page, 'triangles')).toBe(5120);
    expect(await readout(p.page, 'edges')).toBe(7680);
    expect(await readout(p.page, 'boundary_edges')).toBe(0);
    expect(await readout(p.page, 'crease_edges')).toBe(0);
    expect(await readout(p.page, 'silhouette_edges')).toBeGreaterThan(40);
    await navigate(p.page, '#/npr?model=cube&camera=orthographic&turn=30&tilt=20');
    expect(await readout(p.page, 'silhouette_edges')).toBe(6);
    expect(await readout(p.page, 'crease_edges')).toBe(12);
    await navigate(p.page, '#/npr?model=tube');
    expect(await readout(p.page, 'boundary_edges')).toBe(48);
  });

  it('loads the teapot when chosen, and matches its golden', async () => {
    await navigate(p.page, '#/npr?model=teapot');
    expect(await readout(p.page, 'triangles')).toBeGreaterThan(6000);
    expect(await readout(p.page, 'boundary_edges')).toBeGreaterThan(0);
    const r = await compareGolden(p.page, 'npr-teapot', await readView(p.page, 'npr'));
    expect(r.badPixels, r.message).toBe(0);
    expect(p.errors).toEqual([]);
  });
});
