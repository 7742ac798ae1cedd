import { cross, normalize, sub, type Vec3 } from '../../model/vec.ts';

/** 4×4 matrices, column-major as GL takes them, in double precision. */
export type Mat4 = readonly number[];

export function multiply(a: Mat4, b: Mat4): Mat4 {
  const o = new Array<number>(16).fill(0);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
    let s = 0;
    for (let k = 0; k < 4; k++) s += a[k * 4 + r]! * b[c * 4 + k]!;
    o[c * 4 + r] = s;
  }
  return o;
}

export function perspective(fovyDeg: number, aspect: number, near: number, far: number): Mat4 {
  const f = 1 / Math.tan((fovyDeg * Math.PI) / 360);
  return [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, (2 * far * near) / (near - far), 0];
}

export function lookAt(eye: Vec3, target: Vec3, up: Vec3): Mat4 {
  const z = normalize(sub(eye, target));
  const x = normalize(cross(up, z));
  const y = cross(z, x);
  const d = (a: Vec3): number => a[0] * eye[0] + a[1] * eye[1] + a[2] * eye[2];
  return [x[0], y[0], z[0], 0, x[1], y[1], z[1], 0, x[2], y[2], z[2], 0, -d(x), -d(y), -d(z), 1];
}

/** Translate, then rotate by `angle` about +z, then scale by s (applied to points first). */
export function trs(t: Vec3, angleDeg: number, s: Vec3): Mat4 {
  const a = (angleDeg * Math.PI) / 180, c = Math.cos(a), si = Math.sin(a);
  return [c * s[0], si * s[0], 0, 0, -si * s[1], c * s[1], 0, 0, 0, 0, s[2], 0, t[0], t[1], t[2], 1];
}

/** The rotation taking +y to the unit vector d (in the plane z = 0 or not), as a matrix. */
export function alignY(d: Vec3, t: Vec3, s: Vec3): Mat4 {
  const y = normalize(d);
  const ref: Vec3 = Math.abs(y[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0];
  const x = normalize(cross(y, ref));
  const z = cross(x, y);
  return [x[0] * s[0], x[1] * s[0], x[2] * s[0], 0, y[0] * s[1], y[1] * s[1], y[2] * s[1], 0, z[0] * s[2], z[1] * s[2], z[2] * s[2], 0, t[0], t[1], t[2], 1];
}

/** Inverse transpose of the upper 3×3, column-major mat3: normals under non-uniform scale. */
export function normalMatrix(m: Mat4): number[] {
  const e = (r: number, c: number): number => m[c * 4 + r]!;
  const minor = (r: number, c: number): number => {
    const rs = [0, 1, 2].filter((x) => x !== r), cs = [0, 1, 2].filter((x) => x !== c);
    return e(rs[0]!, cs[0]!) * e(rs[1]!, cs[1]!) - e(rs[0]!, cs[1]!) * e(rs[1]!, cs[0]!);
  };
  const cof = (r: number, c: number): number => ((r + c) % 2 ? -1 : 1) * minor(r, c);
  const det = e(0, 0) * cof(0, 0) + e(0, 1) * cof(0, 1) + e(0, 2) * cof(0, 2);
  const k = det !== 0 ? 1 / det : 0;
  const out: number[] = [];
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) out.push(cof(r, c) * k); // (M⁻¹)ᵀ = cofactors / det
  return out;
}

/** Clip-space → pixel position (top-left origin) of a world point, or null behind the camera. */
export function project(viewProjection: Mat4, p: Vec3, width: number, height: number): [number, number] | null {
  const m = viewProjection;
  const x = m[0]! * p[0] + m[4]! * p[1] + m[8]! * p[2] + m[12]!;
  const y = m[1]! * p[0] + m[5]! * p[1] + m[9]! * p[2] + m[13]!;
  const w = m[3]! * p[0] + m[7]! * p[1] + m[11]! * p[2] + m[15]!;
  if (!(w > 0)) return null;
  return [((x / w + 1) / 2) * width, ((1 - y / w) / 2) * height];
}

/** The 3D view's camera: above, in front and to the right of the plane of incidence. */
export const CAMERA = { azimuth: 28, elevation: 24, distance: 6, fovy: 36, target: [0, 0.75, 0] as Vec3 };

export function cameraPosition(): Vec3 {
  const az = (CAMERA.azimuth * Math.PI) / 180, el = (CAMERA.elevation * Math.PI) / 180;
  const t = CAMERA.target;
  return [t[0] + CAMERA.distance * Math.sin(az) * Math.cos(el), t[1] + CAMERA.distance * Math.sin(el), t[2] + CAMERA.distance * Math.cos(az) * Math.cos(el)];
}

export function viewProjection(aspect: number): Mat4 {
  return multiply(perspective(CAMERA.fovy, aspect, 0.1, 50), lookAt(cameraPosition(), CAMERA.target, [0, 1, 0]));
}
