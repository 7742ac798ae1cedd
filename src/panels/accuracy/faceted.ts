import { facetNormals, type MeshData } from '../../mesh/mesh.ts';

/**
 * Flat shading's input (slide 84): every triangle gets its own three vertices, each carrying
 * the facet normal, so lighting once per polygon really uses the polygon's normal and not the
 * provoking vertex's averaged one. A local helper; src/mesh/ is another panel's to extend.
 */
export function faceted(m: MeshData): MeshData {
  const fn = facetNormals(m);
  const nt = m.indices.length / 3;
  const positions = new Float64Array(nt * 9);
  const normals = new Float64Array(nt * 9);
  for (let t = 0; t < nt; t++) {
    for (let k = 0; k < 3; k++) {
      const v = m.indices[3 * t + k]!;
      for (let c = 0; c < 3; c++) {
        positions[9 * t + 3 * k + c] = m.positions[3 * v + c]!;
        normals[9 * t + 3 * k + c] = fn[3 * t + c]!;
      }
    }
  }
  const indices = new Uint32Array(nt * 3);
  for (let i = 0; i < indices.length; i++) indices[i] = i;
  return { positions, normals, indices };
}
