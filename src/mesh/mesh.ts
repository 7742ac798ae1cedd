/**
 * Triangle meshes for the lab, in double precision until they are uploaded.
 * Counter-clockwise winding seen from outside (slide 110): the facet normal is
 * (p1 − p0) × (p2 − p0), normalised.
 */
export interface MeshData {
  /** x, y, z per vertex */
  positions: Float64Array;
  /** x, y, z per vertex, unit length (analytic or computed) */
  normals: Float64Array;
  /** three vertex indices per triangle */
  indices: Uint32Array;
}

export type NormalWeighting = 'uniform' | 'area' | 'angle';

export function triangleCount(m: MeshData): number {
  return m.indices.length / 3;
}

export function vertexCount(m: MeshData): number {
  return m.positions.length / 3;
}

/**
 * UV sphere of radius 1 centred at the origin: `slices` segments around the y axis (≥ 3) and
 * `stacks` bands from pole to pole (≥ 2). The seam and the poles repeat vertices so that each
 * triangle is non-degenerate; normals are the analytic ones (the position itself).
 */
export function uvSphere(slices: number, stacks: number): MeshData {
  const sl = Math.max(3, Math.floor(slices));
  const st = Math.max(2, Math.floor(stacks));
  const pos: number[] = [];
  for (let j = 0; j <= st; j++) {
    const v = j / st;
    const theta = v * Math.PI; // from +y (north pole) down to −y
    const y = Math.cos(theta);
    const r = j === 0 || j === st ? 0 : Math.sin(theta);
    for (let i = 0; i <= sl; i++) {
      const phi = i === sl ? 0 : (i / sl) * 2 * Math.PI; // the seam repeats column 0 exactly, so welding finds it
      pos.push(r * Math.sin(phi), y, r * Math.cos(phi));
    }
  }
  const idx: number[] = [];
  const row = sl + 1;
  for (let j = 0; j < st; j++) {
    for (let i = 0; i < sl; i++) {
      const a = j * row + i;
      const b = a + row;
      // two triangles per quad, skipping the degenerate ones at the poles
      if (j !== 0) idx.push(a, b, a + 1);
      if (j !== st - 1) idx.push(a + 1, b, b + 1);
    }
  }
  const positions = new Float64Array(pos);
  return { positions, normals: new Float64Array(positions), indices: new Uint32Array(idx) };
}

/**
 * Icosphere: an icosahedron whose triangles are split in four `level` times (0..7), each new
 * vertex pushed out to the unit sphere. 20·4^level triangles; analytic normals.
 */
export function icosphere(level: number): MeshData {
  const t = (1 + Math.sqrt(5)) / 2;
  const pos: number[] = [];
  const add = (x: number, y: number, z: number): number => {
    const l = Math.hypot(x, y, z);
    pos.push(x / l, y / l, z / l);
    return pos.length / 3 - 1;
  };
  for (const [x, y, z] of [
    [-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0],
    [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
    [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1],
  ] as const) add(x, y, z);
  let faces: number[] = [
    0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11,
    1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
    3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9,
    4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1,
  ];
  const lv = Math.max(0, Math.min(7, Math.floor(level)));
  for (let k = 0; k < lv; k++) {
    const mid = new Map<number, number>();
    const midpoint = (a: number, b: number): number => {
      const key = a < b ? a * 1e7 + b : b * 1e7 + a;
      let m = mid.get(key);
      if (m === undefined) {
        m = add(pos[3 * a]! + pos[3 * b]!, pos[3 * a + 1]! + pos[3 * b + 1]!, pos[3 * a + 2]! + pos[3 * b + 2]!);
        mid.set(key, m);
      }
      return m;
    };
    const next: number[] = [];
    for (let f = 0; f < faces.length; f += 3) {
      const a = faces[f]!, b = faces[f + 1]!, c = faces[f + 2]!;
      const ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.push(a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca);
    }
    faces = next;
  }
  const positions = new Float64Array(pos);
  return { positions, normals: new Float64Array(positions), indices: new Uint32Array(faces) };
}

function vtx(p: Float64Array, i: number): [number, number, number] {
  return [p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!];
}

/**
 * Facet normals, one unit vector per triangle (x, y, z each), from the cross product of two
 * edges (slides 107–110). A degenerate triangle gets the zero vector.
 */
export function facetNormals(m: MeshData): Float64Array {
  const out = new Float64Array(m.indices.length);
  for (let f = 0; f < m.indices.length; f += 3) {
    const [nx, ny, nz] = facetCross(m, f);
    const l = Math.hypot(nx, ny, nz);
    if (l > 0) {
      out[f] = nx / l;
      out[f + 1] = ny / l;
      out[f + 2] = nz / l;
    }
  }
  return out;
}

/** (p1 − p0) × (p2 − p0) of the triangle starting at index offset f: length = twice the area. */
function facetCross(m: MeshData, f: number): [number, number, number] {
  const a = vtx(m.positions, m.indices[f]!), b = vtx(m.positions, m.indices[f + 1]!), c = vtx(m.positions, m.indices[f + 2]!);
  const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
  return [u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!];
}

function angleAt(p: [number, number, number], q: [number, number, number], r: [number, number, number]): number {
  const u = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
  const v = [r[0] - p[0], r[1] - p[1], r[2] - p[2]];
  const cx = u[1]! * v[2]! - u[2]! * v[1]!, cy = u[2]! * v[0]! - u[0]! * v[2]!, cz = u[0]! * v[1]! - u[1]! * v[0]!;
  return Math.atan2(Math.hypot(cx, cy, cz), u[0]! * v[0]! + u[1]! * v[1]! + u[2]! * v[2]!);
}

/**
 * Vertex normals approximated by averaging the normals of the facets that share the vertex
 * (slide 88). Vertices at the same position (a UV sphere's seam) are averaged together, so the
 * seam does not show. Weighting: 'uniform' (each facet counts once), 'area' (by facet area),
 * 'angle' (by the facet's corner angle at the vertex). Returns a new MeshData with the same
 * positions and indices.
 */
export function withAveragedNormals(m: MeshData, weighting: NormalWeighting = 'uniform'): MeshData {
  const nv = vertexCount(m);
  // weld by position (to 1e-9, below any tessellation's spacing) so that repeated seam
  // vertices, whose coordinates differ by rounding (sin 2π ≠ 0), share one normal
  const q = (x: number): number => Math.round(x * 1e9);
  const key = (i: number): string => `${q(m.positions[3 * i]!)},${q(m.positions[3 * i + 1]!)},${q(m.positions[3 * i + 2]!)}`;
  const groupOf = new Int32Array(nv);
  const groups = new Map<string, number>();
  for (let i = 0; i < nv; i++) {
    const k = key(i);
    let g = groups.get(k);
    if (g === undefined) {
      g = groups.size;
      groups.set(k, g);
    }
    groupOf[i] = g;
  }
  const acc = new Float64Array(groups.size * 3);
  for (let f = 0; f < m.indices.length; f += 3) {
    const cr = facetCross(m, f);
    const len = Math.hypot(cr[0], cr[1], cr[2]);
    if (!(len > 0)) continue;
    const unit = [cr[0] / len, cr[1] / len, cr[2] / len];
    for (let k = 0; k < 3; k++) {
      const i = m.indices[f + k]!;
      let w = 1;
      if (weighting === 'area') w = len / 2;
      else if (weighting === 'angle') {
        w = angleAt(vtx(m.positions, i), vtx(m.positions, m.indices[f + ((k + 1) % 3)]!), vtx(m.positions, m.indices[f + ((k + 2) % 3)]!));
      }
      const g = groupOf[i]!;
      acc[3 * g] += w * unit[0]!;
      acc[3 * g + 1] += w * unit[1]!;
      acc[3 * g + 2] += w * unit[2]!;
    }
  }
  const normals = new Float64Array(nv * 3);
  for (let i = 0; i < nv; i++) {
    const g = groupOf[i]!;
    const x = acc[3 * g]!, y = acc[3 * g + 1]!, z = acc[3 * g + 2]!;
    const l = Math.hypot(x, y, z);
    if (l > 0) {
      normals[3 * i] = x / l;
      normals[3 * i + 1] = y / l;
      normals[3 * i + 2] = z / l;
    }
  }
  return { positions: m.positions, normals, indices: m.indices };
}
