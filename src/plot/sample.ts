/** n + 1 evenly spaced samples of f on [a, b]. */
export function sampleUniform(f: (x: number) => number, a: number, b: number, n: number): Array<[number, number]> {
  const out: Array<[number, number]> = [];
  for (let i = 0; i <= n; i++) {
    const x = a + ((b - a) * i) / n;
    out.push([x, f(x)]);
  }
  return out;
}

export interface PeakSampling {
  /** where the function peaks; always one of the samples */
  peak: number;
  /** a length scale of the peak (e.g. its half width at half maximum), > 0 */
  width: number;
  /** samples per width near the peak (default 24) */
  perWidth?: number;
  /** how many widths either side get the fine spacing (default 4) */
  fine?: number;
  /** growth of the spacing beyond that (default 1.06) */
  growth?: number;
}

/**
 * Samples of a stiff peaked function on [a, b] (a < b): spacing width/perWidth within `fine`
 * widths of the peak, then growing geometrically to the ends. The peak itself and both ends
 * are always samples. A needle of any width (cos^10⁶ is 0.07° wide) is resolved with a few
 * hundred points, where a uniform grid would step over it. Sorted by x, no duplicates.
 */
export function samplePeaked(f: (x: number) => number, a: number, b: number, o: PeakSampling): Array<[number, number]> {
  const width = o.width > 0 && Number.isFinite(o.width) ? o.width : (b - a) / 100;
  const step = width / (o.perWidth ?? 24);
  const fineEnd = width * (o.fine ?? 4);
  const growth = o.growth ?? 1.06;
  const peak = Math.min(b, Math.max(a, o.peak));
  const offsets: number[] = [];
  let d = step;
  let h = step;
  const span = b - a;
  while (d < span) {
    offsets.push(d);
    if (d >= fineEnd) h *= growth;
    d += h;
  }
  const xs: number[] = peak > a ? [a] : [];
  for (let i = offsets.length - 1; i >= 0; i--) {
    const x = peak - offsets[i]!;
    if (x > a) xs.push(x);
  }
  if (peak < b) xs.push(peak);
  for (const off of offsets) {
    const x = peak + off;
    if (x < b) xs.push(x);
  }
  if (peak < b || xs.length === 0) xs.push(b);
  return xs.map((x) => [x, f(x)] as [number, number]);
}

/**
 * Where a sampled curve crosses level y, by linear interpolation between neighbouring
 * samples (in order of x). Used to read the half-maximum width back off a sample set.
 */
export function crossings(points: ReadonlyArray<readonly [number, number]>, y: number): number[] {
  const out: number[] = [];
  for (let i = 1; i < points.length; i++) {
    const [x0, y0] = points[i - 1]!, [x1, y1] = points[i]!;
    if ((y0 - y) * (y1 - y) < 0 || (y1 === y && y0 !== y)) out.push(y1 === y ? x1 : x0 + ((y - y0) * (x1 - x0)) / (y1 - y0));
  }
  return out;
}
