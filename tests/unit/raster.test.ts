import { describe, expect, it } from 'vitest';
import { barycentric, combine, coverage, perspectiveWeights, scanlineInterpolate, type Point, type Triple } from '../../src/model/raster.ts';

/** A small seeded generator (mulberry32): held-out inputs, the same on every run. */
function rng(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * Slide 15's derivation, independently: P3 is the origin and P1 − P3, P2 − P3 the basis, so
 * p − p3 = α (p1 − p3) + β (p2 − p3), a 2×2 system solved by Cramer's rule; γ = 1 − α − β.
 */
function closedForm(p: Point, p1: Point, p2: Point, p3: Point): [number, number, number] {
  const ax = p1[0] - p3[0], ay = p1[1] - p3[1], bx = p2[0] - p3[0], by = p2[1] - p3[1];
  const rx = p[0] - p3[0], ry = p[1] - p3[1];
  const det = ax * by - bx * ay;
  const alpha = (rx * by - bx * ry) / det, beta = (ax * ry - rx * ay) / det;
  return [alpha, beta, 1 - alpha - beta];
}

function randomCase(r: () => number): { p: Point; v: [Point, Point, Point] } {
  const pt = (): Point => [r() * 24, r() * 16];
  return { p: pt(), v: [pt(), pt(), pt()] };
}

describe('barycentric coordinates as area ratios (slides 14–16)', () => {
  const r = rng(20240516);
  const cases = Array.from({ length: 2000 }, () => randomCase(r));

  it('match the closed form of slide 15, sum to 1 and reproduce p', () => {
    let worst = 0, worstSum = 0, worstP = 0;
    for (const { p, v } of cases) {
      const b = barycentric(p, ...v);
      const want = closedForm(p, ...v);
      const scale = Math.max(1, Math.abs(want[0]), Math.abs(want[1]), Math.abs(want[2]));
      worst = Math.max(worst, Math.abs(b.alpha - want[0]) / scale, Math.abs(b.beta - want[1]) / scale, Math.abs(b.gamma - want[2]) / scale);
      worstSum = Math.max(worstSum, Math.abs(b.alpha + b.beta + b.gamma - 1) / scale);
      const x = b.alpha * v[0][0] + b.beta * v[1][0] + b.gamma * v[2][0];
      const y = b.alpha * v[0][1] + b.beta * v[1][1] + b.gamma * v[2][1];
      worstP = Math.max(worstP, Math.hypot(x - p[0], y - p[1]) / scale);
    }
    // ill-conditioned slivers need the relative scale; 1e-9 of a relative error is still far from a wrong sign
    expect(worstSum).toBeLessThan(1e-9);
    expect(worst).toBeLessThan(1e-9);
    expect(worstP).toBeLessThan(1e-8);
  });

  it('sum to 1 within 1e-12 and reproduce p within 1e-12 px on well-shaped triangles', () => {
    const t: [Point, Point, Point] = [[3.25, 2.5], [20.75, 5], [9.5, 14.25]];
    for (let i = 0; i < 500; i++) {
      const p: Point = [r() * 24, r() * 16];
      const b = barycentric(p, ...t);
      expect(Math.abs(b.alpha + b.beta + b.gamma - 1)).toBeLessThan(1e-12);
      expect(Math.abs(b.alpha * t[0][0] + b.beta * t[1][0] + b.gamma * t[2][0] - p[0])).toBeLessThan(1e-12 * 24);
      expect(Math.abs(b.alpha * t[0][1] + b.beta * t[1][1] + b.gamma * t[2][1] - p[1])).toBeLessThan(1e-12 * 24);
    }
  });

  it('inside exactly when the sub-triangles’ unsigned areas add up to the whole', () => {
    const abs = (a: Point, b: Point, c: Point): number => Math.abs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])) / 2;
    let inside = 0;
    for (const { p, v } of cases) {
      const whole = abs(...v);
      if (whole < 1) continue; // slivers: the area sum cannot tell
      const sum = abs(p, v[1], v[2]) + abs(v[0], p, v[2]) + abs(v[0], v[1], p);
      const gap = sum - whole;
      if (Math.abs(gap) < 1e-9 * whole) inside++;
      if (Math.abs(gap) < 1e-6 * whole && gap > 1e-12 * whole) continue; // on an edge: either
      expect(barycentric(p, ...v).inside).toBe(gap < 1e-9 * whole);
    }
    expect(inside).toBeGreaterThan(100);
  });

  it('a degenerate triangle (collinear, or one point thrice) is flagged and gives finite weights', () => {
    for (const v of [[[1, 1], [5, 5], [9, 9]], [[4, 4], [4, 4], [4, 4]], [[0, 0], [0, 0], [24, 16]]] as [Point, Point, Point][]) {
      const b = barycentric([3, 7], ...v);
      expect(b.degenerate).toBe(true);
      expect(b.inside).toBe(false);
      for (const x of [b.alpha, b.beta, b.gamma]) expect(Number.isFinite(x)).toBe(true);
      expect(scanlineInterpolate([3, 7], v, [[1, 0, 0], [0, 1, 0], [0, 0, 1]])).toBeNull();
      expect(coverage(...v, 24, 16).covered).toBe(0);
    }
  });
});

describe('bilinear interpolation along the scanline (slide 13)', () => {
  it('gives the barycentric value, inside and (extrapolated) outside', () => {
    const r = rng(77);
    let worst = 0, outside = 0;
    for (let i = 0; i < 2000; i++) {
      const { p, v } = randomCase(r);
      const b = barycentric(p, ...v);
      if (Math.abs(b.area) < 2) continue;
      const values: [Triple, Triple, Triple] = [[r(), r(), r()], [r(), r(), r()], [r(), r(), r()]];
      const s = scanlineInterpolate(p, v, values)!;
      const want = combine([b.alpha, b.beta, b.gamma], ...values);
      const scale = Math.max(1, Math.abs(b.alpha), Math.abs(b.beta), Math.abs(b.gamma));
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(s.value[c]! - want[c]!) / scale);
      if (s.extrapolated) outside++;
      expect(s.extrapolated).toBe(!b.inside);
    }
    expect(worst).toBeLessThan(1e-9);
    expect(outside).toBeGreaterThan(100);
  });

  it('at each vertex gives that vertex’s value, also where the scanline meets the triangle in one point', () => {
    // the lecture step "p at a vertex": on the top or bottom vertex both edges meet the scanline there
    const v: [Point, Point, Point] = [[3.25, 2.5], [20, 6], [9, 14]];
    const values: [Triple, Triple, Triple] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
    v.forEach((p, k) => {
      const s = scanlineInterpolate(p, v, values)!;
      for (let c = 0; c < 3; c++) expect(s.value[c], `vertex ${k + 1}, channel ${c}`).toBeCloseTo(values[k]![c]!, 12);
    });
  });
});

describe('perspective-correct interpolation (slides 93–94)', () => {
  it('recovers the weights of the 3D point from its projection', () => {
    const r = rng(9394);
    for (let i = 0; i < 1000; i++) {
      // a triangle in front of the eye: (x, y, w) with w > 0; the screen point is (x/w, y/w)
      const P = [0, 1, 2].map(() => [r() * 4 - 2, r() * 4 - 2, 0.5 + r() * 5]) as number[][];
      const a = r(), b = r() * (1 - a), c = 1 - a - b;
      const q = [0, 1, 2].map((k) => a * P[0]![k]! + b * P[1]![k]! + c * P[2]![k]!);
      const scr = (u: number[]): Point => [u[0]! / u[2]!, u[1]! / u[2]!];
      const s = barycentric(scr(q), scr(P[0]!), scr(P[1]!), scr(P[2]!));
      if (Math.abs(s.area) < 1e-3) continue;
      const w = perspectiveWeights([s.alpha, s.beta, s.gamma], [P[0]![2]!, P[1]![2]!, P[2]![2]!])!;
      expect(Math.abs(w[0] - a) + Math.abs(w[1] - b) + Math.abs(w[2] - c)).toBeLessThan(1e-8);
    }
  });

  it('equals the affine weights when every vertex has the same depth, and differs when not', () => {
    expect(perspectiveWeights([0.2, 0.3, 0.5], [2, 2, 2])!.map((x) => x.toFixed(12))).toEqual(['0.200000000000', '0.300000000000', '0.500000000000']);
    // the midpoint of an edge from w = 1 to w = 3: 1/w weighted, (½·1) / (½·1 + ½·⅓) = ¾
    expect(perspectiveWeights([0.5, 0.5, 0], [1, 3, 1])![0]).toBeCloseTo(0.75, 14);
    expect(perspectiveWeights([1, -1, 0], [1, 1, 1])).toBeNull();
  });
});

describe('coverage: the bounding-box loop with the top-left rule (slide 12)', () => {
  it('sets the pixels whose centres are inside, testing only the bounding box', () => {
    const r = rng(12);
    for (let i = 0; i < 300; i++) {
      const { v } = randomCase(r);
      const c = coverage(...v, 24, 16);
      let brute = 0;
      for (let y = 0; y < 16; y++) for (let x = 0; x < 24; x++) {
        const w = closedForm([x + 0.5, y + 0.5], ...v);
        if (w.every((k) => k > 0)) brute++;
      }
      expect(c.covered).toBe(brute);
      const bw = c.box.x1 - c.box.x0 + 1, bh = c.box.y1 - c.box.y0 + 1;
      expect(c.tested).toBe(bw > 0 && bh > 0 ? bw * bh : 0);
      expect(c.tested).toBeGreaterThanOrEqual(c.covered);
    }
  });

  it('a right triangle with edges through pixel centres: its top and left edges are in, the hypotenuse out', () => {
    // legs on x = ½ and y = ½, hypotenuse x + y = 5: centres with i + j ≤ 3, 4·5/2 = 10 pixels
    const c = coverage([0.5, 0.5], [4.5, 0.5], [0.5, 4.5], 24, 16);
    expect(c.covered).toBe(10);
    expect(coverage([0.5, 4.5], [4.5, 0.5], [0.5, 0.5], 24, 16).covered).toBe(10); // the other order
  });

  it('two triangles sharing an edge set every pixel of their quad exactly once', () => {
    const a: Point = [2, 1], b: Point = [14, 3], c: Point = [16, 13], d: Point = [3, 12.5];
    const pairs: Array<[[Point, Point, Point], [Point, Point, Point]]> = [[[a, b, c], [a, c, d]], [[a, b, d], [b, c, d]]];
    const grid = [[0.5, 0.5], [8.5, 0.5], [8.5, 8.5], [0.5, 8.5]] as Point[];
    for (const [t1, t2] of [...pairs, [[grid[0]!, grid[1]!, grid[2]!], [grid[0]!, grid[2]!, grid[3]!]] as [[Point, Point, Point], [Point, Point, Point]]]) {
      const s1 = coverage(...t1, 24, 16), s2 = coverage(...t2, 24, 16);
      const set = new Map<string, number>();
      for (const q of [...s1.pixels, ...s2.pixels]) if (q.covered) set.set(`${q.x},${q.y}`, (set.get(`${q.x},${q.y}`) ?? 0) + 1);
      expect([...set.values()].every((n) => n === 1)).toBe(true);
    }
    // the axis-aligned quad ½..8½: its centres 0..7 in each direction, 8·8 pixels, none twice
    const q1 = coverage(grid[0]!, grid[1]!, grid[2]!, 24, 16), q2 = coverage(grid[0]!, grid[2]!, grid[3]!, 24, 16);
    expect(q1.covered + q2.covered).toBe(64);
  });
});
