import type { MeshData } from './mesh.ts';

/**
 * Merge vertices closer than `tolerance` in every coordinate (a grid of that spacing; neighbours
 * in adjacent cells are found too), keep the first of each, and rewrite the indices. Triangles
 * that lose a corner (two corners welded into one) are dropped. Normals of the result are copied
 * from the kept vertices; recompute them for a welded mesh (normals.ts).
 */
export function weldVertices(m: MeshData, tolerance: number): { mesh: MeshData; merged: number; collapsed: number } {
  const n = m.positions.length / 3;
  const p = m.positions;
  const cell = (x: number): number => Math.floor(x / tolerance);
  const grid = new Map<string, number[]>();
  const remap = new Int32Array(n);
  const kept: number[] = [];
  for (let i = 0; i < n; i++) {
    const x = p[3 * i]!, y = p[3 * i + 1]!, z = p[3 * i + 2]!;
    const cx = cell(x), cy = cell(y), cz = cell(z);
    let found = -1;
    for (let dx = -1; dx <= 1 && found < 0; dx++) for (let dy = -1; dy <= 1 && found < 0; dy++) for (let dz = -1; dz <= 1 && found < 0; dz++) {
      for (const k of grid.get(`${cx + dx},${cy + dy},${cz + dz}`) ?? []) {
        const j = kept[k]!;
        if (Math.abs(p[3 * j]! - x) <= tolerance && Math.abs(p[3 * j + 1]! - y) <= tolerance && Math.abs(p[3 * j + 2]! - z) <= tolerance) {
          found = k;
          break;
        }
      }
    }
    if (found < 0) {
      found = kept.length;
      kept.push(i);
      const key = `${cx},${cy},${cz}`;
      const list = grid.get(key);
      if (list) list.push(found);
      else grid.set(key, [found]);
    }
    remap[i] = found;
  }
  const positions = new Float64Array(kept.length * 3);
  const normals = new Float64Array(kept.length * 3);
  kept.forEach((i, k) => {
    for (let c = 0; c < 3; c++) {
      positions[3 * k + c] = p[3 * i + c]!;
      normals[3 * k + c] = m.normals[3 * i + c] ?? 0;
    }
  });
  const idx: number[] = [];
  let collapsed = 0;
  for (let f = 0; f < m.indices.length; f += 3) {
    const a = remap[m.indices[f]!]!, b = remap[m.indices[f + 1]!]!, c = remap[m.indices[f + 2]!]!;
    if (a === b || b === c || c === a) {
      collapsed++;
      continue;
    }
    idx.push(a, b, c);
  }
  return { mesh: { positions, normals, indices: new Uint32Array(idx) }, merged: n - kept.length, collapsed };
}

/**
 * Drop triangles whose area is at most `minArea` (collinear corners: no normal). Returns the
 * mesh and how many were dropped.
 */
export function dropDegenerate(m: MeshData, minArea = 0): { mesh: MeshData; dropped: number } {
  const p = m.positions;
  const idx: number[] = [];
  let dropped = 0;
  for (let f = 0; f < m.indices.length; f += 3) {
    const a = m.indices[f]!, b = m.indices[f + 1]!, c = m.indices[f + 2]!;
    const ux = p[3 * b]! - p[3 * a]!, uy = p[3 * b + 1]! - p[3 * a + 1]!, uz = p[3 * b + 2]! - p[3 * a + 2]!;
    const vx = p[3 * c]! - p[3 * a]!, vy = p[3 * c + 1]! - p[3 * a + 1]!, vz = p[3 * c + 2]! - p[3 * a + 2]!;
    const area = Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx) / 2;
    if (area <= minArea) {
      dropped++;
      continue;
    }
    idx.push(a, b, c);
  }
  return { mesh: { positions: m.positions, normals: m.normals, indices: new Uint32Array(idx) }, dropped };
}

/** Axis-aligned bounding box: min x, y, z and max x, y, z. */
export function boundingBox(m: MeshData): { min: [number, number, number]; max: [number, number, number] } {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < m.positions.length; i += 3) {
    for (let c = 0; c < 3; c++) {
      min[c] = Math.min(min[c]!, m.positions[i + c]!);
      max[c] = Math.max(max[c]!, m.positions[i + c]!);
    }
  }
  return { min, max };
}

/**
 * Centre the bounding box on the origin and scale so that the farthest vertex is at distance
 * `radius` (every lab mesh fits in the unit sphere). Returns a new mesh (normals are kept: a
 * uniform scale does not turn them).
 */
export function fitInSphere(m: MeshData, radius = 1): MeshData {
  const { min, max } = boundingBox(m);
  const c = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2];
  let r = 0;
  for (let i = 0; i < m.positions.length; i += 3) r = Math.max(r, Math.hypot(m.positions[i]! - c[0]!, m.positions[i + 1]! - c[1]!, m.positions[i + 2]! - c[2]!));
  const k = r > 0 ? radius / r : 1;
  const positions = new Float64Array(m.positions.length);
  for (let i = 0; i < positions.length; i++) positions[i] = (m.positions[i]! - c[i % 3]!) * k;
  return { positions, normals: m.normals, indices: m.indices };
}

/** Remove vertices no triangle uses (renumbering the rest in order). */
export function dropUnusedVertices(m: MeshData): { mesh: MeshData; removed: number } {
  const n = m.positions.length / 3;
  const used = new Uint8Array(n);
  for (const i of m.indices) used[i] = 1;
  const remap = new Int32Array(n).fill(-1);
  let k = 0;
  for (let i = 0; i < n; i++) if (used[i]) remap[i] = k++;
  const positions = new Float64Array(3 * k), normals = new Float64Array(3 * k);
  for (let i = 0; i < n; i++) {
    const j = remap[i]!;
    if (j < 0) continue;
    for (let c = 0; c < 3; c++) {
      positions[3 * j + c] = m.positions[3 * i + c]!;
      normals[3 * j + c] = m.normals[3 * i + c] ?? 0;
    }
  }
  return { mesh: { positions, normals, indices: Uint32Array.from(m.indices, (i) => remap[i]!) }, removed: n - k };
}
