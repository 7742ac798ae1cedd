/**
 * Polar curves for SVG: ρ(α) with α in degrees measured from "up" (the surface normal),
 * positive toward +x, drawn about a centre in pixel coordinates (y down).
 */
export function polarPath(samples: ReadonlyArray<readonly [number, number]>, cx: number, cy: number, scale: number, close = false): string {
  let d = '';
  for (const [a, rho] of samples) {
    if (!Number.isFinite(rho)) continue;
    const t = (a * Math.PI) / 180;
    const x = cx + scale * rho * Math.sin(t);
    const y = cy - scale * rho * Math.cos(t);
    d += `${d ? 'L' : 'M'}${x.toFixed(2)},${y.toFixed(2)}`;
  }
  if (close && d) d += `L${cx.toFixed(2)},${cy.toFixed(2)}Z`;
  return d;
}

/** The tip of a vector of length len at angle a (degrees from up, toward +x). */
export function polarPoint(a: number, len: number, cx: number, cy: number): [number, number] {
  const t = (a * Math.PI) / 180;
  return [cx + len * Math.sin(t), cy - len * Math.cos(t)];
}
