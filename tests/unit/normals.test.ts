import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
import bunny from 'bunny';
import { buildModel } from '../../src/mesh/build-models.ts';
import { meshReport } from '../../src/mesh/check.ts';
import { decodeModel } from '../../src/mesh/model-file.ts';
import { normalsOfListing, triangleNormal } from '../../src/model/normals.ts';
import { computed, listing, stateOf } from '../../src/panels/normals/model.ts';
import { schema } from '../../src/panels/normals/schema.ts';
import { defaults } from './npr-helpers.ts';

describe('the normal of a triangle (slides 108–110)', () => {
  it('matches the closed form of the plane x/a + y/b + z/c = 1: n ∝ (bc, ac, ab), area ½√(b²c² + a²c² + a²b²)', () => {
    for (const [a, b, c] of [[1, 1, 1], [2, 3, 5], [0.5, 7, 0.25], [-3, 2, 4]] as const) {
      const t = triangleNormal([a, 0, 0], [0, b, 0], [0, 0, c]);
      const len = Math.hypot(b * c, a * c, a * b);
      expect(t.area).toBeCloseTo(len / 2, 12);
      expect(t.unit[0]).toBeCloseTo((b * c) / len, 12);
      expect(t.unit[1]).toBeCloseTo((a * c) / len, 12);
      expect(t.unit[2]).toBeCloseTo((a * b) / len, 12);
    }
    // a right triangle in the x–y plane, counter-clockwise from +z: n = +z, area = ab/2
    const r = triangleNormal([1, 1, 0], [4, 1, 0], [1, 3, 0]);
    expect(r.unit).toEqual([0, 0, 1]);
    expect(r.area).toBe(3);
    expect(triangleNormal([0, 0, 0], [1, 1, 1], [2, 2, 2]).unit).toEqual([0, 0, 0]);
  });

  it('winding=cw sends p0, p2, p1: the normal flips and the triangle faces away', () => {
    const v = defaults(schema);
    const ccw = computed(stateOf(v)), cw = computed(stateOf({ ...v, winding: 'cw' }));
    for (let c = 0; c < 3; c++) expect(cw.unit[c]).toBeCloseTo(-ccw.unit[c]!, 15);
    expect(cw.area).toBeCloseTo(ccw.area, 12);
    expect(ccw.facing).toBe('front');
    expect(cw.facing).toBe('back');
  });

  it('OpenGL uses the last normal specified (slide 111)', () => {
    // the slide's per-vertex listing
    const perVertex = normalsOfListing([{ fn: 'glNormal3f', args: [1, 1, 1] }, { fn: 'glVertex3f', args: [3, 4, 5] }, { fn: 'glNormal3f', args: [1, 1, 0] }, { fn: 'glVertex3f', args: [10, 5, 2] }]);
    expect(perVertex.map((g) => g.normal)).toEqual([[1, 1, 1], [1, 1, 0]]);
    // the slide's per-face listing: both vertices take (1,1,1)
    const perFace = normalsOfListing([{ fn: 'glNormal3f', args: [1, 1, 1] }, { fn: 'glVertex3f', args: [3, 4, 5] }, { fn: 'glVertex3f', args: [10, 5, 2] }]);
    expect(perFace.map((g) => g.normal)).toEqual([[1, 1, 1], [1, 1, 1]]);
    // none: all identical, OpenGL's initial (0,0,1)
    expect(normalsOfListing([{ fn: 'glVertex3f', args: [3, 4, 5] }, { fn: 'glVertex3f', args: [10, 5, 2] }]).map((g) => g.normal)).toEqual([[0, 0, 1], [0, 0, 1]]);
    // the panel's listings
    const v = defaults(schema);
    expect(normalsOfListing(listing(stateOf({ ...v, spec: 'face' }))).map((g) => g.normal)).toEqual([v.n0, v.n0, v.n0]);
    expect(normalsOfListing(listing(stateOf(v))).map((g) => g.normal)).toEqual([v.n0, v.n1, v.n2]);
    expect(normalsOfListing(listing(stateOf({ ...v, winding: 'cw' }))).map((g) => g.normal)).toEqual([v.n0, v.n2, v.n1]);
  });
});

describe('npm run models: public/models', () => {
  const dir = resolve(import.meta.dirname, '../../public/models');
  const g = new TeapotGeometry(1, 10, true, true, true, true, true);
  const raws = {
    teapot: { positions: Array.from(g.getAttribute('position').array), indices: Array.from(g.getIndex()!.array) },
    bunny: { positions: bunny.positions.flat(), indices: bunny.cells.flat() },
  };

  it.each(['teapot', 'bunny'] as const)('%s: the file is what the build makes from the package data, welded, fitted in the unit sphere', (name) => {
    const file = decodeModel(readFileSync(resolve(dir, `${name}.bin`)));
    const built = buildModel(raws[name]);
    expect(file.positions.length).toBe(built.mesh.positions.length);
    expect([...file.indices]).toEqual([...built.mesh.indices]);
    for (let i = 0; i < file.positions.length; i++) expect(Math.abs(file.positions[i]! - built.mesh.positions[i]!)).toBeLessThan(1e-6);
    const r = meshReport(file);
    let far = 0;
    for (let i = 0; i < file.positions.length; i += 3) far = Math.max(far, Math.hypot(file.positions[i]!, file.positions[i + 1]!, file.positions[i + 2]!));
    expect(far).toBeCloseTo(1, 5);
    for (let c = 0; c < 3; c++) expect(r.bbox.min[c]! + r.bbox.max[c]!).toBeCloseTo(0, 5);
    expect(r.degenerateTriangles).toBe(0);
    expect(r.nonManifoldEdges).toBe(0);
    expect(r.consistentWinding).toBe(true);
    expect(r.unusedVertices).toBe(0);
    // the raw vertex count less the merged ones
    expect(r.vertices).toBe(built.report.raw.vertices - built.report.merged - built.report.unused);
  });

  it('the teapot from patches is open (rims of lid, body, spout, handle) and welding closes its patch seams; the bunny is closed', () => {
    const t = buildModel(raws.teapot).report, b = buildModel(raws.bunny).report;
    expect(t.raw.boundaryEdges).toBeGreaterThan(t.result.boundaryEdges);
    expect(t.merged).toBeGreaterThan(0);
    expect(t.result.closed).toBe(false);
    expect(t.result.boundaryLoops).toBeGreaterThanOrEqual(4);
    expect(b.result.closed).toBe(true);
    expect(b.result.boundaryEdges).toBe(0);
    // Euler: a closed genus-0 surface has V − E + F = 2
    expect(b.result.vertices - b.result.edges + b.result.triangles).toBe(2);
  });
});
