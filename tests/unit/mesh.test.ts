import { describe, expect, it } from 'vitest';
import { facetNormals as fN, icosphere as ico, triangleCount as tc, uvSphere as uvs, vertexCount as vc, withAveragedNormals as avg, type MeshData as MD } from '../../src/mesh/mesh.ts';
import { cube, cylinder, facetNormals, flatMesh, icosphere, normalLines, triangleCount, uvSphere, vertexCount, withAveragedNormals, withCreaseNormals, wireframe, type MeshData, type NormalWeighting } from '../../src/mesh/index.ts';

/** Largest angle (radians) between a vertex normal and the sphere's analytic normal (the position). */
function maxAngleError(m: MeshData): number {
  let e = 0;
  for (let i = 0; i < m.positions.length; i += 3) {
    const l = Math.hypot(m.positions[i]!, m.positions[i + 1]!, m.positions[i + 2]!);
    const d = (m.positions[i]! * m.normals[i]! + m.positions[i + 1]! * m.normals[i + 1]! + m.positions[i + 2]! * m.normals[i + 2]!) / l;
    e = Math.max(e, Math.acos(Math.min(1, d)));
  }
  return e;
}

/** Largest angle an edge subtends at the centre of the unit sphere: the mesh size h. */
function maxEdgeAngle(m: MeshData): number {
  let h = 0;
  const p = m.positions;
  for (let t = 0; t < m.indices.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = m.indices[t + k]!, b = m.indices[t + ((k + 1) % 3)]!;
      h = Math.max(h, Math.acos(Math.min(1, p[3 * a]! * p[3 * b]! + p[3 * a + 1]! * p[3 * b + 1]! + p[3 * a + 2]! * p[3 * b + 2]!)));
    }
  }
  return h;
}

function isUnit(v: Float64Array): boolean {
  for (let i = 0; i < v.length; i += 3) if (Math.abs(Math.hypot(v[i]!, v[i + 1]!, v[i + 2]!) - 1) > 1e-12) return false;
  return true;
}

describe('cube and cylinder', () => {
  it('cube: 12 triangles, 24 vertices, outward counter-clockwise facets equal to the analytic normals, corners on the unit sphere', () => {
    const c = cube();
    expect(triangleCount(c)).toBe(12);
    expect(vertexCount(c)).toBe(24);
    const fn = facetNormals(c);
    for (let t = 0; t < 12; t++) {
      const i = c.indices[3 * t]!;
      // outward: the facet normal points away from the centre and equals the face's analytic normal
      for (let k = 0; k < 3; k++) expect(fn[3 * t + k]).toBeCloseTo(c.normals[3 * i + k]!, 14);
      expect(fn[3 * t]! * c.positions[3 * i]! + fn[3 * t + 1]! * c.positions[3 * i + 1]! + fn[3 * t + 2]! * c.positions[3 * i + 2]!).toBeGreaterThan(0);
    }
    for (let i = 0; i < c.positions.length; i += 3) expect(Math.hypot(c.positions[i]!, c.positions[i + 1]!, c.positions[i + 2]!)).toBeCloseTo(1, 14);
  });

  it('cylinder: 2·slices·stacks + 2·slices triangles, outward facets, seam repeated exactly', () => {
    for (const [sl, st] of [[3, 1], [12, 1], [16, 4]] as const) {
      const m = cylinder(sl, st);
      expect(triangleCount(m)).toBe(2 * sl * st + 2 * sl);
      expect(vertexCount(m)).toBe((sl + 1) * (st + 1) + 2 * (sl + 1));
      const fn = facetNormals(m);
      for (let t = 0; t < triangleCount(m); t++) {
        const a = m.indices[3 * t]!, b = m.indices[3 * t + 1]!, c = m.indices[3 * t + 2]!;
        const cx = m.positions[3 * a]! + m.positions[3 * b]! + m.positions[3 * c]!;
        const cy = m.positions[3 * a + 1]! + m.positions[3 * b + 1]! + m.positions[3 * c + 1]!;
        const cz = m.positions[3 * a + 2]! + m.positions[3 * b + 2]! + m.positions[3 * c + 2]!;
        expect(fn[3 * t]! * cx + fn[3 * t + 1]! * cy + fn[3 * t + 2]! * cz, `triangle ${t} faces outward`).toBeGreaterThan(0);
      }
      // column sl of the side is column 0, bit for bit
      for (let k = 0; k < 3; k++) expect(m.positions[3 * sl + k]).toBe(m.positions[k]);
    }
  });

  it('the UV sphere seam repeats its first column bit for bit, so averaging hides it', () => {
    const m = uvSphere(12, 6);
    for (let j = 0; j <= 6; j++) for (let k = 0; k < 3; k++) expect(m.positions[3 * (j * 13 + 12) + k]).toBe(m.positions[3 * (j * 13) + k]);
    const a = withAveragedNormals(m, 'uniform');
    for (let j = 1; j < 6; j++) for (let k = 0; k < 3; k++) expect(a.normals[3 * (j * 13 + 12) + k]).toBe(a.normals[3 * (j * 13) + k]);
  });
});

describe('vertex normals averaged from facets (slides 87–88)', () => {
  it('crease 180° equals withAveragedNormals for every weighting', () => {
    const m = uvSphere(10, 5);
    for (const [w, base] of [['uniform', 'uniform'], ['area', 'area'], ['angle', 'angle']] as const) {
      const a = withCreaseNormals(m, w, 180);
      const b = withAveragedNormals(m, base);
      // same triangles: compare the normal at each triangle corner
      for (let c = 0; c < m.indices.length; c++) {
        for (let k = 0; k < 3; k++) expect(a.normals[3 * a.indices[c]! + k]).toBeCloseTo(b.normals[3 * b.indices[c]! + k]!, 12);
      }
      expect(isUnit(a.normals)).toBe(true);
    }
  });

  it('a cube with crease 30° keeps its face normals; with 180° each corner gets the diagonal (1,1,1)/√3', () => {
    const c = cube();
    for (const w of ['uniform', 'area', 'angle'] as NormalWeighting[]) {
      const hard = withCreaseNormals(c, w, 30);
      expect(vertexCount(hard)).toBe(24);
      const fn = facetNormals(c);
      for (let cn = 0; cn < c.indices.length; cn++) {
        const t = Math.floor(cn / 3);
        for (let k = 0; k < 3; k++) expect(hard.normals[3 * hard.indices[cn]! + k]).toBeCloseTo(fn[3 * t + k]!, 14);
      }
    }
    // uniform weighting counts the two triangles of some faces at a corner and one of others;
    // angle weighting gives each face 90° at a corner, so the corner normal is the diagonal
    const soft = withCreaseNormals(c, 'angle', 180);
    for (let i = 0; i < vertexCount(soft); i++) {
      for (let k = 0; k < 3; k++) expect(soft.normals[3 * i + k]).toBeCloseTo(soft.positions[3 * i + k]!, 14);
    }
  });

  it('a fold whose two sides differ only in z keeps a vertex per side on the fold below the crease angle', () => {
    // two triangles on the edge (0,0,0)–(0,1,0), mirror images in z = 0: facet normals (1,0,∓1)/√2
    const fold: MeshData = {
      positions: new Float64Array([0, 0, 0, 0, 1, 0, 1, 0.5, 1, 1, 0.5, -1]),
      normals: new Float64Array(12),
      indices: new Uint32Array([0, 1, 2, 1, 0, 3]),
    };
    const hard = withCreaseNormals(fold, 'area', 30); // the sides meet at 90°: a crease
    expect(vertexCount(hard)).toBe(6);
    const r = Math.SQRT1_2;
    const want = [[r, 0, -r], [r, 0, r]];
    for (let cn = 0; cn < 6; cn++) for (let k = 0; k < 3; k++) expect(hard.normals[3 * hard.indices[cn]! + k], `corner ${cn}`).toBeCloseTo(want[Math.floor(cn / 3)]![k]!, 14);
    const soft = withCreaseNormals(fold, 'area', 180); // smooth: the fold's vertices share (1,0,0)
    expect(vertexCount(soft)).toBe(4);
    for (const cn of [0, 1]) expect([...soft.normals.subarray(3 * soft.indices[cn]!, 3 * soft.indices[cn]! + 3)].map((x) => Math.round(x * 1e12) / 1e12)).toEqual([1, 0, 0]);
  });

  it('welds corners at exactly the same place, 0 and −0 alike, and nothing nearer than that', () => {
    // the fold above with its right side's copy of the fold edge stored apart: (−0, 0, −0) and (0, 1, 0)
    // are the same places as (0, 0, 0) and (0, 1, 0); the edge's other copy sits 1e-12 away (not the same)
    const split = (dz: number): MeshData => ({
      positions: new Float64Array([0, 0, 0, 0, 1, 0, 1, 0.5, 1, -0, 0, -0, 0, 1 + dz, 0, 1, 0.5, -1]),
      normals: new Float64Array(18),
      indices: new Uint32Array([0, 1, 2, 4, 3, 5]),
    });
    const soft = withCreaseNormals(split(0), 'area', 180);
    for (const cn of [0, 1, 3, 4]) expect([...soft.normals.subarray(3 * soft.indices[cn]!, 3 * soft.indices[cn]! + 3)].map((x) => Math.round(x * 1e12) / 1e12), `corner ${cn}`).toEqual([1, 0, 0]);
    const apart = withCreaseNormals(split(1e-12), 'area', 180);
    // (0, 1, 0) and (0, 1 + 1e-12, 0) are two places: each keeps its own side's facet normal
    const r = Math.SQRT1_2;
    expect([...apart.normals.subarray(3 * apart.indices[1]!, 3 * apart.indices[1]! + 3)].map((x) => Math.round(x * 1e9) / 1e9)).toEqual([r, 0, -r].map((x) => Math.round(x * 1e9) / 1e9));
    // and a thousand vertices in a row: each place its own group, every copy found (no slot lost)
    const n = 1000, pos = new Float64Array(6 * n * 3), idx: number[] = [];
    for (let i = 0; i < n; i++) {
      // two triangles per i, each with its own copies of the shared edge (i, 0, 0)–(i, 1, 0)
      pos.set([i, 0, 0, i, 1, 0, i + 0.5, 0.5, 1, i, 0, 0, i, 1, 0, i + 0.5, 0.5, -1], 18 * i);
      idx.push(6 * i, 6 * i + 1, 6 * i + 2, 6 * i + 4, 6 * i + 3, 6 * i + 5);
    }
    const row = withCreaseNormals({ positions: pos, normals: new Float64Array(pos.length), indices: new Uint32Array(idx) }, 'area', 180);
    for (let i = 0; i < n; i++) for (const cn of [0, 1, 3, 4]) expect(Math.round(row.normals[3 * row.indices[6 * i + cn]!]! * 1e12) / 1e12, `${i}:${cn}`).toBe(1);
  });

  it('the crease-independent part kept per mesh and weighting gives what a fresh mesh gives, at every crease', () => {
    const m = uvSphere(9, 6);
    for (const w of ['area', 'uniform', 'angle'] as NormalWeighting[]) {
      for (const crease of [10, 60, 180, 0, 60]) {
        const fresh = structuredClone(m); // a new object: nothing kept for it yet
        expect(withCreaseNormals(m, w, crease)).toEqual(withCreaseNormals(fresh, w, crease));
      }
    }
  });

  it('a cylinder with crease 30° keeps flat caps and smooth sides; at 12 slices 30° neighbours still blend', () => {
    const m = cylinder(12, 1);
    const n = withCreaseNormals(m, 'angle', 45);
    for (let i = 0; i < vertexCount(n); i++) {
      const y = n.positions[3 * i + 1]!, ny = n.normals[3 * i + 1]!;
      const r = Math.hypot(n.positions[3 * i]!, n.positions[3 * i + 2]!);
      if (r < 1e-9) expect(Math.abs(ny)).toBe(1); // cap centre
      // a rim vertex is either a cap vertex (±y) or a side vertex (radial: the 30° neighbours average to it)
      if (r > 1e-9) {
        const radial = Math.abs((n.normals[3 * i]! * n.positions[3 * i]! + n.normals[3 * i + 2]! * n.positions[3 * i + 2]!) / r - 1) < 1e-12;
        const cap = Math.abs(Math.abs(ny) - 1) < 1e-12 && Math.sign(ny) === Math.sign(y);
        expect(radial || cap).toBe(true);
      }
    }
    // crease below the 30° between side facets: the side goes flat too, more vertices
    const flat = withCreaseNormals(m, 'angle', 20);
    expect(vertexCount(flat)).toBeGreaterThan(vertexCount(n));
  });

  it('a sphere\'s averaged normals approach the analytic ones as the mesh refines, at the rate the geometry predicts', () => {
    // Each facet normal is within about h (the edge's angle at the centre) of the true normal at
    // its corners, so the average is too: error ≤ h. Where the ring of facets is not symmetric
    // (an icosphere's subdivided neighbourhoods, a UV sphere's rows of unequal triangles) the
    // first-order tilts do not cancel: the error falls like h, halving when h halves.
    for (const w of ['uniform', 'area', 'angle'] as NormalWeighting[]) {
      const errs = [3, 4, 5].map((l) => {
        const m = icosphere(l);
        const e = maxAngleError(withCreaseNormals(m, w, 180));
        expect(e, `icosphere ${l} ${w}: error within the mesh size`).toBeLessThan(maxEdgeAngle(m));
        return e;
      });
      for (let i = 1; i < errs.length; i++) {
        const order = Math.log2(errs[i - 1]! / errs[i]!);
        expect(order, `icosphere ${w} level ${i + 2}→${i + 3}`).toBeGreaterThan(0.85);
        expect(order).toBeLessThan(1.15);
      }
    }
    // The icosahedron's own vertices are fully symmetric: averaging is exact.
    expect(maxAngleError(withCreaseNormals(icosphere(0), 'uniform', 180))).toBeLessThan(1e-7);
    // A UV sphere with angle weighting: each vertex's fan is point-symmetric in angle, the
    // first-order tilts cancel and the error falls like h²: a quarter when h halves.
    const uv = [16, 32, 64, 128].map((s) => maxAngleError(withCreaseNormals(uvSphere(s, s / 2), 'angle', 180)));
    for (let i = 2; i < uv.length; i++) {
      const order = Math.log2(uv[i - 1]! / uv[i]!);
      expect(order, `UV sphere angle-weighted ${i}`).toBeGreaterThan(1.85);
      expect(order).toBeLessThan(2.15);
    }
  }, 30_000); // meshes up to 256×128: seconds on a loaded 2-core machine
});

describe('flat mesh, wireframe and normal lines', () => {
  it('flatMesh gives every corner its facet normal, triangle t at vertices 3t..3t+2', () => {
    const m = uvSphere(8, 4);
    const f = flatMesh(m);
    const fn = facetNormals(m);
    expect(triangleCount(f)).toBe(triangleCount(m));
    expect(vertexCount(f)).toBe(3 * triangleCount(m));
    for (let c = 0; c < f.indices.length; c++) {
      expect(f.indices[c]).toBe(c);
      for (let k = 0; k < 3; k++) {
        expect(f.normals[3 * c + k]).toBe(fn[3 * Math.floor(c / 3) + k]);
        expect(f.positions[3 * c + k]).toBe(m.positions[3 * m.indices[c]! + k]);
      }
    }
  });

  it('wireframe lists each edge once: E = V + F − 2 on a closed sphere (Euler)', () => {
    for (const l of [0, 1, 2]) {
      const m = icosphere(l);
      expect(wireframe(m).length / 6).toBe(vertexCount(m) + triangleCount(m) - 2);
    }
    // a cube of 12 triangles: 12 face edges + 6 diagonals, split corners welded
    expect(wireframe(cube()).length / 6).toBe(18);
  });

  it('normal lines start on the surface and have the requested length', () => {
    const m = withCreaseNormals(cube(), 'uniform', 30);
    for (const which of ['face', 'vertex'] as const) {
      const s = normalLines(m, which, 0.2);
      expect(s.length / 6).toBe(which === 'face' ? 12 : vertexCount(m));
      for (let i = 0; i < s.length; i += 6) expect(Math.hypot(s[i + 3]! - s[i]!, s[i + 4]! - s[i + 1]!, s[i + 5]! - s[i + 2]!)).toBeCloseTo(0.2, 12);
    }
  });
});

function maxAngleToAnalyticLead(m: MD): number {
  let worst = 0;
  for (let i = 0; i < vc(m); i++) {
    const p = [m.positions[3 * i]!, m.positions[3 * i + 1]!, m.positions[3 * i + 2]!];
    const n = [m.normals[3 * i]!, m.normals[3 * i + 1]!, m.normals[3 * i + 2]!];
    const c = (p[0]! * n[0]! + p[1]! * n[1]! + p[2]! * n[2]!) / Math.hypot(...p);
    worst = Math.max(worst, Math.acos(Math.min(1, c)));
  }
  return worst;
}

describe('spheres (counts, orientation, symmetry)', () => {
  it('UV sphere: counts, unit radius, outward counter-clockwise facets', () => {
    const m = uvs(12, 6);
    expect(tc(m)).toBe(12 * 6 * 2 - 2 * 12);
    expect(vc(m)).toBe(13 * 7);
    for (let i = 0; i < vc(m); i++) expect(Math.hypot(m.positions[3 * i]!, m.positions[3 * i + 1]!, m.positions[3 * i + 2]!)).toBeCloseTo(1, 14);
    const fn = fN(m);
    for (let f = 0; f < tc(m); f++) {
      const a = m.indices[3 * f]!;
      // facet normal points away from the centre
      const d = fn[3 * f]! * m.positions[3 * a]! + fn[3 * f + 1]! * m.positions[3 * a + 1]! + fn[3 * f + 2]! * m.positions[3 * a + 2]!;
      expect(d).toBeGreaterThan(0);
    }
  });
  it('icosphere: 20·4^level triangles, outward facets', () => {
    for (const level of [0, 1, 2, 3]) {
      const m = ico(level);
      expect(tc(m)).toBe(20 * 4 ** level);
      expect(vc(m)).toBe(10 * 4 ** level + 2);
      const fn = fN(m);
      for (let f = 0; f < tc(m); f++) {
        const a = m.indices[3 * f]!;
        expect(fn[3 * f]! * m.positions[3 * a]! + fn[3 * f + 1]! * m.positions[3 * a + 1]! + fn[3 * f + 2]! * m.positions[3 * a + 2]!).toBeGreaterThan(0);
      }
    }
  });
  it('averaged vertex normals are exact by symmetry on the icosahedron and its first split', () => {
    for (const w of ['uniform', 'area', 'angle'] as const) for (const l of [0, 1]) expect(maxAngleToAnalyticLead(avg(ico(l), w)), w).toBeLessThan(1e-7);
  });
  it('averaged vertex normals approach the analytic ones at first order in the edge length', () => {
    // each level halves the edge length h; irregular valence makes the worst error O(h)
    for (const w of ['uniform', 'area', 'angle'] as const) {
      const errs = [3, 4, 5].map((l) => maxAngleToAnalyticLead(avg(ico(l), w)));
      for (let i = 1; i < errs.length; i++) {
        const ratio = errs[i]! / errs[i - 1]!;
        expect(ratio, w).toBeGreaterThan(0.45);
        expect(ratio, w).toBeLessThan(0.55);
      }
      expect(errs[2]!, w).toBeLessThan(0.003);
    }
  });
  it('averaged normals of a UV sphere do not show the seam', () => {
    const m = avg(uvs(16, 8));
    // vertex 0 and vertex 16 of each row sit at the same place (the seam): same normal
    for (let j = 1; j < 8; j++) {
      const a = j * 17, b = j * 17 + 16;
      for (let c = 0; c < 3; c++) expect(m.normals[3 * a + c]).toBeCloseTo(m.normals[3 * b + c]!, 14);
    }
    expect(maxAngleToAnalyticLead(m)).toBeLessThan(0.05);
  });
});
