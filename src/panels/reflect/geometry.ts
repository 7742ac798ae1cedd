import type { MeshData } from '../../mesh/mesh.ts';

/** A square of side 2 in the plane y = 0, normal +y: the surface patch before it is tilted. */
export function patch(): MeshData {
  return {
    positions: new Float64Array([-1, 0, -1, 1, 0, -1, 1, 0, 1, -1, 0, 1]),
    normals: new Float64Array([0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0]),
    indices: new Uint32Array([0, 2, 1, 0, 3, 2]),
  };
}

/**
 * An open cylinder of radius 1 from y = 0 to y = 1 (an arrow's shaft), or with `cone` a cone
 * from a base of radius 1 at y = 0 to the tip at y = 1 (an arrow's head, with its base disc).
 */
export function shaft(segments: number, cone = false): MeshData {
  const pos: number[] = [], nor: number[] = [], idx: number[] = [];
  const slope = cone ? 1 : 0; // the cone's side normal leans up by 45° per unit radius
  for (let i = 0; i <= segments; i++) {
    const a = (i / segments) * 2 * Math.PI, x = Math.sin(a), z = Math.cos(a);
    const k = 1 / Math.hypot(1, slope);
    pos.push(x, 0, z, cone ? 0 : x, 1, cone ? 0 : z);
    nor.push(x * k, slope * k, z * k, x * k, slope * k, z * k);
  }
  for (let i = 0; i < segments; i++) {
    const a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
    idx.push(a, c, b, b, c, d);
  }
  if (cone) {
    const centre = pos.length / 3;
    pos.push(0, 0, 0);
    nor.push(0, -1, 0);
    const ring = centre + 1;
    for (let i = 0; i <= segments; i++) {
      const a = (i / segments) * 2 * Math.PI;
      pos.push(Math.sin(a), 0, Math.cos(a));
      nor.push(0, -1, 0);
    }
    for (let i = 0; i < segments; i++) idx.push(centre, ring + i, ring + i + 1);
  }
  return { positions: new Float64Array(pos), normals: new Float64Array(nor), indices: new Uint32Array(idx) };
}
