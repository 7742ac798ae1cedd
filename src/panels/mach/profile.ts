import type { MeshData } from '../../mesh/mesh.ts';
import { transformPoint, type Mat4 } from './mat.ts';

/** Pixel row (from the top) of the profile for row ∈ [0, 1] measured up from the bottom. */
export function rowPixel(row: number, height: number): number {
  return Math.min(height - 1, Math.max(0, Math.floor((1 - row) * height)));
}

export interface RowCrossings {
  /** x (pixels from the left edge) where the row crosses a polygon edge, sorted, each once */
  edges: number[];
  /** [left, right] of every front-facing triangle's piece of the row, pixels */
  spans: Array<[number, number]>;
}

/**
 * Where the centre line of pixel row `y` (from the top) crosses the edges of the front-facing
 * triangles of `mesh` under the clip transform `mvp` (column-major), in window pixels. For a
 * convex mesh the front-facing triangles are exactly the visible ones.
 */
export function rowCrossings(mesh: MeshData, mvp: Mat4, width: number, height: number, y: number): RowCrossings {
  const yc = y + 0.5;
  const n = mesh.positions.length / 3;
  const sx = new Float64Array(n), sy = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const [x, yy, , w] = transformPoint(mvp, mesh.positions[3 * i]!, mesh.positions[3 * i + 1]!, mesh.positions[3 * i + 2]!);
    sx[i] = ((x / w + 1) / 2) * width;
    sy[i] = ((1 - yy / w) / 2) * height; // window y from the top
  }
  const spans: Array<[number, number]> = [];
  const xs: number[] = [];
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const a = mesh.indices[t]!, b = mesh.indices[t + 1]!, c = mesh.indices[t + 2]!;
    // counter-clockwise in GL's y-up window space is front-facing
    const area = (sx[b]! - sx[a]!) * (sy[a]! - sy[c]!) - (sx[c]! - sx[a]!) * (sy[a]! - sy[b]!);
    if (!(area > 0)) continue;
    let lo = Infinity, hi = -Infinity;
    for (const [p, q] of [[a, b], [b, c], [c, a]] as const) {
      const y0 = sy[p]!, y1 = sy[q]!;
      if ((y0 - yc) * (y1 - yc) > 0 || y0 === y1) continue;
      const x = sx[p]! + ((yc - y0) / (y1 - y0)) * (sx[q]! - sx[p]!);
      lo = Math.min(lo, x);
      hi = Math.max(hi, x);
    }
    if (lo < hi) {
      spans.push([lo, hi]);
      xs.push(lo, hi);
    }
  }
  xs.sort((p, q) => p - q);
  const edges: number[] = [];
  for (const x of xs) if (!edges.length || x - edges[edges.length - 1]! > 1e-6) edges.push(x);
  return { edges, spans };
}

export interface ProfileAnalysis {
  /** first difference d[i] = p[i + 1] − p[i], levels per pixel (length n − 1) */
  slope: number[];
  /** second difference p[i + 1] − 2p[i] + p[i − 1] at pixel i (0 at the ends and outside) */
  jump: number[];
  /** whether pixel i's centre lies on the mesh */
  covered: boolean[];
  /** largest |jump| at pixels whose neighbours within `margin` + 1 all lie on the mesh */
  maxJump: number;
}

/**
 * Interior margin (pixels) of maxJump: a sphere's lit rim is steep even when shaded per pixel
 * (x = R sin φ, so d/dx grows like 1/cos φ); 5 px in from the rim of the 360-pixel view its
 * curvature is below 0.2 levels per pixel².
 */
export const JUMP_MARGIN = 5;

export function analyseProfile(values: ArrayLike<number>, spans: ReadonlyArray<readonly [number, number]>): ProfileAnalysis {
  const n = values.length;
  const covered = Array.from({ length: n }, (_, i) => spans.some(([a, b]) => i + 0.5 >= a && i + 0.5 <= b));
  const slope: number[] = [];
  for (let i = 0; i + 1 < n; i++) slope.push(values[i + 1]! - values[i]!);
  const jump = new Array<number>(n).fill(0);
  let maxJump = 0;
  for (let i = 1; i + 1 < n; i++) {
    jump[i] = values[i + 1]! - 2 * values[i]! + values[i - 1]!;
    let inside = true;
    for (let k = i - 1 - JUMP_MARGIN; k <= i + 1 + JUMP_MARGIN; k++) if (k < 0 || k >= n || !covered[k]) inside = false;
    if (inside) maxJump = Math.max(maxJump, Math.abs(jump[i]!));
  }
  return { slope, jump, covered, maxJump };
}
