import { describe, expect, it } from 'vitest';
import { icosphere, triangleCount } from '../../src/mesh/index.ts';
import { cube } from '../../src/mesh/shapes.ts';
import { multiply, normalMatrix, rotateX, rotateY } from '../../src/panels/mach/mat.ts';
import { planeGeometry, planeUAt, PLANE_FAR, PLANE_HALF, PLANE_NEAR } from '../../src/panels/mach/plane.ts';
import { analyseProfile, rowCrossings, rowPixel } from '../../src/panels/mach/profile.ts';
import { meshCamera } from '../../src/panels/mach/scene.ts';
import { assembleStage } from '../../src/shaderlib/assemble.ts';

describe('row crossings and profile analysis', () => {
  it('rowPixel: row 0 is the bottom pixel row, 1 the top, 0.5 the middle', () => {
    expect(rowPixel(0, 360)).toBe(359);
    expect(rowPixel(1, 360)).toBe(0);
    expect(rowPixel(0.5, 360)).toBe(180);
  });

  it('a cube seen face-on: the middle row crosses the front face at the silhouette and its diagonal', () => {
    const W = 360, H = 360;
    const cam = meshCamera(W, H, 0, 0);
    const r = rowCrossings(cube(), cam.mvp, W, H, 180);
    // half-side 1/√3 scaled by 0.9 of the half-width: x = 180 ± 180·0.9/√3
    const s = (180 * 0.9) / Math.sqrt(3);
    expect(r.edges.length).toBe(3);
    expect(r.edges[0]).toBeCloseTo(180 - s, 9);
    expect(r.edges[2]).toBeCloseTo(180 + s, 9);
    // the face's diagonal runs from (−,−) to (+,+), i.e. along y = x; the row's centre line is
    // 0.5 px below the view's centre, so it meets the diagonal 0.5 px left of centre
    expect(r.edges[1]).toBeCloseTo(179.5, 9);
    expect(r.spans.length).toBe(2); // only the two front triangles: the rest face away
  });

  it('analyseProfile: a piecewise-linear row has its jumps at the kinks only', () => {
    const v = Array.from({ length: 100 }, (_, i) => (i < 50 ? i * 0.5 : 25 + (i - 50) * 2));
    const a = analyseProfile(v, [[0, 100]]);
    expect(a.maxJump).toBeCloseTo(1.5, 12);
    expect(a.jump.findIndex((j) => Math.abs(j) > 1e-12)).toBe(50);
    expect(a.covered.every(Boolean)).toBe(true);
    // silhouette margin: a jump next to the end of the span does not count
    const b = analyseProfile(v, [[0, 52]]);
    expect(b.maxJump).toBe(0);
  });

  it('normalMatrix of a rotation is the rotation itself', () => {
    const m = multiply(rotateX(20), rotateY(-35));
    const n = normalMatrix(m);
    for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) expect(n[c * 3 + r]).toBeCloseTo(m[c * 4 + r]!, 14);
  });

  it('every front triangle of an icosphere is crossed at most once per edge pair', () => {
    const m = icosphere(2);
    const cam = meshCamera(360, 360, 10, 0);
    const r = rowCrossings(m, cam.mvp, 360, 360, 120);
    expect(r.spans.length).toBeLessThan(triangleCount(m) / 2);
    for (const [a, b] of r.spans) expect(b).toBeGreaterThan(a);
  });
});

describe('grazing plane', () => {
  it('is symmetric about x = 0 (u = ½) and its triangles mirror each other', () => {
    const g = planeGeometry();
    const pts = [];
    for (let i = 0; i < g.positions.length; i += 3) pts.push(`${g.positions[i]},${g.positions[i + 2]}`);
    const mirrored = [];
    for (let i = 0; i < g.positions.length; i += 3) mirrored.push(`${-g.positions[i]! || 0},${g.positions[i + 2]}`);
    expect(new Set(mirrored)).toEqual(new Set(pts));
    for (let i = 0; i < g.positions.length / 3; i++) expect(g.uvs[2 * i]).toBeCloseTo((g.positions[3 * i]! + PLANE_HALF) / (2 * PLANE_HALF), 15);
  });

  it('planeUAt: the centre column sees u = ½ and the rays meet the plane between near and far', () => {
    let hits = 0;
    for (let j = 0; j < 241; j++) {
      const u = planeUAt(180, j, 361, 241, 0);
      if (u !== null) {
        hits++;
        expect(u).toBeCloseTo(0.5, 12);
      }
    }
    expect(hits).toBeGreaterThan(50);
    expect(planeUAt(180, 0, 361, 241, 0)).toBeNull(); // above the horizon
    expect(PLANE_FAR).toBeGreaterThan(PLANE_NEAR);
  });
});

describe('shader assembly', () => {
  it('hoists an active #extension above the precision statements, keeping line origins', () => {
    const src: Record<string, string> = { 'programs/x.frag': '#if defined(USE_X)\n#extension GL_NV_shader_noperspective_interpolation : require\n#endif\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n' };
    const on = assembleStage({ name: 'x', entry: 'programs/x.frag', defines: { USE_X: 1 }, lookup: (n) => src[n] });
    const lines = on.source.split('\n');
    expect(lines[0]).toBe('#version 300 es');
    expect(lines[1]).toBe('#extension GL_NV_shader_noperspective_interpolation : require');
    expect(lines.indexOf('precision highp float;')).toBeGreaterThan(1);
    expect(on.origins[1]).toEqual({ file: 'programs/x.frag', line: 2 });
    expect(on.origins[lines.indexOf('out vec4 o;')]).toEqual({ file: 'programs/x.frag', line: 4 });
    const off = assembleStage({ name: 'x', entry: 'programs/x.frag', defines: {}, lookup: (n) => src[n] });
    expect(off.source).not.toContain('#extension');
  });
});
