import type { MeshData } from './mesh.ts';

export interface Hit {
  /** distance along the ray (units of the direction's length) */
  t: number;
  triangle: number;
  /** barycentric weights of the triangle's corners 0, 1, 2 */
  weights: [number, number, number];
  /** the interpolated vertex normal, renormalised (what per-pixel shading uses) */
  normal: [number, number, number];
  /** the facet normal */
  facet: [number, number, number];
}

/**
 * The nearest triangle a ray meets from its front side (back faces are culled, as the views
 * draw them), Möller–Trumbore in double precision. `origin` and `dir` in the mesh's coordinates.
 * Null when the ray misses.
 */
export function pickTriangle(m: MeshData, origin: readonly number[], dir: readonly number[]): Hit | null {
  const p = m.positions;
  let best: Hit | null = null;
  const [ox, oy, oz] = origin as [number, number, number];
  const [dx, dy, dz] = dir as [number, number, number];
  for (let t = 0; t < m.indices.length / 3; t++) {
    const i0 = m.indices[3 * t]!, i1 = m.indices[3 * t + 1]!, i2 = m.indices[3 * t + 2]!;
    const e1x = p[3 * i1]! - p[3 * i0]!, e1y = p[3 * i1 + 1]! - p[3 * i0 + 1]!, e1z = p[3 * i1 + 2]! - p[3 * i0 + 2]!;
    const e2x = p[3 * i2]! - p[3 * i0]!, e2y = p[3 * i2 + 1]! - p[3 * i0 + 1]!, e2z = p[3 * i2 + 2]! - p[3 * i0 + 2]!;
    const px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
    const det = e1x * px + e1y * py + e1z * pz;
    if (!(det > 0)) continue; // det = −(e1 × e2)·d: ≤ 0 is back-facing or parallel to the ray
    const inv = 1 / det;
    const sx = ox - p[3 * i0]!, sy = oy - p[3 * i0 + 1]!, sz = oz - p[3 * i0 + 2]!;
    const u = (sx * px + sy * py + sz * pz) * inv;
    if (u < 0 || u > 1) continue;
    const qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
    const v = (dx * qx + dy * qy + dz * qz) * inv;
    if (v < 0 || u + v > 1) continue;
    const dist = (e2x * qx + e2y * qy + e2z * qz) * inv;
    if (!(dist > 0) || (best && dist >= best.t)) continue;
    const w: [number, number, number] = [1 - u - v, u, v];
    let nx = 0, ny = 0, nz = 0;
    [i0, i1, i2].forEach((i, k) => {
      nx += w[k]! * m.normals[3 * i]!;
      ny += w[k]! * m.normals[3 * i + 1]!;
      nz += w[k]! * m.normals[3 * i + 2]!;
    });
    const nl = Math.hypot(nx, ny, nz) || 1;
    const cx = e1y * e2z - e1z * e2y, cy = e1z * e2x - e1x * e2z, cz = e1x * e2y - e1y * e2x;
    const cl = Math.hypot(cx, cy, cz);
    best = { t: dist, triangle: t, weights: w, normal: [nx / nl, ny / nl, nz / nl], facet: [cx / cl, cy / cl, cz / cl] };
  }
  return best;
}
