import { meshReport, type MeshReport } from './check.ts';
import type { MeshData } from './mesh.ts';
import { encodeModel } from './model-file.ts';
import { dropDegenerate, dropUnusedVertices, fitInSphere, weldVertices } from './weld.ts';

/**
 * What `npm run models` (scripts/models.mjs) does to raw triangle data, as a pure function so
 * that a unit test can run it on the same input: weld vertices closer than 1e-6 of the model's
 * size (patch borders repeat their vertices), drop triangles that lose a corner to the weld (a
 * teapot patch's pole row) or have no area, fit the model in the unit sphere, and report the
 * raw and the final indices. Vertices no triangle uses are removed.
 */
export interface RawModel {
  positions: ArrayLike<number>;
  indices: ArrayLike<number>;
}

export interface ModelBuildReport {
  raw: MeshReport;
  result: MeshReport;
  /** vertices merged into another at the same position */
  merged: number;
  /** triangles that lost a corner to the weld */
  collapsed: number;
  /** further triangles with no area */
  dropped: number;
  /** vertices no triangle used (three.js leaves the cusps' duplicates when it deletes their degenerate triangles) */
  unused: number;
}

/** Relative welding tolerance: far below any edge of the tessellations, far above float rounding. */
export const WELD_TOLERANCE = 1e-6;

export function buildModel(raw: RawModel): { mesh: MeshData; bytes: Uint8Array; report: ModelBuildReport } {
  const positions = Float64Array.from(raw.positions);
  const input: MeshData = { positions, normals: new Float64Array(positions.length), indices: Uint32Array.from(raw.indices) };
  const rawReport = meshReport(input);
  const size = Math.max(...[0, 1, 2].map((c) => rawReport.bbox.max[c]! - rawReport.bbox.min[c]!));
  const w = weldVertices(input, WELD_TOLERANCE * size);
  const d = dropDegenerate(w.mesh, 0);
  const u = dropUnusedVertices(d.mesh);
  const fitted = fitInSphere(u.mesh, 1);
  const bytes = encodeModel(fitted);
  return { mesh: fitted, bytes, report: { raw: rawReport, result: meshReport(fitted), merged: w.merged, collapsed: w.collapsed, dropped: d.dropped, unused: u.removed } };
}
