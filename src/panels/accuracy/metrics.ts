import { quantile } from '../../gl/timer.ts';
/**
 * Error of a rendered image against the reference. Both are RGBA, rows bottom to top; a pixel
 * is covered where its alpha is above 1/2. The interior is what both cover: errors there say
 * how well the shading approximates the sphere's light. The silhouette (covered by one only) is
 * an area in pixels; the highlight (reference specular above 1 % of its peak) is reported apart.
 */
export interface ErrorStats {
  /** interior pixels */
  interior: number;
  rmse: number;
  maxerr: number;
  p99: number;
  /** largest interior error inside the highlight region (0 without a highlight) */
  highlightMax: number;
  /** pixels covered by exactly one of the two */
  silhouette: number;
  /** per-pixel error (largest of r, g, b), NaN outside the interior; rows bottom to top */
  image: Float32Array;
}

/** An error image's code where neither picture covers the pixel (an interior pixel's code is its error, ≥ 0). */
export const NEITHER = -1;
/** The code where exactly one of the two pictures covers the pixel. */
export const SILHOUETTE = -2;

/**
 * The error image of two RGBA pictures (rows bottom to top): the largest of |mesh − ref| over r,
 * g, b where both cover a pixel, SILHOUETTE where one does, NEITHER where none does. What
 * programs/error-image.frag computes on the GPU, here on the CPU
 * (a browser that cannot render to R32F, the bench, the tests).
 */
export function errorCodes(mesh: Float32Array, ref: Float32Array, width: number, height: number): Float32Array {
  const n = width * height;
  const out = new Float32Array(n);
  for (let k = 0; k < n; k++) {
    const a = mesh[4 * k + 3]! > 0.5, b = ref[4 * k + 3]! > 0.5;
    if (!(a && b)) {
      out[k] = a || b ? SILHOUETTE : NEITHER;
      continue;
    }
    let e = 0;
    for (let c = 0; c < 3; c++) e = Math.max(e, Math.abs(mesh[4 * k + c]! - ref[4 * k + c]!));
    out[k] = e;
  }
  return out;
}

/** The statistics of an error image (errorCodes()' codes, or the GPU's); `highlight` marks the highlight region. */
export function errorStats(codes: Float32Array, highlight: Uint8Array | null): ErrorStats {
  const n = codes.length;
  const image = new Float32Array(n);
  const errs = new Float64Array(n);
  let count = 0, sum2 = 0, maxerr = 0, highlightMax = 0, silhouette = 0;
  for (let k = 0; k < n; k++) {
    const e = codes[k]!;
    if (!(e >= 0)) {
      if (e === SILHOUETTE) silhouette++;
      image[k] = NaN;
      continue;
    }
    image[k] = e;
    errs[count++] = e;
    sum2 += e * e;
    if (e > maxerr) maxerr = e;
    if (highlight && highlight[k] && e > highlightMax) highlightMax = e;
  }
  return { interior: count, rmse: count ? Math.sqrt(sum2 / count) : 0, maxerr, p99: percentile(errs.subarray(0, count), 0.99), highlightMax, silhouette, image };
}

/** The errors of a rendered RGBA picture against the reference (both read back, rows bottom to top). */
export function compareImages(mesh: Float32Array, ref: Float32Array, width: number, height: number, highlight: Uint8Array | null): ErrorStats {
  return errorStats(errorCodes(mesh, ref, width, height), highlight);
}

/**
 * The p-quantile (nearest rank) of the values; 0 for none. NaN ranks above every number, as in
 * a sorted Float64Array. Found by quickselect (three-way partition, so that runs of equal values,
 * an image's many exact zeros, stay linear), not by sorting: sorting the 100,000-odd interior
 * errors took 10 ms of each change of #/accuracy (a CPU profile of 20 changes of n), this 2.3 ms.
 * The copy that drops NaN is a plain loop: Float64Array.filter() took 8.2 of 8.7 ms for 50,000
 * values under vitest in Node 20, the loop leaves 0.7 ms in all.
 */
export function percentile(values: ArrayLike<number>, p: number): number {
  const n = values.length;
  if (!n) return 0;
  const k = Math.min(n - 1, Math.max(0, Math.ceil(p * n) - 1));
  // the numbers, copied by hand: typed-array filter() with a callback took 8 of 9 ms here
  const a = new Float64Array(n);
  let m = 0;
  for (let i = 0; i < n; i++) {
    const v = values[i]!;
    if (v === v) a[m++] = v;
  }
  if (k >= m) return NaN;
  let lo = 0, hi = m - 1;
  while (lo < hi) {
    // a[lo..lt) < pivot, a[lt..i) = pivot, a(gt..hi] > pivot
    const pivot = a[(lo + hi) >> 1]!;
    let lt = lo, i = lo, gt = hi;
    while (i <= gt) {
      const v = a[i]!;
      if (v < pivot) {
        a[i++] = a[lt]!;
        a[lt++] = v;
      } else if (v > pivot) {
        a[i] = a[gt]!;
        a[gt--] = v;
      } else i++;
    }
    if (k < lt) hi = lt - 1;
    else if (k > gt) lo = gt + 1;
    else return pivot;
  }
  return a[k]!;
}

export interface ParetoPoint {
  ms: number;
  err: number;
}

/** Indices of the points no other point beats on both time and error (ties keep both). */
export function paretoFront(points: readonly ParetoPoint[]): number[] {
  const out: number[] = [];
  points.forEach((p, i) => {
    const dominated = points.some((q, j) => j !== i && q.ms <= p.ms && q.err <= p.err && (q.ms < p.ms || q.err < p.err));
    if (!dominated) out.push(i);
  });
  return out.sort((a, b) => points[a]!.ms - points[b]!.ms);
}

/** The false-colour ramp's stops: black, blue, magenta, orange, yellow. */
const RAMP: ReadonlyArray<readonly [number, number, number]> = [
  [0, 0, 0],
  [30, 40, 160],
  [170, 40, 150],
  [240, 120, 30],
  [255, 240, 80],
];

/** A false-colour ramp for error images: black (0) through blue, magenta, orange to yellow (≥ max). */
export function falseColour(t: number): [number, number, number] {
  const out = new Uint8ClampedArray(3);
  falseColourInto(t, out, 0);
  return [out[0]!, out[1]!, out[2]!];
}

/** falseColour(t) written to out[k..k+2], allocating nothing: an error image paints 65,536 of them at 256². */
export function falseColourInto(t: number, out: Uint8ClampedArray, k: number): void {
  const x = Math.max(0, Math.min(1, t)) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(x));
  const f = x - i;
  const a = RAMP[i]!, b = RAMP[i + 1]!;
  out[k] = Math.round(a[0] + (b[0] - a[0]) * f);
  out[k + 1] = Math.round(a[1] + (b[1] - a[1]) * f);
  out[k + 2] = Math.round(a[2] + (b[2] - a[2]) * f);
}

/**
 * The largest interior error among pixels at least `d` pixels (chessboard distance) from the
 * nearest pixel outside the interior, for d = 1..maxD: how much of the error sits at the
 * silhouette, where a tessellated sphere lies inside the true one and a pixel shows another
 * surface point (geometry, not shading). `image` as in ErrorStats (NaN outside the interior).
 */
export function maxErrorByEdgeDistance(image: Float32Array, width: number, height: number, maxD: number): number[] {
  // distance to the nearest non-interior pixel (or the image's border), by two chamfer passes
  const big = width + height;
  const dist = new Int32Array(width * height);
  for (let k = 0; k < dist.length; k++) dist[k] = Number.isNaN(image[k]!) ? 0 : big;
  const at = (x: number, y: number): number => (x < 0 || y < 0 || x >= width || y >= height ? 0 : dist[y * width + x]!);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const k = y * width + x;
      if (dist[k]) dist[k] = Math.min(dist[k]!, at(x - 1, y) + 1, at(x, y - 1) + 1, at(x - 1, y - 1) + 1, at(x + 1, y - 1) + 1);
    }
  }
  for (let y = height - 1; y >= 0; y--) {
    for (let x = width - 1; x >= 0; x--) {
      const k = y * width + x;
      if (dist[k]) dist[k] = Math.min(dist[k]!, at(x + 1, y) + 1, at(x, y + 1) + 1, at(x + 1, y + 1) + 1, at(x - 1, y + 1) + 1);
    }
  }
  const out = new Array<number>(maxD).fill(0);
  for (let k = 0; k < dist.length; k++) {
    const dk = dist[k]!, e = image[k]!;
    for (let d = 1; d <= Math.min(dk, maxD); d++) if (e > out[d - 1]!) out[d - 1] = e;
  }
  return out;
}

/**
 * A point's draw time: lower quartile, median and upper quartile of its samples (ms), by linear
 * interpolation between order statistics (R's type 7: quantile() in gl/timer.ts), so that
 * q3 − q1 is the IQR the table has always shown. `n` is the number of samples used: non-finite
 * and negative samples (a timer that failed) are dropped.
 */
export interface Quartiles {
  q1: number;
  median: number;
  q3: number;
  n: number;
  min: number;
  max: number;
}

/** Quartiles of the samples; null when none is usable. Never throws. */
export function quartiles(samples: readonly number[] | null | undefined): Quartiles | null {
  const s = Float64Array.from((Array.isArray(samples) ? samples : []).filter((x) => typeof x === 'number' && Number.isFinite(x) && x >= 0)).sort();
  if (!s.length) return null;
  return { q1: quantile(s, 0.25), median: quantile(s, 0.5), q3: quantile(s, 0.75), n: s.length, min: s[0]!, max: s[s.length - 1]! };
}

/** 0.15: a spread is narrow when its IQR is at most 15 % of its median. */
export const NARROW = 0.15;

/**
 * IQR / median; null where the median is 0 and the IQR is not (most draws under the clock's
 * resolution: no ratio to give). 0 when every sample is the same.
 */
export function relativeSpread(q: Quartiles): number | null {
  const iqr = q.q3 - q.q1;
  if (q.median > 0) return iqr / q.median;
  return iqr > 0 ? null : 0;
}

export function isNarrow(q: Quartiles, limit = NARROW): boolean {
  const r = relativeSpread(q);
  return r !== null && r <= limit;
}

/**
 * Which of two points draws faster, as far as their spreads can tell: −1 when a is faster (a's
 * IQR lies wholly below b's), 1 when b is, 0 when the two ranges overlap or touch
 * (indistinguishable at this precision; equal medians always are).
 */
export function compareTimes(a: Quartiles, b: Quartiles): -1 | 0 | 1 {
  if (a.q3 < b.q1) return -1;
  if (b.q3 < a.q1) return 1;
  return 0;
}

export interface Spread extends Quartiles {
  /** IQR within `limit` of the median */
  narrow: boolean;
  /** rounds of samples taken */
  rounds: number;
}

/**
 * Time a point in rounds (`sample` gives one round's samples, or null to abandon) until the
 * spread of all its samples so far is narrow or `maxRounds` rounds are taken. Null when
 * abandoned or when no round gave a usable sample.
 */
export async function timeUntilNarrow(sample: () => Promise<readonly number[] | null>, o: { maxRounds: number; limit?: number }): Promise<Spread | null> {
  const all: number[] = [];
  let q: Quartiles | null = null;
  let rounds = 0;
  const cap = Number.isFinite(o.maxRounds) ? Math.max(1, Math.floor(o.maxRounds)) : 1;
  while (rounds < cap) {
    const r = await sample();
    if (!r) return null;
    rounds++;
    all.push(...r);
    q = quartiles(all);
    if (q && isNarrow(q, o.limit)) break;
  }
  return q ? { ...q, narrow: isNarrow(q, o.limit), rounds } : null;
}
