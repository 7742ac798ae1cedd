/**
 * Rasterising a triangle and interpolating across it (slides 12–16; perspective-correct: slides 93–94), in
 * double precision.
 *
 * Coordinates are pixels on the screen: x to the right, y DOWN (row 0 at the top), pixel (i, j)
 * covering [i, i+1] × [j, j+1] with its centre at (i + ½, j + ½), as OpenGL and Direct3D sample.
 */
export type Point = readonly [number, number];
export type Triple = readonly [number, number, number];

/** Areas below this (pixels²) count as zero: the vertices are collinear or coincide. */
export const DEGENERATE_AREA = 1e-9;

/**
 * Signed area of the triangle a, b, c: half the cross product (b − a) × (c − a). Its sign says
 * the order of the vertices (positive: counter-clockwise with y up, clockwise on the y-down screen).
 */
export function signedArea(a: Point, b: Point, c: Point): number {
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
}

export interface Barycentric {
  alpha: number;
  beta: number;
  gamma: number;
  /** signed area A of p1, p2, p3 */
  area: number;
  /** the sub-triangles' signed areas A_P1 (p, p2, p3), A_P2 (p1, p, p3), A_P3 (p1, p2, p) */
  sub: [number, number, number];
  /** A is (nearly) zero: the coordinates are undefined, and α = β = γ = 1/3 is used */
  degenerate: boolean;
  /** p lies inside the triangle or on its boundary: α, β, γ ≥ 0 */
  inside: boolean;
}

/**
 * Slide 16: α = A_P1 / A, β = A_P2 / A, γ = A_P3 / A, where A_Pk is the area of the triangle
 * with p in place of pk, so A = A_P1 + A_P2 + A_P3. With signed areas, p outside the triangle
 * gives a negative coordinate on the far side of an edge (slide 14: inside iff all are ≥ 0).
 */
export function barycentric(p: Point, p1: Point, p2: Point, p3: Point): Barycentric {
  const area = signedArea(p1, p2, p3);
  const sub: [number, number, number] = [signedArea(p, p2, p3), signedArea(p1, p, p3), signedArea(p1, p2, p)];
  if (!(Math.abs(area) > DEGENERATE_AREA)) {
    return { alpha: 1 / 3, beta: 1 / 3, gamma: 1 / 3, area, sub, degenerate: true, inside: false };
  }
  const alpha = sub[0] / area, beta = sub[1] / area;
  // γ from the constraint α + β + γ = 1 would hide a wrong area; the third area is used instead
  const gamma = sub[2] / area;
  return { alpha, beta, gamma, area, sub, degenerate: false, inside: alpha >= 0 && beta >= 0 && gamma >= 0 };
}

/** Σ w_k v_k for weights (α, β, γ) and three vertex values (colours, per channel). */
export function combine(w: Triple, v1: Triple, v2: Triple, v3: Triple): [number, number, number] {
  return [0, 1, 2].map((c) => w[0] * v1[c]! + w[1] * v2[c]! + w[2] * v3[c]!) as [number, number, number];
}

export interface ScanlineInterpolation {
  /** the value at p */
  value: [number, number, number];
  /** where the scanline y = p.y meets the two edges (on their lines), left and right */
  left: { x: number; value: [number, number, number] };
  right: { x: number; value: [number, number, number] };
  /** the scanline passes the triangle's y range, or p is outside the span: the value is extrapolated */
  extrapolated: boolean;
}

/**
 * Slide 13: interpolate along the left and right edges as a function of y, then along the
 * scanline as a function of x. The two edges are the long edge (from the top vertex to the
 * bottom one) and the short edge whose y range holds the scanline. Each is parametrised by y on
 * its line, so a scanline outside the triangle extrapolates; the result is the same affine
 * function as the barycentric one. Returns null for a degenerate triangle.
 */
export function scanlineInterpolate(p: Point, verts: readonly [Point, Point, Point], values: readonly [Triple, Triple, Triple]): ScanlineInterpolation | null {
  if (!(Math.abs(signedArea(...verts)) > DEGENERATE_AREA)) return null;
  const order = [0, 1, 2].sort((i, j) => verts[i]![1] - verts[j]![1]);
  const [top, mid, bottom] = order as [number, number, number];
  const y = p[1];
  // the short edge: top–mid above the middle vertex, mid–bottom below it (and never a horizontal one)
  const upper = verts[mid]![1] > verts[top]![1];
  const lower = verts[bottom]![1] > verts[mid]![1];
  const short: [number, number] = (upper && (y < verts[mid]![1] || !lower)) ? [top, mid] : [mid, bottom];
  const along = (i: number, j: number): { x: number; value: [number, number, number] } => {
    const t = (y - verts[i]![1]) / (verts[j]![1] - verts[i]![1]);
    const x = verts[i]![0] + t * (verts[j]![0] - verts[i]![0]);
    const value = [0, 1, 2].map((c) => values[i]![c]! + t * (values[j]![c]! - values[i]![c]!)) as [number, number, number];
    return { x, value };
  };
  const e1 = along(top, bottom), e2 = along(short[0], short[1]);
  const [left, right] = e1.x <= e2.x ? [e1, e2] : [e2, e1];
  // the two edge points are distinct except on the scanline through the top or bottom vertex,
  // where both edges meet it: there the span is one point and both ends carry that vertex's value
  const span = right.x - left.x;
  const s = Math.abs(span) > 1e-12 ? (p[0] - left.x) / span : 0;
  const value = [0, 1, 2].map((c) => left.value[c]! + s * (right.value[c]! - left.value[c]!)) as [number, number, number];
  const extrapolated = y < verts[top]![1] || y > verts[bottom]![1] || s < 0 || s > 1;
  return { value, left, right, extrapolated };
}

/**
 * Slides 93–94: perspective-correct weights. Screen-space barycentrics (α, β, γ) of a triangle
 * whose vertices have clip w1, w2, w3 (> 0, the depth in front of the eye) become
 * α' = (α/w1) / (α/w1 + β/w2 + γ/w3), and so on: the weights of the point on the 3D triangle.
 * Null where the denominator vanishes (p on the vanishing line of the triangle's plane).
 */
export function perspectiveWeights(w: Triple, depth: Triple): [number, number, number] | null {
  const a = w[0] / depth[0], b = w[1] / depth[1], c = w[2] / depth[2];
  const d = a + b + c;
  if (!(Math.abs(d) > 1e-12) || !Number.isFinite(d)) return null;
  return [a / d, b / d, c / d];
}

export interface Coverage {
  /** the bounding box of pixel indices (inclusive), clipped to the grid; empty when x0 > x1 */
  box: { x0: number; x1: number; y0: number; y1: number };
  /** the pixels of the box in loop order (row by row), with whether each is covered */
  pixels: Array<{ x: number; y: number; covered: boolean }>;
  tested: number;
  covered: number;
}

/** The inward normal of edge a → b (pointing toward the third vertex c). */
function inwardNormal(a: Point, b: Point, c: Point): [number, number] {
  const n: [number, number] = [-(b[1] - a[1]), b[0] - a[0]];
  return n[0] * (c[0] - a[0]) + n[1] * (c[1] - a[1]) >= 0 ? n : [-n[0], -n[1]];
}

/**
 * Slide 12 with the top-left fill rule: loop over the pixels of the bounding box only, and set
 * those whose centre is inside the triangle. A centre exactly on an edge belongs to the triangle
 * only if that edge is a left edge (the inside to its right) or a top edge (horizontal, the
 * inside below it on the y-down screen), so two triangles sharing an edge never both set, nor
 * both miss, a pixel on it. Either vertex order works.
 */
export function coverage(p1: Point, p2: Point, p3: Point, width: number, height: number): Coverage {
  const v = [p1, p2, p3] as const;
  const xs = v.map((q) => q[0]), ys = v.map((q) => q[1]);
  // pixels whose centre i + ½ lies in [min, max]
  const box = {
    x0: Math.max(0, Math.ceil(Math.min(...xs) - 0.5)),
    x1: Math.min(width - 1, Math.floor(Math.max(...xs) - 0.5)),
    y0: Math.max(0, Math.ceil(Math.min(...ys) - 0.5)),
    y1: Math.min(height - 1, Math.floor(Math.max(...ys) - 0.5)),
  };
  const degenerate = !(Math.abs(signedArea(p1, p2, p3)) > DEGENERATE_AREA);
  const edges = [0, 1, 2].map((k) => {
    const a = v[k]!, b = v[(k + 1) % 3]!, c = v[(k + 2) % 3]!;
    const n = inwardNormal(a, b, c);
    const topLeft = n[0] > 0 || (n[0] === 0 && n[1] > 0);
    return { a, n, topLeft };
  });
  const pixels: Coverage['pixels'] = [];
  let covered = 0;
  for (let y = box.y0; y <= box.y1; y++) {
    for (let x = box.x0; x <= box.x1; x++) {
      const cx = x + 0.5, cy = y + 0.5;
      const ok = !degenerate && edges.every((e) => {
        const d = e.n[0] * (cx - e.a[0]) + e.n[1] * (cy - e.a[1]);
        return d > 0 || (d === 0 && e.topLeft);
      });
      if (ok) covered++;
      pixels.push({ x, y, covered: ok });
    }
  }
  return { box, pixels, tested: pixels.length, covered };
}
