/** n + 1 evenly spaced samples of f on [a, b]. */
export function sampleUniform(f: (x: number) => number, a: number, b: number, n: number): Array<[number, number]> {
  const out: Array<[number, number]> = [];
  for (let i = 0; i <= n; i++) {
    const x = a + ((b - a) * i) / n;
    out.push([x, f(x)]);
  }
  return out;
}
