import type { MeshData } from './mesh.ts';

/**
 * A cube centred at the origin with half-side `half` (default 1/√3: the corners lie on the unit
 * sphere). Each face has its own four vertices, so the analytic normals are the face normals
 * and the edges are hard; averaging (normals.ts) welds corners by position.
 */
export function cube(half = 1 / Math.sqrt(3)): MeshData {
  const pos: number[] = [];
  const nrm: number[] = [];
  const idx: number[] = [];
  // each face: normal, then two in-plane axes u, v with u × v = normal (counter-clockwise outside)
  const faces: ReadonlyArray<readonly [readonly number[], readonly number[], readonly number[]]> = [
    [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
    [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [1, 0, 0], [0, 0, -1]],
    [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
    [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],
  ];
  for (const [n, u, v] of faces) {
    const base = pos.length / 3;
    for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]] as const) {
      for (let c = 0; c < 3; c++) pos.push(half * (n[c]! + a * u[c]! + b * v[c]!));
      nrm.push(n[0]!, n[1]!, n[2]!);
    }
    idx.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return { positions: new Float64Array(pos), normals: new Float64Array(nrm), indices: new Uint32Array(idx) };
}

/**
 * A closed cylinder around the y axis: radius `radius`, y from −halfHeight to +halfHeight,
 * `slices` segments around (≥ 3), `stacks` bands along the side (≥ 1), and two caps as fans
 * around a centre vertex. Side and caps have separate vertices (the rim edge is hard); the side
 * seam repeats its first column. Analytic normals: radial on the side, ±y on the caps.
 * Defaults put the rim on the unit sphere (r = h = 1/√2).
 */
export function cylinder(slices: number, stacks = 1, radius = Math.SQRT1_2, halfHeight = Math.SQRT1_2): MeshData {
  const sl = Math.max(3, Math.floor(slices));
  const st = Math.max(1, Math.floor(stacks));
  const pos: number[] = [];
  const nrm: number[] = [];
  const idx: number[] = [];
  const row = sl + 1;
  for (let j = 0; j <= st; j++) {
    const y = halfHeight - (2 * halfHeight * j) / st;
    for (let i = 0; i <= sl; i++) {
      const phi = i === sl ? 0 : (i / sl) * 2 * Math.PI; // the seam repeats column 0 exactly
      const sx = Math.sin(phi), cz = Math.cos(phi);
      pos.push(radius * sx, y, radius * cz);
      nrm.push(sx, 0, cz);
    }
  }
  for (let j = 0; j < st; j++) {
    for (let i = 0; i < sl; i++) {
      const a = j * row + i, b = a + row;
      idx.push(a, b, a + 1, a + 1, b, b + 1);
    }
  }
  for (const s of [1, -1]) {
    const centre = pos.length / 3;
    pos.push(0, s * halfHeight, 0);
    nrm.push(0, s, 0);
    const first = centre + 1;
    for (let i = 0; i < sl; i++) {
      const phi = (i / sl) * 2 * Math.PI;
      pos.push(radius * Math.sin(phi), s * halfHeight, radius * Math.cos(phi));
      nrm.push(0, s, 0);
    }
    for (let i = 0; i < sl; i++) {
      const a = first + i, b = first + ((i + 1) % sl);
      // seen from outside (above the top cap, below the bottom one), counter-clockwise
      if (s > 0) idx.push(centre, a, b);
      else idx.push(centre, b, a);
    }
  }
  return { positions: new Float64Array(pos), normals: new Float64Array(nrm), indices: new Uint32Array(idx) };
}
