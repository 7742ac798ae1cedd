import { describe, expect, it } from 'vitest';
import { facetNormals, icosphere, triangleCount, uvSphere, vertexCount, withAveragedNormals, type MeshData } from '../../src/mesh/mesh.ts';

function maxAngleToAnalytic(m: MeshData): number {
  let worst = 0;
  for (let i = 0; i < vertexCount(m); i++) {
    const p = [m.positions[3 * i]!, m.positions[3 * i + 1]!, m.positions[3 * i + 2]!];
    const n = [m.normals[3 * i]!, m.normals[3 * i + 1]!, m.normals[3 * i + 2]!];
    const c = (p[0]! * n[0]! + p[1]! * n[1]! + p[2]! * n[2]!) / Math.hypot(...p);
    worst = Math.max(worst, Math.acos(Math.min(1, c)));
  }
  return worst;
}

describe('spheres', () => {
  it('UV sphere: counts, unit radius, outward counter-clockwise facets', () => {
    const m = uvSphere(12, 6);
    expect(triangleCount(m)).toBe(12 * 6 * 2 - 2 * 12);
    expect(vertexCount(m)).toBe(13 * 7);
    for (let i = 0; i < vertexCount(m); i++) expect(Math.hypot(m.positions[3 * i]!, m.positions[3 * i + 1]!, m.positions[3 * i + 2]!)).toBeCloseTo(1, 14);
    const fn = facetNormals(m);
    for (let f = 0; f < triangleCount(m); f++) {
      const a = m.indices[3 * f]!;
      // facet normal points away from the centre
      const d = fn[3 * f]! * m.positions[3 * a]! + fn[3 * f + 1]! * m.positions[3 * a + 1]! + fn[3 * f + 2]! * m.positions[3 * a + 2]!;
      expect(d).toBeGreaterThan(0);
    }
  });
  it('icosphere: 20·4^level triangles, outward facets', () => {
    for (const level of [0, 1, 2, 3]) {
      const m = icosphere(level);
      expect(triangleCount(m)).toBe(20 * 4 ** level);
      expect(vertexCount(m)).toBe(10 * 4 ** level + 2);
      const fn = facetNormals(m);
      for (let f = 0; f < triangleCount(m); f++) {
        const a = m.indices[3 * f]!;
        expect(fn[3 * f]! * m.positions[3 * a]! + fn[3 * f + 1]! * m.positions[3 * a + 1]! + fn[3 * f + 2]! * m.positions[3 * a + 2]!).toBeGreaterThan(0);
      }
    }
  });
  it('averaged vertex normals are exact by symmetry on the icosahedron and its first split', () => {
    for (const w of ['uniform', 'area', 'angle'] as const) for (const l of [0, 1]) expect(maxAngleToAnalytic(withAveragedNormals(icosphere(l), w)), w).toBeLessThan(1e-7);
  });
  it('averaged vertex normals approach the analytic ones at first order in the edge length', () => {
    // each level halves the edge length h; irregular valence makes the worst error O(h)
    for (const w of ['uniform', 'area', 'angle'] as const) {
      const errs = [3, 4, 5].map((l) => maxAngleToAnalytic(withAveragedNormals(icosphere(l), w)));
      for (let i = 1; i < errs.length; i++) {
        const ratio = errs[i]! / errs[i - 1]!;
        expect(ratio, w).toBeGreaterThan(0.45);
        expect(ratio, w).toBeLessThan(0.55);
      }
      expect(errs[2]!, w).toBeLessThan(0.003);
    }
  });
  it('averaged normals of a UV sphere do not show the seam', () => {
    const m = withAveragedNormals(uvSphere(16, 8));
    // vertex 0 and vertex 16 of each row sit at the same place (the seam): same normal
    for (let j = 1; j < 8; j++) {
      const a = j * 17, b = j * 17 + 16;
      for (let c = 0; c < 3; c++) expect(m.normals[3 * a + c]).toBeCloseTo(m.normals[3 * b + c]!, 14);
    }
    expect(maxAngleToAnalytic(m)).toBeLessThan(0.05);
  });
});
