import { describe, expect, it } from 'vitest';
import { identity, invert, lookAt, multiply, normalMatrix, orbit, orthographic, perspective, rotationX, rotationY, rotationZ, scaling, transform4, transformDir, transformNormal, transformPoint, translation } from '../../src/model/camera.ts';
import * as mach from '../../src/panels/mach/mat.ts';
import * as reflect from '../../src/panels/reflect/camera.ts';

/** Column-major 4×4 from rows as written on paper. */
const rows4 = (r: number[][]): number[] => [0, 1, 2, 3].flatMap((c) => [0, 1, 2, 3].map((i) => r[i]![c]!));
/** Column-major 3×3 from rows. */
const rows3 = (r: number[][]): number[] => [0, 1, 2].flatMap((c) => [0, 1, 2].map((i) => r[i]![c]!));
/** The affine 4×4 with upper 3×3 `r` (rows) and translation t. */
const affine = (r: number[][], t = [0, 0, 0]): number[] => rows4([[...r[0]!, t[0]!], [...r[1]!, t[1]!], [...r[2]!, t[2]!], [0, 0, 0, 1]]);

function close(a: readonly number[], b: readonly number[], digits = 14): void {
  expect(a.length).toBe(b.length);
  a.forEach((x, i) => expect(x, `element ${i}: ${a.join(', ')} vs ${b.join(', ')}`).toBeCloseTo(b[i]!, digits));
}

describe('camera: projections against their closed forms', () => {
  it('perspective(60°, 1.5, 0.5, 10): f = √3, A = (f+n)/(n−f) = −21/19, B = 2fn/(n−f) = −20/19', () => {
    const s3 = Math.sqrt(3);
    close(perspective(60, 1.5, 0.5, 10), rows4([[s3 / 1.5, 0, 0, 0], [0, s3, 0, 0], [0, 0, -21 / 19, -20 / 19], [0, 0, -1, 0]]));
  });

  it('perspective: the near plane goes to z = −1, the far plane to +1, the frustum top to y = +1', () => {
    const p = perspective(60, 1.5, 0.5, 10);
    const ndc = (v: number[]): number[] => {
      const c = transform4(p, v);
      return [c[0] / c[3], c[1] / c[3], c[2] / c[3]];
    };
    close(ndc([0, 0, -0.5]), [0, 0, -1]);
    close(ndc([0, 0, -10]), [0, 0, 1]);
    close(ndc([0, 4 * Math.tan(Math.PI / 6), -4]), [0, 1, ndc([0, 0, -4])[2]!]);
    close(ndc([1.5 * 4 * Math.tan(Math.PI / 6), 0, -4]), [1, 0, ndc([0, 0, -4])[2]!]);
  });

  it('orthographic(−2, 4, −1, 3, 1, 5) by hand', () => {
    close(orthographic(-2, 4, -1, 3, 1, 5), rows4([[1 / 3, 0, 0, -1 / 3], [0, 1 / 2, 0, -1 / 2], [0, 0, -1 / 2, -3 / 2], [0, 0, 0, 1]]));
  });
});

describe('camera: view matrices', () => {
  it('lookAt from +z is a translation; from +x it turns −x into the line of sight', () => {
    close(lookAt([0, 0, 5], [0, 0, 0]), translation(0, 0, -5));
    // z = (1,0,0), x = up × z = (0,0,−1), y = z × x = (0,1,0); rows x, y, z; t = −(x·e, y·e, z·e)
    close(lookAt([5, 0, 0], [0, 0, 0]), rows4([[0, 0, -1, 0], [0, 1, 0, 0], [1, 0, 0, -5], [0, 0, 0, 1]]));
    close(transformPoint(lookAt([5, 0, 0], [0, 0, 0]), [0, 0, 0]), [0, 0, -5]);
  });

  it('lookAt along the up hint: up becomes −z looking down (+z looking up), never a zero axis', () => {
    // f = (0,−1,0): up (0,0,−1); z = (0,1,0), x = (1,0,0), y = (0,0,−1)
    close(lookAt([0, 5, 0], [0, 0, 0]), rows4([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, -5], [0, 0, 0, 1]]));
    // f = (0,1,0): up (0,0,1); z = (0,−1,0), x = up × z = (1,0,0), y = z × x = (0,0,1)
    close(lookAt([0, -5, 0], [0, 0, 0]), rows4([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, -5], [0, 0, 0, 1]]));
    // within 2.6° of the hint too (cos 2° > 0.999)
    const m = lookAt([5 * Math.sin(Math.PI / 90), 5 * Math.cos(Math.PI / 90), 0], [0, 0, 0]);
    expect(Math.hypot(m[0]!, m[4]!, m[8]!)).toBeCloseTo(1, 14);
    expect(m[8]).toBeCloseTo(0, 14);
  });

  it('orbit: azimuth from +z toward +x, elevation toward +y', () => {
    close(orbit([1, 2, 3], 90, 0, 2), [3, 2, 3]);
    close(orbit([1, 2, 3], 0, 90, 2), [1, 4, 3]);
    close(orbit([0, 0, 0], 180, 30, 2), [0, 1, -Math.sqrt(3)]);
  });

  it('rotations turn counter-clockwise about their axis; translation and scaling by hand', () => {
    close(transformPoint(rotationZ(90), [1, 0, 0]), [0, 1, 0]);
    close(transformPoint(rotationX(90), [0, 1, 0]), [0, 0, 1]);
    close(transformPoint(rotationY(90), [0, 0, 1]), [1, 0, 0]);
    close(translation(1, 2, 3), affine([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [1, 2, 3]));
    close(scaling(2, 3, 4), affine([[2, 0, 0], [0, 3, 0], [0, 0, 4]]));
    close(transformDir(translation(1, 2, 3), [0, 1, 0]), [0, 1, 0]);
    // the rightmost applies first: scale, then translate
    close(transformPoint(multiply(translation(1, 0, 0), scaling(2, 2, 2)), [1, 1, 1]), [3, 2, 2]);
    close(multiply(invert(lookAt([3, -1, 4], [0, 1, 0]))!, lookAt([3, -1, 4], [0, 1, 0])), identity());
    expect(invert(scaling(1, 0, 1))).toBeNull();
  });

  it('keeps double precision (plain arrays, not gl-matrix’s default Float32Array)', () => {
    const t = multiply(translation(0.1, 0, 0), translation(0.2, 0, 0));
    expect(Array.isArray(t)).toBe(true);
    expect(t[12]).toBe(0.1 + 0.2); // 0.30000000000000004; float32 would give 0.30000001192…
    expect(perspective(36, 4 / 3, 0.1, 50)[0]).toBe(1 / Math.tan((36 * Math.PI) / 360) / (4 / 3));
  });
});

describe('camera: one normal-matrix rule', () => {
  it('is the inverse transpose of the upper 3×3 (a hand-worked cofactor expansion, det = 7)', () => {
    // M (rows) = [[2,0,1],[1,3,0],[0,1,1]]; cofactors C = [[3,−1,1],[1,2,−2],[−3,1,6]]; M⁻ᵀ = C / 7
    const m = affine([[2, 0, 1], [1, 3, 0], [0, 1, 1]], [5, -6, 7]);
    close(normalMatrix(m), rows3([[3, -1, 1], [1, 2, -2], [-3, 1, 6]]).map((x) => x / 7));
  });

  it('undoes a non-uniform scale and a shear; a rotation is its own; a mirror keeps its sign', () => {
    close(normalMatrix(affine([[2, 0, 0], [0, 4, 0], [0, 0, 8]], [1, 2, 3])), rows3([[1 / 2, 0, 0], [0, 1 / 4, 0], [0, 0, 1 / 8]]));
    // x' = x + 3y: M⁻ᵀ = [[1,0,0],[−3,1,0],[0,0,1]]
    close(normalMatrix(affine([[1, 3, 0], [0, 1, 0], [0, 0, 1]])), rows3([[1, 0, 0], [-3, 1, 0], [0, 0, 1]]));
    const r = multiply(rotationX(20), rotationY(-35));
    close(normalMatrix(r), [r[0]!, r[1]!, r[2]!, r[4]!, r[5]!, r[6]!, r[8]!, r[9]!, r[10]!]);
    // det < 0: M⁻ᵀ = diag(−1,1,1) (the cofactor matrix would be diag(1,−1,−1): normals turned inside)
    close(normalMatrix(scaling(-1, 1, 1)), rows3([[-1, 0, 0], [0, 1, 0], [0, 0, 1]]));
  });

  it('singular: the cofactor matrix, the normal of the flattened surface', () => {
    // scale z by 0: C = diag(0, 0, 1); every normal with n_z ≠ 0 goes to ±z
    close(normalMatrix(scaling(1, 1, 0)), rows3([[0, 0, 0], [0, 0, 0], [0, 0, 1]]));
    close(transformNormal(normalMatrix(scaling(1, 1, 0)), [0.6, 0, 0.8]), [0, 0, 1]);
    // rank 2, rows [[1,2,0],[2,4,0],[0,0,1]]: the image is the plane through (1,2,0) and z, normal ∝ (2,−1,0)
    const m = affine([[1, 2, 0], [2, 4, 0], [0, 0, 1]], [9, 9, 9]);
    close(normalMatrix(m), rows3([[4, -2, 0], [-2, 1, 0], [0, 0, 0]]));
    close(transformNormal(normalMatrix(m), [1, 0, 0]), [2 / Math.sqrt(5), -1 / Math.sqrt(5), 0]);
    // rank 1 (a line): no surface, no normal
    close(normalMatrix(scaling(1, 0, 0)), [0, 0, 0, 0, 0, 0, 0, 0, 0]);
  });

  it('singular is the limit of the regular case: scale z by ε → 0⁺ turns the same normals the same way', () => {
    const n = [0.6, 0, 0.8];
    const at0 = transformNormal(normalMatrix(scaling(1, 1, 0)), n);
    close(transformNormal(normalMatrix(scaling(1, 1, 1e-12)), n), at0, 11);
  });

  it('every panel’s normalMatrix is this one (they disagreed on a singular matrix)', () => {
    const singular = affine([[1, 2, 0], [2, 4, 0], [0, 0, 1]]);
    const regular = affine([[2, 0, 1], [1, 3, 0], [0, 1, 1]]);
    // (#/lights ray-casts its sphere and has no normal matrix)
    for (const f of [mach.normalMatrix, reflect.normalMatrix]) {
      expect(f(singular)).toEqual(normalMatrix(singular));
      expect(f(regular)).toEqual(normalMatrix(regular));
    }
  });
});
