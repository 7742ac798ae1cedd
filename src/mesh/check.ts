import { buildEdges } from './edges.ts';
import type { MeshData } from './mesh.ts';
import { boundingBox } from './weld.ts';

/** What a mesh's indices say about it: counts, and whether it is closed and consistently wound. */
export interface MeshReport {
  vertices: number;
  triangles: number;
  edges: number;
  boundaryEdges: number;
  /** connected chains of boundary edges: the holes' rims */
  boundaryLoops: number;
  nonManifoldEdges: number;
  /** interior edges whose faces run through them the same way */
  misorientedEdges: number;
  degenerateTriangles: number;
  /** vertices no triangle uses */
  unusedVertices: number;
  /** no boundary edge and none with more than two faces */
  closed: boolean;
  consistentWinding: boolean;
  bbox: { min: [number, number, number]; max: [number, number, number] };
}

export function meshReport(m: MeshData): MeshReport {
  const adj = buildEdges(m);
  let boundary = 0;
  // union-find over the ends of boundary edges: each component is one hole's rim
  const parent = new Map<number, number>();
  const find = (x: number): number => {
    let r = x;
    while (parent.get(r)! !== r) r = parent.get(r)!;
    parent.set(x, r);
    return r;
  };
  for (let k = 0; k < adj.f1.length; k++) {
    if (adj.f1[k]! >= 0) continue;
    boundary++;
    const a = adj.a[k]!, b = adj.b[k]!;
    if (!parent.has(a)) parent.set(a, a);
    if (!parent.has(b)) parent.set(b, b);
    parent.set(find(a), find(b));
  }
  const loops = new Set([...parent.keys()].map(find)).size;
  const used = new Uint8Array(m.positions.length / 3);
  for (const i of m.indices) used[i] = 1;
  let unused = 0;
  for (const u of used) if (!u) unused++;
  return {
    vertices: m.positions.length / 3,
    triangles: m.indices.length / 3,
    edges: adj.a.length,
    boundaryEdges: boundary,
    boundaryLoops: loops,
    nonManifoldEdges: adj.nonManifold,
    misorientedEdges: adj.misoriented,
    degenerateTriangles: adj.degenerate,
    unusedVertices: unused,
    closed: boundary === 0 && adj.nonManifold === 0,
    consistentWinding: adj.misoriented === 0,
    bbox: boundingBox(m),
  };
}
