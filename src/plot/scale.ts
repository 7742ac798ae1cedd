/** A map from data to pixels. */
export interface Scale {
  (x: number): number;
  invert(px: number): number;
  domain: readonly [number, number];
  range: readonly [number, number];
}

export function linearScale(domain: readonly [number, number], range: readonly [number, number]): Scale {
  const [d0, d1] = domain, [r0, r1] = range;
  const k = (r1 - r0) / (d1 - d0);
  const f = ((x: number) => r0 + (x - d0) * k) as Scale;
  f.invert = (px) => d0 + (px - r0) / k;
  f.domain = domain;
  f.range = range;
  return f;
}

/** Logarithmic scale; non-positive values map to the bottom of the range. */
export function logScale(domain: readonly [number, number], range: readonly [number, number]): Scale {
  const l0 = Math.log10(domain[0]), l1 = Math.log10(domain[1]);
  const [r0, r1] = range;
  const k = (r1 - r0) / (l1 - l0);
  const f = ((x: number) => (x > 0 ? r0 + (Math.max(Math.log10(x), l0 - 1) - l0) * k : r0 - k)) as Scale;
  f.invert = (px) => Math.pow(10, l0 + (px - r0) / k);
  f.domain = domain;
  f.range = range;
  return f;
}

/** Round tick values (1, 2, 5 × 10^k) covering [a, b], about `count` of them. */
export function niceTicks(a: number, b: number, count = 5): number[] {
  const span = b - a;
  if (!(span > 0)) return [a];
  const raw = span / count;
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw) ?? 10 * mag;
  const out: number[] = [];
  for (let t = Math.ceil(a / step) * step; t <= b + step * 1e-9; t += step) out.push(Math.abs(t) < step * 1e-9 ? 0 : Number(t.toPrecision(12)));
  return out;
}
