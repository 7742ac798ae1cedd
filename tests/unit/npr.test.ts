import { describe, expect, it } from 'vitest';
import { buildEdges, classifyEdges, EDGE_SILHOUETTE, type Eye } from '../../src/mesh/edges.ts';
import { icosphere } from '../../src/mesh/mesh.ts';
import { cube } from '../../src/mesh/shapes.ts';
import { tube } from '../../src/mesh/tube.ts';
import { coolToWarm, goochPaper, goochPaperColours, warmWeight } from '../../src/model/npr.ts';
import { camera, stateOf, type ModelName, type NprState } from '../../src/panels/npr/model.ts';
import { schema } from '../../src/panels/npr/schema.ts';
import { defaults } from './npr-helpers.ts';

describe('cool-to-warm shading (slide 105)', () => {
  it('k_w = (1 + n·l)/2: warm facing the light, cool facing away, the mean at the terminator', () => {
    const cool = [0.1, 0.2, 0.9] as const, warm = [0.9, 0.8, 0.1] as const;
    expect(warmWeight(1)).toBe(1);
    expect(warmWeight(-1)).toBe(0);
    expect(warmWeight(0)).toBe(0.5);
    expect(coolToWarm(1, cool, warm)).toEqual(warm);
    expect(coolToWarm(-1, cool, warm)).toEqual(cool);
    const mid = coolToWarm(0, cool, warm);
    for (let c = 0; c < 3; c++) expect(mid[c]).toBeCloseTo((cool[c]! + warm[c]!) / 2, 15);
    // unclamped: n·l = −0.5 still differs from n·l = −1
    expect(coolToWarm(-0.5, cool, warm)[0]).toBeCloseTo(0.25 * 0.9 + 0.75 * 0.1, 15);
  });

  it('the paper’s colours: k_cool = (0,0,b) + α k_d, k_warm = (y,y,0) + β k_d', () => {
    const p = { b: 0.4, y: 0.4, alpha: 0.2, beta: 0.6, kd: [0.5, 0.25, 1] as const };
    const { cool, warm } = goochPaperColours(p);
    expect(cool[0]).toBeCloseTo(0.1, 15);
    expect(cool[1]).toBeCloseTo(0.05, 15);
    expect(cool[2]).toBeCloseTo(0.6, 15);
    expect(warm[0]).toBeCloseTo(0.7, 15);
    expect(warm[1]).toBeCloseTo(0.55, 15);
    expect(warm[2]).toBeCloseTo(0.6, 15);
    expect(goochPaper(1, p)).toEqual(warm);
    expect(goochPaper(-1, p)).toEqual(cool);
  });
});

const toward = (turnDeg: number, tiltDeg: number, model: ModelName = 'cube', cam: NprState['camera'] = 'orthographic'): Eye => camera(stateOf({ ...defaults(schema), model, camera: cam, turn: turnDeg, tilt: tiltDeg }), 400, 400).eye;

describe('edges by slide 106’s tests', () => {
  const c = cube();
  const adj = buildEdges(c);

  it('a triangulated cube has 8 corners, 18 edges (12 sides, 6 face diagonals), closed, consistently wound', () => {
    expect(adj.a.length).toBe(18);
    expect([...adj.f1].every((f) => f >= 0)).toBe(true);
    expect(adj.misoriented).toBe(0);
    expect(adj.nonManifold).toBe(0);
  });

  it('its 12 sides are creases at 60°, the 6 diagonals (coplanar faces) are not; every edge is one at 0°', () => {
    const { counts } = classifyEdges(adj, c.positions, toward(30, 20), 60);
    expect(counts.crease).toBe(12);
    expect(counts.boundary).toBe(0);
    // n₀·n₁ = 0 on the sides, 1 on the diagonals: at 90° the sides still count (≤), at 91° none
    expect(classifyEdges(adj, c.positions, toward(30, 20), 90).counts.crease).toBe(12);
    expect(classifyEdges(adj, c.positions, toward(30, 20), 91).counts.crease).toBe(0);
    expect(classifyEdges(adj, c.positions, toward(30, 20), 0).counts.crease).toBe(18);
  });

  it('turned and tilted so that three faces show, six edges outline it (orthographic and perspective)', () => {
    for (const [turn, tilt] of [[30, 20], [-50, 35], [120, -25]] as const) {
      expect(classifyEdges(adj, c.positions, toward(turn, tilt), 60).counts.silhouette, `${turn}, ${tilt}`).toBe(6);
      expect(classifyEdges(adj, c.positions, toward(turn, tilt, 'cube', 'perspective'), 60).counts.silhouette, `perspective ${turn}, ${tilt}`).toBe(6);
    }
  });

  it('seen square-on, ≤ 0 marks every edge of the four edge-on side faces: 16, diagonals included', () => {
    // e·n = 0 exactly on the sides: front–side 4, back–side 4, side–side 4, the sides' diagonals 4
    const { counts } = classifyEdges(adj, c.positions, { kind: 'direction', toward: [0, 0, 1] }, 60);
    expect(counts.silhouette).toBe(16);
  });

  it('a closed model has no boundary edges; an open tube has 2 × slices', () => {
    const s = icosphere(3);
    expect(classifyEdges(buildEdges(s), s.positions, toward(10, 10), 60).counts.boundary).toBe(0);
    const t = tube(24, 4);
    const ta = buildEdges(t);
    const r = classifyEdges(ta, t.positions, toward(10, 10), 60).counts;
    expect(r.boundary).toBe(48);
    // 24 × 4 quads: 24·5 rings + 24·4 verticals + 24·4 diagonals
    expect(r.edges).toBe(24 * 5 + 24 * 4 + 24 * 4);
  });

  it('the silhouette of a sphere is one closed loop: every vertex on it has two silhouette edges, all connected', () => {
    const s = icosphere(3);
    const a = buildEdges(s);
    for (const eye of [toward(17, 23, 'teapot'), toward(-71, 5, 'teapot', 'perspective')]) {
      const { flags, counts } = classifyEdges(a, s.positions, eye, 60);
      expect(counts.silhouette).toBeGreaterThan(20);
      const degree = new Map<number, number[]>();
      for (let k = 0; k < flags.length; k++) {
        if (!(flags[k]! & EDGE_SILHOUETTE)) continue;
        for (const [u, v] of [[a.a[k]!, a.b[k]!], [a.b[k]!, a.a[k]!]] as const) degree.set(u, [...(degree.get(u) ?? []), v]);
      }
      for (const [, nb] of degree) expect(nb.length).toBe(2);
      // walk the loop from any vertex: it comes back having visited every silhouette vertex
      const start = degree.keys().next().value!;
      let prev = -1, at = start, steps = 0;
      do {
        const nb = degree.get(at)!;
        const next = nb[0] !== prev ? nb[0]! : nb[1]!;
        prev = at;
        at = next;
        steps++;
      } while (at !== start && steps <= degree.size);
      expect(steps).toBe(degree.size);
      expect(steps).toBe(counts.silhouette);
    }
  });
});
