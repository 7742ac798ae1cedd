import { barycentric, combine, coverage, perspectiveWeights, scanlineInterpolate, type Barycentric, type Coverage, type Point, type ScanlineInterpolation, type Triple } from '../../model/raster.ts';
import type { PanelValues } from '../../params/schema.ts';
import { GRID, type schema } from './schema.ts';

export interface RasterState {
  p: Point;
  verts: [Point, Point, Point];
  colours: [Triple, Triple, Triple];
  depths: Triple;
  fill: 'affine' | 'perspective';
}

export type RasterValues = PanelValues<typeof schema>;

/** The state: the three vertices' positions, colours and depths as triples. */
export function stateOf(v: RasterValues): RasterState {
  return {
    p: v.p,
    verts: [v.p1, v.p2, v.p3],
    colours: [v.c1, v.c2, v.c3],
    depths: [v.w1, v.w2, v.w3],
    fill: v.fill,
  };
}

export interface RasterResult {
  bary: Barycentric;
  /** the colour at p from the barycentric weights (affine in screen space) */
  colour: [number, number, number];
  scan: ScanlineInterpolation | null;
  /** perspective-correct weights at p; null on the vanishing line (then the affine ones are shown) */
  perspective: [number, number, number] | null;
  perspColour: [number, number, number];
  cover: Coverage;
  /** the colour of each pixel of the box (covered ones), by the chosen interpolation */
  pixelColour(x: number, y: number): [number, number, number];
}

export function compute(s: RasterState): RasterResult {
  const bary = barycentric(s.p, ...s.verts);
  const w: Triple = [bary.alpha, bary.beta, bary.gamma];
  const colour = combine(w, ...s.colours);
  const perspective = bary.degenerate ? null : perspectiveWeights(w, s.depths);
  const perspColour = perspective ? combine(perspective, ...s.colours) : colour;
  return {
    bary,
    colour,
    scan: scanlineInterpolate(s.p, s.verts, s.colours),
    perspective,
    perspColour,
    cover: coverage(...s.verts, GRID.width, GRID.height),
    pixelColour(x, y) {
      const b = barycentric([x + 0.5, y + 0.5], ...s.verts);
      const a: Triple = [b.alpha, b.beta, b.gamma];
      const k = s.fill === 'perspective' ? (perspectiveWeights(a, s.depths) ?? a) : a;
      return combine(k, ...s.colours);
    },
  };
}

const f = (x: number): string => String(Math.round(x * 100) / 100);

/** The notice for a triangle without area (CONTRACT.md: what was wrong, what is used instead). */
export function degenerateNotice(s: RasterState): string {
  const [a, b, c] = s.verts;
  return `p1 = (${f(a[0])}, ${f(a[1])}), p2 = (${f(b[0])}, ${f(b[1])}) and p3 = (${f(c[0])}, ${f(c[1])}) lie on one line, so the triangle has zero area and barycentric coordinates (area ratios) are undefined. Shown instead: α = β = γ = 1/3 with no pixel covered, until a vertex moves off the line.`;
}
