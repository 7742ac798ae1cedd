import type { MeshData } from './mesh.ts';

/**
 * An open tube: a cylinder's side without its caps, `slices` segments around the y axis (≥ 3),
 * `stacks` bands along it (≥ 1), radius and half-height 1/√2 (it fits the unit sphere). Its two
 * rims are boundary edges: 2·slices of them. Counter-clockwise seen from outside.
 */
export function tube(slices: number, stacks = 1, radius = Math.SQRT1_2, halfHeight = Math.SQRT1_2): MeshData {
  const sl = Math.max(3, Math.floor(slices)), st = Math.max(1, Math.floor(stacks));
  const pos: number[] = [], nrm: number[] = [], idx: number[] = [];
  for (let j = 0; j <= st; j++) {
    const y = halfHeight - (2 * halfHeight * j) / st;
    for (let i = 0; i < sl; i++) {
      const phi = (i / sl) * 2 * Math.PI;
      pos.push(radius * Math.sin(phi), y, radius * Math.cos(phi));
      nrm.push(Math.sin(phi), 0, Math.cos(phi));
    }
  }
  for (let j = 0; j < st; j++) {
    for (let i = 0; i < sl; i++) {
      const a = j * sl + i, a1 = j * sl + ((i + 1) % sl), b = a + sl, b1 = a1 + sl;
      idx.push(a, b, a1, a1, b, b1);
    }
  }
  return { positions: new Float64Array(pos), normals: new Float64Array(nrm), indices: new Uint32Array(idx) };
}
