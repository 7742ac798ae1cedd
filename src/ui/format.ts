/** Readout text for people: sensible digits, a unit, a real minus sign. */
export function formatNumber(x: number, digits = 3): string {
  if (Number.isNaN(x)) return '—';
  if (!Number.isFinite(x)) return x > 0 ? '∞' : '−∞';
  if (x === 0) return '0';
  const ax = Math.abs(x);
  let s: string;
  if (ax >= 1e5 || ax < 1e-3) s = x.toExponential(digits - 1).replace(/e\+?/, '×10^');
  else s = Number(x.toPrecision(digits)).toString();
  return s.replace(/^-/, '−');
}

export function formatPercent(x: number, digits = 3): string {
  return `${formatNumber(x * 100, digits)} %`;
}

