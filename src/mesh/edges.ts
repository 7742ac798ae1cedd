import type { MeshData } from './mesh.ts';

/**
 * The edges of a triangle mesh with the faces on either side, built once per mesh (the
 * silhouette and crease tests of slide 106 need both faces of an edge). Vertices at the same position are welded first (a cube's
 * per-face corners, a sphere's seam), so an edge between two faces that do not share vertex
 * indices is still one edge. Triangles with no area have no normal and take no part.
 */
export interface EdgeAdjacency {
  /** the two ends of edge k, as vertex indices of the mesh (the first vertex at that position) */
  a: Uint32Array;
  b: Uint32Array;
  /** the triangle on each side (triangle t is indices 3t..3t+2); f1 = −1: a boundary edge */
  f0: Int32Array;
  f1: Int32Array;
  /** one unit normal per triangle, (p1 − p0) × (p2 − p0) normalised */
  faceNormals: Float64Array;
  /** edges with more than two faces (kept with their first two) */
  nonManifold: number;
  /** interior edges whose two faces run through them in the same direction: inconsistent winding */
  misoriented: number;
  /** triangles with no area, left out */
  degenerate: number;
  /** triangles */
  triangles: number;
}

export function buildEdges(m: MeshData): EdgeAdjacency {
  const p = m.positions;
  const nv = p.length / 3;
  const weld = new Int32Array(nv);
  const byPos = new Map<string, number>();
  for (let i = 0; i < nv; i++) {
    const k = `${p[3 * i]},${p[3 * i + 1]},${p[3 * i + 2]}`;
    const w = byPos.get(k);
    if (w === undefined) {
      byPos.set(k, i);
      weld[i] = i;
    } else weld[i] = w;
  }
  const nt = m.indices.length / 3;
  const faceNormals = new Float64Array(nt * 3);
  const key = new Map<number, number>();
  const a: number[] = [], b: number[] = [], f0: number[] = [], f1: number[] = [];
  let nonManifold = 0, misoriented = 0, degenerate = 0;
  const firstDir: boolean[] = [];
  const counted = new Set<number>();
  for (let t = 0; t < nt; t++) {
    const i0 = m.indices[3 * t]!, i1 = m.indices[3 * t + 1]!, i2 = m.indices[3 * t + 2]!;
    const ux = p[3 * i1]! - p[3 * i0]!, uy = p[3 * i1 + 1]! - p[3 * i0 + 1]!, uz = p[3 * i1 + 2]! - p[3 * i0 + 2]!;
    const vx = p[3 * i2]! - p[3 * i0]!, vy = p[3 * i2 + 1]! - p[3 * i0 + 1]!, vz = p[3 * i2 + 2]! - p[3 * i0 + 2]!;
    const cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    const len = Math.hypot(cx, cy, cz);
    if (!(len > 0)) {
      degenerate++;
      continue;
    }
    faceNormals[3 * t] = cx / len;
    faceNormals[3 * t + 1] = cy / len;
    faceNormals[3 * t + 2] = cz / len;
    const corners = [weld[i0]!, weld[i1]!, weld[i2]!];
    for (let k = 0; k < 3; k++) {
      const s = corners[k]!, e = corners[(k + 1) % 3]!;
      const lo = Math.min(s, e), hi = Math.max(s, e);
      const id = lo * nv + hi; // exact below 2^53: nv² fits for any mesh the lab loads
      const found = key.get(id);
      if (found === undefined) {
        key.set(id, a.length);
        a.push(lo);
        b.push(hi);
        f0.push(t);
        f1.push(-1);
        firstDir.push(s === lo);
      } else if (f1[found] === -1) {
        f1[found] = t;
        // consistent winding: the second face runs through the edge the other way
        if ((s === lo) === firstDir[found]) misoriented++;
      } else if (!counted.has(found)) {
        counted.add(found);
        nonManifold++;
      }
    }
  }
  return { a: Uint32Array.from(a), b: Uint32Array.from(b), f0: Int32Array.from(f0), f1: Int32Array.from(f1), faceNormals, nonManifold, misoriented, degenerate, triangles: nt };
}

/** Where the eye is, in the mesh's own coordinates. */
export type Eye =
  /** perspective: the eye's position; e = eye − (a point on the edge) */
  | { kind: 'point'; position: readonly [number, number, number] }
  /** orthographic: every e is the same direction, toward the eye */
  | { kind: 'direction'; toward: readonly [number, number, number] };

export const EDGE_SILHOUETTE = 1;
export const EDGE_CREASE = 2;
export const EDGE_BOUNDARY = 4;

export interface EdgeCounts {
  silhouette: number;
  crease: number;
  boundary: number;
  /** edges of the mesh */
  edges: number;
}

/**
 * Slide 106's silhouette and crease tests on every edge, in double precision. `flags[k]` is a bit set:
 * - silhouette: (e·n₀)(e·n₁) ≤ 0, with e the vector from the edge to the eye. Taken at the
 *   edge's end a: e·n is the same at every point of a face's plane, and the edge lies in both.
 *   "≤" counts an edge next to an exactly edge-on face (e·n = 0) as a silhouette, on both of
 *   that face's sides.
 * - crease: n₀·n₁ ≤ cos(creaseDeg): the faces turn by at least creaseDeg across the edge.
 * - boundary: only one face.
 * A boundary edge is never a silhouette or a crease here (there is no n₁).
 */
export function classifyEdges(adj: EdgeAdjacency, positions: Float64Array, eye: Eye, creaseDeg: number): { flags: Uint8Array; counts: EdgeCounts } {
  const n = adj.a.length;
  const flags = new Uint8Array(n);
  const fn = adj.faceNormals;
  const threshold = Math.cos((Math.min(180, Math.max(0, creaseDeg)) * Math.PI) / 180);
  const counts: EdgeCounts = { silhouette: 0, crease: 0, boundary: 0, edges: n };
  for (let k = 0; k < n; k++) {
    const t0 = adj.f0[k]!, t1 = adj.f1[k]!;
    if (t1 < 0) {
      flags[k] = EDGE_BOUNDARY;
      counts.boundary++;
      continue;
    }
    let ex: number, ey: number, ez: number;
    if (eye.kind === 'point') {
      const i = adj.a[k]!;
      ex = eye.position[0] - positions[3 * i]!;
      ey = eye.position[1] - positions[3 * i + 1]!;
      ez = eye.position[2] - positions[3 * i + 2]!;
    } else [ex, ey, ez] = eye.toward;
    const d0 = ex * fn[3 * t0]! + ey * fn[3 * t0 + 1]! + ez * fn[3 * t0 + 2]!;
    const d1 = ex * fn[3 * t1]! + ey * fn[3 * t1 + 1]! + ez * fn[3 * t1 + 2]!;
    let f = 0;
    if (d0 * d1 <= 0) {
      f |= EDGE_SILHOUETTE;
      counts.silhouette++;
    }
    const c = fn[3 * t0]! * fn[3 * t1]! + fn[3 * t0 + 1]! * fn[3 * t1 + 1]! + fn[3 * t0 + 2]! * fn[3 * t1 + 2]!;
    if (c <= threshold) {
      f |= EDGE_CREASE;
      counts.crease++;
    }
    flags[k] = f;
  }
  return { flags, counts };
}
