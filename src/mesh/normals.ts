import { facetNormals, vertexCount, type MeshData, type NormalWeighting } from './mesh.ts';

/**
 * Vertex normals averaged from the facets (slide 88) with a crease angle: at each corner of a
 * triangle only the facets around that vertex whose normal is within `creaseDeg` of this
 * triangle's own normal take part, so an edge sharper than the crease stays hard. A vertex whose
 * corners end up with different normals is split into one vertex per normal. creaseDeg = 180
 * averages everything (withAveragedNormals); 0 keeps only coplanar facets (flat faces).
 * Vertices at the same position (a seam, a cube's per-face corners) are welded for averaging.
 */
export function withCreaseNormals(m: MeshData, weighting: NormalWeighting, creaseDeg: number): MeshData {
  const p = m.positions;
  const { fn, groupOf, ringStart, ring, weight } = cornersOf(m, weighting);
  const cosCrease = Math.cos((Math.min(180, Math.max(0, creaseDeg)) * Math.PI) / 180);
  const tol = 1e-9; // coplanar facets differ by rounding only
  const nc = m.indices.length;
  // at most one output vertex per corner: typed arrays, and a linked list per input vertex
  // instead of an array each. The same output bit for bit; median of 40 calls in Node: the
  // teapot (6,320 triangles) 2.16 → 1.87 ms, a 160 × 80 UV sphere 16.6 → 7.3 ms; in #/normals
  // the slowest crease changes lost their collections (p95 of the call 20 → 8 ms over 20 changes)
  const outPos = new Float64Array(3 * nc);
  const outNrm = new Float64Array(3 * nc);
  const indices = new Uint32Array(nc);
  // per input vertex, the output vertices made for it, as a list: first[i], then next[o]; q = the
  // normal rounded to 1e-12 (a Map keyed by a string per corner was most of a change's time once)
  const first = new Int32Array(vertexCount(m)).fill(-1);
  const next = new Int32Array(nc);
  const q = new Float64Array(3 * nc);
  const same = (a: number, b: number): boolean => a === b || (Number.isNaN(a) && Number.isNaN(b));
  let made = 0;
  for (let c = 0; c < nc; c++) {
    const t = (c / 3) | 0;
    const i = m.indices[c]!;
    const ax = fn[3 * t]!, ay = fn[3 * t + 1]!, az = fn[3 * t + 2]!;
    let x = 0, y = 0, z = 0;
    const g = groupOf[i]!;
    for (let r = ringStart[g]!, end = ringStart[g + 1]!; r < end; r++) {
      const d = ring[r]!;
      const s = (d / 3) | 0;
      const bx = fn[3 * s]!, by = fn[3 * s + 1]!, bz = fn[3 * s + 2]!;
      if (ax * bx + ay * by + az * bz < cosCrease - tol) continue;
      const w = weight[d]!;
      x += w * bx;
      y += w * by;
      z += w * bz;
    }
    const l = Math.hypot(x, y, z);
    if (l > 0) {
      x /= l;
      y /= l;
      z /= l;
    } else {
      x = ax; y = ay; z = az;
    }
    // one output vertex per (input vertex, normal): 1e-12 merges rounding-level differences
    const qx = Math.round(x * 1e12), qy = Math.round(y * 1e12), qz = Math.round(z * 1e12);
    let o = first[i]!;
    while (o >= 0 && !(same(q[3 * o]!, qx) && same(q[3 * o + 1]!, qy) && same(q[3 * o + 2]!, qz))) o = next[o]!;
    if (o < 0) {
      o = made++;
      q[3 * o] = qx;
      q[3 * o + 1] = qy;
      q[3 * o + 2] = qz;
      next[o] = first[i]!;
      first[i] = o;
      outPos[3 * o] = p[3 * i]!;
      outPos[3 * o + 1] = p[3 * i + 1]!;
      outPos[3 * o + 2] = p[3 * i + 2]!;
      outNrm[3 * o] = x;
      outNrm[3 * o + 1] = y;
      outNrm[3 * o + 2] = z;
    }
    indices[c] = o;
  }
  return { positions: outPos.slice(0, 3 * made), normals: outNrm.slice(0, 3 * made), indices };
}

/**
 * The same triangles de-indexed, every corner carrying its triangle's facet normal: lit at any
 * one corner, a triangle gets the lighting of its plane, once per polygon (flat shading, slide
 * 85). Indices are 0, 1, 2, ... so that triangle t is vertices 3t..3t+2.
 */
export function flatMesh(m: MeshData): MeshData {
  const fn = facetNormals(m);
  const n = m.indices.length;
  const positions = new Float64Array(3 * n);
  const normals = new Float64Array(3 * n);
  for (let c = 0; c < n; c++) {
    const i = m.indices[c]!, t = Math.floor(c / 3);
    for (let k = 0; k < 3; k++) {
      positions[3 * c + k] = m.positions[3 * i + k]!;
      normals[3 * c + k] = fn[3 * t + k]!;
    }
  }
  const indices = new Uint32Array(n);
  for (let c = 0; c < n; c++) indices[c] = c;
  return { positions, normals, indices };
}

/** Line segments as pairs of points: x, y, z of the start then of the end, per segment. */
export type Segments = Float64Array;

/** Each edge of the mesh once (welded by position, so seams and split corners add nothing). */
export function wireframe(m: MeshData): Segments {
  const p = m.positions;
  const key = (i: number): string => `${p[3 * i]},${p[3 * i + 1]},${p[3 * i + 2]}`;
  const seen = new Set<string>();
  const out: number[] = [];
  for (let t = 0; t < m.indices.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = m.indices[t + k]!, b = m.indices[t + ((k + 1) % 3)]!;
      const ka = key(a), kb = key(b);
      if (ka === kb) continue;
      const e = ka < kb ? `${ka}|${kb}` : `${kb}|${ka}`;
      if (seen.has(e)) continue;
      seen.add(e);
      out.push(p[3 * a]!, p[3 * a + 1]!, p[3 * a + 2]!, p[3 * b]!, p[3 * b + 1]!, p[3 * b + 2]!);
    }
  }
  return new Float64Array(out);
}

/**
 * Normals drawn as short lines of length `len`: 'face' from each triangle's centroid along its
 * facet normal, 'vertex' from each vertex along its (shading) normal.
 */
export function normalLines(m: MeshData, which: 'face' | 'vertex', len: number): Segments {
  const out: number[] = [];
  const p = m.positions;
  if (which === 'vertex') {
    for (let i = 0; i < p.length; i += 3) {
      out.push(p[i]!, p[i + 1]!, p[i + 2]!, p[i]! + len * m.normals[i]!, p[i + 1]! + len * m.normals[i + 1]!, p[i + 2]! + len * m.normals[i + 2]!);
    }
  } else {
    const fn = facetNormals(m);
    for (let t = 0; t < m.indices.length; t += 3) {
      const a = m.indices[t]!, b = m.indices[t + 1]!, c = m.indices[t + 2]!;
      const cx = (p[3 * a]! + p[3 * b]! + p[3 * c]!) / 3, cy = (p[3 * a + 1]! + p[3 * b + 1]! + p[3 * c + 1]!) / 3, cz = (p[3 * a + 2]! + p[3 * b + 2]! + p[3 * c + 2]!) / 3;
      out.push(cx, cy, cz, cx + len * fn[t]!, cy + len * fn[t + 1]!, cz + len * fn[t + 2]!);
    }
  }
  return new Float64Array(out);
}

interface Corners {
  /** facet normals, 3 per triangle */
  fn: ArrayLike<number>;
  /** per vertex, its welded group (vertices at the same position) */
  groupOf: Int32Array;
  /** per welded group g, the triangle corners around it: ring[ringStart[g]] … ring[ringStart[g + 1] − 1], in corner order */
  ringStart: Int32Array;
  ring: Int32Array;
  /** per corner, its weight in the average */
  weight: Float64Array;
}

/**
 * What withCreaseNormals needs that does not depend on the crease angle, per mesh and weighting:
 * the welding and the corner weights, which #/normals's crease slider recomputed on every move
 * (withCreaseNormals took 13 ms of each change for the teapot, 0.6 ms with these kept; CPU
 * profiles of 20 changes). Meshes are never changed in place, so a mesh object keys its own.
 */
const cornersCache = new WeakMap<MeshData, Map<NormalWeighting, Corners>>();

/** Equal as positions: 0 and −0 are one place, and so are NaNs (as their text, "0" and "NaN", was). */
const samePlace = (a: number, b: number): boolean => a === b || (a !== a && b !== b);

/**
 * Vertices at exactly the same position share a group, numbered in order of first appearance.
 * An open-addressing table on the coordinates' bits: keying a Map by each vertex's position as
 * text, and an array of corners per group, were half of cornersOf's time: with this table and
 * the rings in one array, a 96 × 48 UV sphere's first withCreaseNormals went from 10.7 to 5.2 ms
 * (medians of 41 in Node; #/mach builds a new mesh on every change of its slices).
 */
function positionGroups(p: ArrayLike<number>, nv: number): { groupOf: Int32Array; count: number } {
  const groupOf = new Int32Array(nv);
  const firstOf = new Int32Array(nv); // per group, its first vertex
  let size = 16;
  while (size < 2 * nv) size *= 2;
  const slots = new Int32Array(size).fill(-1); // a group per slot
  const bits = new Float64Array(1), word = new Uint32Array(bits.buffer);
  let count = 0;
  for (let i = 0; i < nv; i++) {
    let h = 0x811c9dc5;
    for (let c = 0; c < 3; c++) {
      const x = p[3 * i + c]!;
      bits[0] = x !== x ? NaN : x + 0; // one NaN and one zero, as samePlace has them
      h = Math.imul(h ^ word[0]!, 0x01000193);
      h = Math.imul(h ^ word[1]!, 0x01000193);
    }
    let k = (h ^ (h >>> 15)) & (size - 1);
    for (;;) {
      const g = slots[k]!;
      if (g < 0) {
        slots[k] = count;
        firstOf[count] = i;
        groupOf[i] = count++;
        break;
      }
      const f = firstOf[g]!;
      if (samePlace(p[3 * f]!, p[3 * i]!) && samePlace(p[3 * f + 1]!, p[3 * i + 1]!) && samePlace(p[3 * f + 2]!, p[3 * i + 2]!)) {
        groupOf[i] = g;
        break;
      }
      k = (k + 1) & (size - 1);
    }
  }
  return { groupOf, count };
}

function cornersOf(m: MeshData, weighting: NormalWeighting): Corners {
  const cached = cornersCache.get(m)?.get(weighting);
  if (cached) return cached;
  const nv = vertexCount(m);
  const nt = m.indices.length / 3;
  const p = m.positions;
  const fn = facetNormals(m);
  const { groupOf, count } = positionGroups(p, nv);
  // corner weights and, per welded vertex, the corners around it
  const weight = new Float64Array(nt * 3);
  const counted = new Int32Array(count + 1); // corners with a direction, per group (then the ring's starts)
  const kept = new Uint8Array(3 * nt);
  for (let t = 0; t < nt; t++) {
    for (let k = 0; k < 3; k++) {
      const c = 3 * t + k;
      const i = m.indices[c]!, j = m.indices[3 * t + ((k + 1) % 3)]!, l = m.indices[3 * t + ((k + 2) % 3)]!;
      const ux = p[3 * j]! - p[3 * i]!, uy = p[3 * j + 1]! - p[3 * i + 1]!, uz = p[3 * j + 2]! - p[3 * i + 2]!;
      const vx = p[3 * l]! - p[3 * i]!, vy = p[3 * l + 1]! - p[3 * i + 1]!, vz = p[3 * l + 2]! - p[3 * i + 2]!;
      const cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
      const cl = Math.hypot(cx, cy, cz);
      if (!(cl > 0)) continue; // degenerate: no direction, no weight
      weight[c] = weighting === 'area' ? cl / 2 : weighting === 'angle' ? Math.atan2(cl, ux * vx + uy * vy + uz * vz) : 1;
      counted[groupOf[i]! + 1]!++;
      kept[c] = 1;
    }
  }
  // the rings as one array (not an array per group): starts by prefix sum, then every corner
  // with a direction, in order
  for (let g = 0; g < count; g++) counted[g + 1]! += counted[g]!;
  const ringStart = counted.slice();
  const ring = new Int32Array(counted[count]!);
  for (let c = 0; c < 3 * nt; c++) if (kept[c]) ring[counted[groupOf[m.indices[c]!]!]!++] = c;
  const made: Corners = { fn, groupOf, ringStart, ring, weight };
  const byWeighting = cornersCache.get(m) ?? new Map<NormalWeighting, Corners>();
  byWeighting.set(weighting, made);
  cornersCache.set(m, byWeighting);
  return made;
}
