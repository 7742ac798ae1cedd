import { describe, expect, it } from 'vitest';
import { facetNormals } from '../../src/mesh/mesh.ts';
import { tJunctionPanel, tJunctionVertex } from '../../src/mesh/tjunction.ts';
import { closestPointOnTriangle, facetNdotLRange, facetViewSpread } from '../../src/model/facet.ts';
import { cross, dot, length, normalize, sub, type Vec3 } from '../../src/model/vec.ts';
import { withCommon } from '../../src/params/schema.ts';
import { defaults } from '../../src/params/url.ts';
import { buildMesh, meshKey, stateOf, withNormals, builtinShape, type MachValues } from '../../src/panels/mach/model.ts';
import { facetSpread, pickPixel, tJunctionStep, toView } from '../../src/panels/mach/probe.ts';
import { MESH_FILL, meshCamera, meshLighting } from '../../src/panels/mach/scene.ts';
import { schema } from '../../src/panels/mach/schema.ts';
import { transformPoint } from '../../src/panels/mach/mat.ts';

const state = (o: Partial<MachValues> = {}) => stateOf({ ...defaults(withCommon(schema)), ...o });

/** n·l and v at a dense grid of barycentric points of abc: the brute force the closed forms must match. */
function sample(a: Vec3, b: Vec3, c: Vec3, f: (p: Vec3) => number, n = 120): { min: number; max: number } {
  let min = Infinity, max = -Infinity;
  for (let i = 0; i <= n; i++) for (let j = 0; i + j <= n; j++) {
    const u = i / n, v = j / n, w = 1 - u - v;
    const p: Vec3 = [w * a[0] + u * b[0] + v * c[0], w * a[1] + u * b[1] + v * c[1], w * a[2] + u * b[2] + v * c[2]];
    const x = f(p);
    min = Math.min(min, x);
    max = Math.max(max, x);
  }
  return { min, max };
}

describe('slide 86: n·l and v across one facet (src/model/facet.ts)', () => {
  const tris: Array<[Vec3, Vec3, Vec3]> = [
    [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
    [[-0.3, -0.2, 0.1], [0.4, -0.1, 0.2], [0.1, 0.5, 0.3]],
    [[0.2, 0.1, -1], [0.9, 0.3, -1.2], [0.4, 0.8, -0.9]],
  ];
  const lights: Vec3[] = [[0.2, 0.2, 1], [3, 0.1, 0.5], [-1, -1, 0.2], [0.3, 0.3, -2], [0.25, 0.25, 0.02]];

  it('the closest point of a triangle is no farther than any sampled point, and on the triangle', () => {
    for (const [a, b, c] of tris) for (const p of lights) {
      const q = closestPointOnTriangle(p, a, b, c);
      const d = length(sub(p, q));
      expect(sample(a, b, c, (x) => length(sub(p, x))).min).toBeGreaterThanOrEqual(d - 1e-12);
      // in the plane
      const n = normalize(cross(sub(b, a), sub(c, a)));
      expect(Math.abs(dot(n, sub(q, a)))).toBeLessThan(1e-12);
    }
  });

  it('n·l = h/d: its range over the facet matches a dense sampling of n·(L − p)/|L − p|', () => {
    for (const [a, b, c] of tris) for (const L of lights) {
      const n = normalize(cross(sub(b, a), sub(c, a)));
      const r = facetNdotLRange(a, b, c, L);
      const s = sample(a, b, c, (p) => dot(n, normalize(sub(L, p))));
      expect(r.min).toBeLessThanOrEqual(s.min + 1e-12);
      expect(r.max).toBeGreaterThanOrEqual(s.max - 1e-12);
      // the sampling gets within a grid step of the true extremes
      expect(s.min - r.min).toBeLessThan(5e-3);
      expect(r.max - s.max).toBeLessThan(5e-3);
      expect(r.centroid).toBeGreaterThanOrEqual(r.min);
      expect(r.centroid).toBeLessThanOrEqual(r.max);
    }
  });

  it('a far light gives a narrow range; the light on the facet’s normal above its foot gives n·l = 1 there', () => {
    const [a, b, c] = tris[0]!;
    const near = facetNdotLRange(a, b, c, [0.25, 0.25, 0.5]);
    const far = facetNdotLRange(a, b, c, [0.25, 0.25, 50]);
    expect(near.max).toBeCloseTo(1, 14);
    expect(near.max - near.min).toBeGreaterThan(0.2);
    expect(far.max - far.min).toBeLessThan(1e-3);
  });

  it('v turns between the corners by the widest corner pair; an eye far away sees almost one v', () => {
    for (const [a, b, c] of tris) for (const E of lights) {
      const spread = facetViewSpread(a, b, c, E);
      const ang = (p: Vec3, q: Vec3): number => (Math.acos(Math.min(1, dot(normalize(sub(E, p)), normalize(sub(E, q))))) * 180) / Math.PI;
      expect(spread).toBeCloseTo(Math.max(ang(a, b), ang(b, c), ang(c, a)), 9);
      // from a corner, no point of the facet is seen further off than the widest corner pair when the eye is well away
      if (Math.abs(dot(normalize(cross(sub(b, a), sub(c, a))), sub(E, a))) > 0.5) expect(sample(a, b, c, (p) => ang(p, a)).max).toBeLessThanOrEqual(spread + 1e-9);
    }
    expect(facetViewSpread(...tris[0]!, [0, 0, 1e6])).toBeLessThan(1e-4);
  });
});

describe('the mesh view’s perspective camera', () => {
  it('puts the unit sphere’s outline at MESH_FILL of the shorter side, wide or tall', () => {
    for (const [W, H] of [[400, 300], [300, 400], [360, 360]] as const) for (const D of [1.5, 3, 20]) {
      const cam = meshCamera(W, H, 0, 0, D);
      // the tangent point of the outline in the x–z plane, seen from the eye at (0, 0, D)
      const t: Vec3 = [Math.sqrt(1 - 1 / (D * D)), 0, 1 / D];
      const [x, , , w] = transformPoint(cam.mvp, t[0], t[1], t[2]);
      const [, y, , w2] = transformPoint(cam.mvp, t[1], t[0], t[2]);
      const short = Math.min(Math.abs(x / w) * W, Math.abs(y / w2) * H);
      expect(short / Math.min(W, H)).toBeCloseTo(MESH_FILL, 12);
    }
  });

  it('pickPixel: the ray through the pixel a vertex projects to hits that vertex’s triangles', () => {
    const s = state({ mesh: 'icosphere', subdiv: 2 });
    const m = withNormals(builtinShape(s), s);
    for (const D of [null, 2, 5]) {
      const W = 301, H = 241, cam = meshCamera(W, H, 20, 10, D);
      const p: Vec3 = [m.positions[30]!, m.positions[31]!, m.positions[32]!];
      const [x, y, , w] = transformPoint(cam.mvp, p[0], p[1], p[2]);
      const px = ((x / w + 1) / 2) * W - 0.5, py = ((1 - y / w) / 2) * H - 0.5;
      const hit = pickPixel(m, cam, px, py, W, H);
      if (!hit) continue; // a vertex on the far side
      expect(length(sub(hit.posView, toView(cam, p)))).toBeLessThan(1e-9);
    }
  });
});

describe('point light and facet normals', () => {
  it('directional light, orthographic eye: one n·l and one v over every facet', () => {
    const s = state();
    const m = withNormals(builtinShape(s), s);
    const cam = meshCamera(360, 360, 0, 0, null);
    const hit = pickPixel(m, cam, 180, 150, 360, 360)!;
    const f = facetSpread(hit, cam, meshLighting('directional', 2, cam), 'directional');
    expect(f.ndotlMax - f.ndotlMin).toBe(0);
    expect(f.viewSpread).toBe(0);
    const near = facetSpread(hit, meshCamera(360, 360, 0, 0, 2), meshLighting('point', 1.3, meshCamera(360, 360, 0, 0, 2)), 'point');
    expect(near.ndotlMax - near.ndotlMin).toBeGreaterThan(0.02);
    expect(near.viewSpread).toBeGreaterThan(1);
  });

  it('the point light sits on the directional light’s line, lightDist from the mesh centre', () => {
    for (const D of [null, 3]) {
      const cam = meshCamera(360, 360, 0, 0, D);
      const L = meshLighting('point', 4, cam).lightPosView!;
      const rel = sub(L, cam.centre);
      expect(length(rel)).toBeCloseTo(4, 14);
      expect(dot(normalize(rel), meshLighting('directional', 4, cam).lightDirView)).toBeCloseTo(1, 14);
    }
  });

  it('normals=facet: every corner carries its facet’s normal; the key names it', () => {
    const s = state({ normals: 'facet' });
    const m = withNormals(builtinShape(s), s);
    const fn = facetNormals(m);
    for (let c = 0; c < m.indices.length; c++) {
      const t = Math.floor(c / 3), i = m.indices[c]!;
      for (let k = 0; k < 3; k++) expect(m.normals[3 * i + k]).toBeCloseTo(fn[3 * t + k]!, 12);
    }
    expect(meshKey(s)).toContain('facet');
    expect(meshKey(state({ mesh: 'teapot' }))).toContain('teapot');
    expect(meshKey(state({ mesh: 'teapot', normals: 'analytic' }))).toBe(meshKey(state({ mesh: 'teapot', normals: 'average', crease: 180 })));
  });

  it('buildMesh loads a model through the loader it is given, and passes its failure on', async () => {
    const tri = { positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), normals: new Float64Array(9), indices: new Uint32Array([0, 1, 2]) };
    const m = await buildMesh(state({ mesh: 'bunny' }), async (name) => (expect(name).toBe('bunny'), tri));
    expect(Array.from(m.normals.slice(0, 3))).toEqual([0, 0, 1]);
    await expect(buildMesh(state({ mesh: 'teapot' }), () => Promise.reject(new Error('no teapot')))).rejects.toThrow('no teapot');
  });
});

describe('slide 100: the T-junction panel', () => {
  const m = tJunctionPanel();
  const { m: M, top, bottom } = tJunctionVertex();
  const P = (i: number): Vec3 => [m.positions[3 * i]!, m.positions[3 * i + 1]!, m.positions[3 * i + 2]!];

  it('M lies on the left polygon’s edge T–B (its midpoint) but is no corner of the left triangles', () => {
    const mid: Vec3 = [(P(top)[0] + P(bottom)[0]) / 2, (P(top)[1] + P(bottom)[1]) / 2, (P(top)[2] + P(bottom)[2]) / 2];
    expect(length(sub(P(M), mid))).toBeLessThan(1e-15);
    const left = [0, 1].map((t) => Array.from(m.indices.slice(3 * t, 3 * t + 3)));
    expect(left.flat()).not.toContain(M);
    expect(left[1]).toEqual(expect.arrayContaining([top, bottom]));
    expect(Array.from(m.indices.slice(6, 9))).toContain(M);
  });

  it('faces the viewer (counter-clockwise from +z), fits in the unit sphere, analytic normals are unit', () => {
    const fn = facetNormals(m);
    for (let t = 0; t < m.indices.length / 3; t++) expect(fn[3 * t + 2]).toBeGreaterThan(0.5);
    for (let i = 0; i < m.positions.length / 3; i++) {
      expect(length(P(i))).toBeLessThan(1);
      expect(Math.hypot(m.normals[3 * i]!, m.normals[3 * i + 1]!, m.normals[3 * i + 2]!)).toBeCloseTo(1, 15);
    }
  });

  it('the Gouraud step at M, Lambert, directional, analytic normals: 0.6·½·(1 − cos 40°) of 255 levels', () => {
    const s = state({ mesh: 'tjunction', normals: 'analytic', model: 'lambert' });
    const mesh = withNormals(builtinShape(s), s);
    const cam = meshCamera(360, 360, 0, 0, null);
    const step = tJunctionStep(mesh, 1, 2, P(M), [P(top), P(bottom)], cam, meshLighting('directional', 2, cam), 'directional', 'lambert', 30, 'gouraud');
    // n_M = (0, 0, 1), n_T, n_B = (0, ±sin 40°, cos 40°), l = (−sin 60°, 0, cos 60°)
    expect(step).toBeCloseTo(0.6 * 0.5 * (1 - Math.cos((40 * Math.PI) / 180)) * 255, 10);
    // a light above the eye breaks the panel's up–down symmetry: the left side is the mean of T's and B's lighting
    const l = normalize([0, 0.6, 1]);
    const up = { ...meshLighting('directional', 2, cam), lightDirView: l };
    const nT: Vec3 = [0, Math.sin((40 * Math.PI) / 180), Math.cos((40 * Math.PI) / 180)], nB: Vec3 = [0, -nT[1], nT[2]];
    const hand = (0.6 * (l[2] - (Math.max(0, dot(nT, l)) + Math.max(0, dot(nB, l))) / 2)) * 255;
    expect(tJunctionStep(mesh, 1, 2, P(M), [P(top), P(bottom)], cam, up, 'directional', 'lambert', 30, 'gouraud')).toBeCloseTo(hand, 10);
    // Phong shading: the left side's interpolated normal (n_T + n_B)/2 renormalised is n_M: no step
    expect(Math.abs(tJunctionStep(mesh, 1, 2, P(M), [P(top), P(bottom)], cam, meshLighting('directional', 2, cam), 'directional', 'lambert', 30, 'phong'))).toBeLessThan(1e-12);
  });
});
