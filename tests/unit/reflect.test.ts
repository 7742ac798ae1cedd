import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { angleBetweenDeg, mirrorDirection, reflectGlsl, reflectVector } from '../../src/model/reflect.ts';
import { validateSchema } from '../../src/params/schema.ts';
import { dot, length, type Vec3 } from '../../src/model/vec.ts';
import { cameraPosition, CAMERA, normalMatrix, project, trs, viewProjection, alignY } from '../../src/panels/reflect/camera.ts';
import { applyStep, fitFor, H, W } from '../../src/panels/reflect/diagram.ts';
import { shaft } from '../../src/panels/reflect/geometry.ts';
import { checks, derive, GLSL_LINE, lightOf, normalOf, shaderLine, VIEWER, type ReflectState, type Step } from '../../src/panels/reflect/model.ts';
import { schema } from '../../src/panels/reflect/schema.ts';

const D = Math.PI / 180;

/** The whole parameter range: θ −89..89, τ −45..45, |N| 0.1..3 (ends included). */
function* grid(): Generator<ReflectState> {
  for (let theta = -89; theta <= 89; theta += 89 / 8) {
    for (let ntilt = -45; ntilt <= 45; ntilt += 15) {
      for (const nlen of [0.1, 0.25, 0.5, 0.70710678, 0.9, 1, 1.1, 1.5, 2, 2.5, 3]) yield { theta, ntilt, nlen, step: 4, n: 20, gamma: false };
    }
  }
}

/** A GLSL-convention reflect written from the GLSL ES 3.00 spec (§8.5): I − 2·dot(N, I)·N. */
function glslReflect(i: Vec3, n: Vec3): Vec3 {
  const k = 2 * (n[0] * i[0] + n[1] * i[1] + n[2] * i[2]);
  return [i[0] - k * n[0], i[1] - k * n[1], i[2] - k * n[2]];
}

describe('reflection vector R = 2N(N·L) − L', () => {
  it('matches the closed form for unit and non-unit N over the whole parameter range', () => {
    let count = 0;
    for (const s of grid()) {
      const t = s.ntilt * D, a = (s.ntilt + s.theta) * D, c = Math.cos(s.theta * D), k = s.nlen * s.nlen;
      // N = |N|(−sin τ, cos τ), L = (−sin(τ+θ), cos(τ+θ)), N·L = |N| cos θ
      const want: Vec3 = [-2 * k * c * Math.sin(t) + Math.sin(a), 2 * k * c * Math.cos(t) - Math.cos(a), 0];
      const d = derive(s);
      const tol = 4e-16 * (2 * k + 1) * 4;
      expect(Math.abs(d.R[0] - want[0]), `${JSON.stringify(s)}`).toBeLessThanOrEqual(tol);
      expect(Math.abs(d.R[1] - want[1])).toBeLessThanOrEqual(tol);
      expect(d.R[2]).toBe(0);
      expect(d.ndotl).toBeCloseTo(s.nlen * c, 14);
      // in N's frame R = (sin θ, (2k − 1) cos θ), so |R|² = sin²θ + (2k − 1)²cos²θ = 1 + 4k(k − 1)cos²θ
      const sn = Math.sin(s.theta * D);
      expect(Math.abs(d.rlen - Math.hypot(sn, (2 * k - 1) * c))).toBeLessThanOrEqual(tol);
      expect(d.P[0]).toBeCloseTo(-k * c * Math.sin(t), 13);
      expect(d.P[1]).toBeCloseTo(k * c * Math.cos(t), 13);
      count++;
    }
    expect(count).toBeGreaterThan(500);
  });

  it('is the mirror direction at angle τ − θ for unit N', () => {
    for (const s of grid()) {
      if (s.nlen !== 1) continue;
      const d = derive(s);
      const m = (s.ntilt - s.theta) * D;
      expect(d.R[0]).toBeCloseTo(-Math.sin(m), 14);
      expect(d.R[1]).toBeCloseTo(Math.cos(m), 14);
      expect(Math.abs(d.rlen - 1)).toBeLessThanOrEqual(1e-15);
    }
  });

  it('angle in = angle out to 1e-12 for unit N, and both equal |θ|', () => {
    let worstOut = 0, worstTheta = 0, failedChecks = 0, count = 0;
    for (let theta = -89; theta <= 89; theta += 0.25) {
      for (let ntilt = -45; ntilt <= 45; ntilt += 2.5) {
        const d = derive({ theta, ntilt, nlen: 1, step: 4, n: 20, gamma: false });
        worstOut = Math.max(worstOut, Math.abs(d.angleIn - d.angleOut));
        worstTheta = Math.max(worstTheta, Math.abs(d.angleIn - Math.abs(theta)));
        const c = checks(d);
        if (!(c.angles && c.plane && c.length)) failedChecks++;
        count++;
      }
    }
    expect(count).toBe(713 * 37);
    expect(worstOut).toBeLessThanOrEqual(1e-12);
    expect(worstTheta).toBeLessThanOrEqual(1e-12);
    expect(failedChecks).toBe(0);
  });

  it('with |N| ≠ 1 the formula gives a wrong R: wrong length and direction, and the checks say so', () => {
    for (const s of grid()) {
      // θ = 0 is the one case where the direction survives (R = (2k − 1)N̂, still the wrong length)
      if (s.nlen === 1 || Math.abs(s.theta) < 1) continue;
      const d = derive(s);
      expect(Math.abs(d.rlen - 1), JSON.stringify(s)).toBeGreaterThan(1e-6);
      expect(d.rError).toBeGreaterThan(1e-6);
      const c = checks(d);
      expect(c.length).toBe(false);
      expect(c.angles).toBe(false);
      expect(c.plane).toBe(true); // R = 2(N·L)N − L is still a combination of N and L
      // the true mirror direction is unit length and keeps the angle
      expect(length(d.mirror)).toBeCloseTo(1, 14);
      expect(angleBetweenDeg(d.N, d.mirror)).toBeCloseTo(Math.abs(s.theta), 10);
    }
  });

  it('N·L = cos θ only for unit N: step 1 (N cos θ) and step 2 (N(N·L)) agree exactly when |N| = 1', () => {
    for (const s of grid()) {
      const d = derive(s);
      if (s.nlen === 1) {
        expect(d.pCos[0]).toBeCloseTo(d.P[0], 14);
        expect(d.pCos[1]).toBeCloseTo(d.P[1], 14);
        expect(d.trueP[0]).toBeCloseTo(d.P[0], 14);
      } else {
        // P = |N|² × the projection N̂(N̂·L)
        expect(d.P[0]).toBeCloseTo(s.nlen * s.nlen * d.trueP[0], 12);
        expect(d.P[1]).toBeCloseTo(s.nlen * s.nlen * d.trueP[1], 12);
      }
    }
  });

  it('GLSL’s reflect(−L, N) equals R for unit N (and the model’s reflectGlsl agrees with the spec)', () => {
    for (const s of grid()) {
      const L = lightOf(s), N = normalOf(s);
      const g = glslReflect([-L[0], -L[1], -L[2]], N);
      expect(reflectGlsl([-L[0], -L[1], -L[2]], N)).toEqual(g);
      if (s.nlen !== 1) continue;
      const R = reflectVector(L, N);
      expect(Math.abs(g[0] - R[0])).toBeLessThanOrEqual(1e-15);
      expect(Math.abs(g[1] - R[1])).toBeLessThanOrEqual(1e-15);
      // the slip: reflect(L, N) is −R, pointing into the surface
      const wrong = glslReflect(L, N);
      expect(wrong[0]).toBeCloseTo(-R[0], 15);
      expect(wrong[1]).toBeCloseTo(-R[1], 15);
      expect(dot(wrong, N)).toBeLessThan(0);
    }
  });

  it('mirrorDirection normalises N; angleBetweenDeg is exact at 0° and 180°', () => {
    const L: Vec3 = [-Math.sin(0.3), Math.cos(0.3), 0];
    expect(mirrorDirection(L, [0, 5, 0])).toEqual(reflectVector(L, [0, 1, 0]));
    expect(mirrorDirection(L, [0, 0, 0])).toEqual([0, 0, 0]);
    expect(angleBetweenDeg([1, 0, 0], [2, 0, 0])).toBe(0);
    expect(angleBetweenDeg([1, 0, 0], [-2, 0, 0])).toBe(180);
    expect(angleBetweenDeg([1, 0, 0], [0, 0, 0])).toBe(0);
    expect(angleBetweenDeg([1, 0, 0], [1, 1e-9, 0])).toBeCloseTo(1e-9 / D, 20);
  });

  it('the viewer, v·r and (v·r)^n', () => {
    expect(length(VIEWER)).toBeCloseTo(1, 15);
    // R points at the viewer (−25°) when τ − θ = −25°: the lobe is 1 for any n
    const d = derive({ theta: 40, ntilt: 15, nlen: 1, step: 4, n: 1000, gamma: false });
    expect(d.vdotr).toBeCloseTo(1, 14);
    expect(d.spec).toBeGreaterThan(0.999);
    const e = derive({ theta: 40, ntilt: 0, nlen: 1, step: 4, n: 20, gamma: false });
    expect(e.spec).toBeCloseTo(Math.pow(Math.cos(15 * D), 20), 12);
  });
});

describe('the reflect panel’s pieces', () => {
  it('has a valid schema with the issue’s parameters', () => {
    expect(validateSchema(schema)).toEqual([]);
    expect(schema.map((p) => p.name)).toEqual(['theta', 'ntilt', 'nlen', 'step', 'n']);
    const byName = Object.fromEntries(schema.map((p) => [p.name, p]));
    expect(byName.theta).toMatchObject({ min: -89, max: 89, default: 40 });
    expect(byName.ntilt).toMatchObject({ min: -45, max: 45, default: 0 });
    expect(byName.nlen).toMatchObject({ min: 0.1, max: 3, default: 1 });
    expect(byName.step).toMatchObject({ type: 'integer', min: 1, max: 4, default: 4 });
  });

  it('steps clamp to 1..4', () => {
    expect(applyStep(4, { by: 1 })).toBe(4);
    expect(applyStep(1, { by: -1 })).toBe(1);
    expect(applyStep(2, { by: 1 })).toBe(3);
    expect(applyStep(3, { to: 1 })).toBe(1);
    expect([1, 2, 3, 4].map((s) => applyStep(s as Step, { by: -1 }))).toEqual([1, 1, 2, 3]);
  });

  it('fits every drawn point of the construction inside the diagram, for the whole range', () => {
    const outside: string[] = [];
    for (const s of grid()) {
      const f = fitFor(s.ntilt, s.nlen);
      const d = derive(s);
      for (const v of [d.N, d.L, d.P, d.pCos, d.twoP, d.R, d.mirror, d.trueP]) {
        const x = f.ox + f.u * v[0], y = f.oy - f.u * v[1];
        if (!(x >= 30 && x <= W - 30 && y >= 30 && y <= H - 30)) outside.push(`${JSON.stringify(s)}: ${x}, ${y}`);
      }
      // and the scale depends on τ and |N| only: dragging L never rescales
      expect(fitFor(s.ntilt, s.nlen)).toEqual(f);
    }
    expect(outside).toEqual([]);
    expect(fitFor(0, 1).u).toBeGreaterThan(100);
  });

  it('shows the shader’s own line of code', () => {
    const src = readFileSync(resolve(import.meta.dirname, '../../shaders/programs/reflect.frag'), 'utf8');
    expect(shaderLine(src)).toBe(GLSL_LINE);
    expect(GLSL_LINE).toContain('reflect(-L, N)');
  });

  it('camera: the target projects to the centre; normal matrices undo scale', () => {
    const vp = viewProjection(1);
    const c = project(vp, CAMERA.target, 320, 320)!;
    expect(c[0]).toBeCloseTo(160, 9);
    expect(c[1]).toBeCloseTo(160, 9);
    expect(project(vp, cameraPosition().map((x, i) => 2 * x - CAMERA.target[i]!) as unknown as Vec3, 320, 320)).toBeNull();
    const m = trs([1, 2, 3], 30, [2, 4, 8]);
    const nm = normalMatrix(m);
    // (M⁻¹)ᵀ · n stays perpendicular to M · t for a tangent t of the unit square's plane
    const t: Vec3 = [1, 0, 0], n: Vec3 = [0, 1, 0];
    const mt = [m[0]! * t[0] + m[4]! * t[1] + m[8]! * t[2], m[1]! * t[0] + m[5]! * t[1] + m[9]! * t[2], m[2]! * t[0] + m[6]! * t[1] + m[10]! * t[2]];
    const mn = [nm[0]! * n[0] + nm[3]! * n[1] + nm[6]! * n[2], nm[1]! * n[0] + nm[4]! * n[1] + nm[7]! * n[2], nm[2]! * n[0] + nm[5]! * n[1] + nm[8]! * n[2]];
    expect(mt[0]! * mn[0]! + mt[1]! * mn[1]! + mt[2]! * mn[2]!).toBeCloseTo(0, 14);
    const a = alignY([0.6, 0.8, 0], [0, 0, 0], [1, 1, 1]);
    expect([a[4], a[5], a[6]]).toEqual([0.6, 0.8, 0]);
  });

  it('arrow meshes have unit normals', () => {
    for (const m of [shaft(12), shaft(12, true)]) {
      for (let i = 0; i < m.normals.length; i += 3) expect(Math.hypot(m.normals[i]!, m.normals[i + 1]!, m.normals[i + 2]!)).toBeCloseTo(1, 14);
      expect(Math.max(...m.indices)).toBeLessThan(m.positions.length / 3);
    }
  });
});
