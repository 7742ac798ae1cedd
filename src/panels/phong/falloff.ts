import { halfMaxAngleOf, specularLobeHalf, blinnMatchingExponent } from '../../model/phong.ts';
import { Plot } from '../../plot/plot.ts';
import { samplePeaked } from '../../plot/sample.ts';
import { formatNumber } from '../../ui/format.ts';
import { lobeOf, viewerAbove, type PhongState } from './model.ts';

/** The faint family of slide 66 for comparison. */
export const FAMILY = [1, 2, 5, 10, 50, 100, 1000] as const;

const LIN_Y = { domain: [0, 1.05] as [number, number], label: 'lobe value', ticks: [0, 0.25, 0.5, 0.75, 1] };
const SUP: Record<string, string> = { '-': '⁻', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹' };
/** 10⁻⁴ rather than 1.00×10^-4: short enough for a log axis. */
const decade = (x: number): string => (x === 1 ? '1' : `10${String(Math.round(Math.log10(x))).replace(/./g, (c) => SUP[c] ?? c)}`);
const LOG_Y = { domain: [1e-6, 1.5] as [number, number], label: 'lobe value (log)', log: true, format: decade };

/**
 * Slides 64–66: the lobe against φ. Each curve is sampled around its own peak with a spacing
 * tied to its own width, so the needle of n = 10⁶ is drawn as faithfully as n = 1.
 */
export class FalloffPlot {
  readonly plot: Plot;
  /** the horizon's line (φ = 90° − θ) is in the plotted range */
  horizonShown = false;
  private key = '';
  /** the family as last drawn (its own samples and the lobe's model): n does not move it */
  private familyKey = '';

  constructor() {
    this.plot = new Plot({ name: 'falloff', title: 'The specular lobe against φ, the angle between v and r', width: 480, height: 280, x: { domain: [-90, 90], label: 'φ (degrees between v and r)', ticks: [-90, -60, -30, 0, 30, 60, 90] }, y: LIN_Y });
  }

  update(s: PhongState): void {
    const half = Math.min(90, halfMaxAngleOf(s.model, s.n));
    const span = s.zoom ? Math.min(90, Math.max(4 * half, 1e-3)) : 90;
    const key = `${span}|${s.logy}`;
    const p = this.plot;
    if (key !== this.key) {
      this.key = key;
      p.setAxis('x', s.zoom ? { domain: [-span, span], label: `φ (degrees between v and r), zoomed to ±${formatNumber(span)}°`, format: (x) => formatNumber(x, 3) } : { domain: [-90, 90], label: 'φ (degrees between v and r)', ticks: [-90, -60, -30, 0, 30, 60, 90] });
      p.setAxis('y', s.logy ? LOG_Y : LIN_Y);
    }
    const curve = (n: number, model = s.model) => samplePeaked((x) => lobeOf(model, x, n), -span, span, { peak: 0, width: Math.min(90, halfMaxAngleOf(model, n)) });
    // the grey family depends on the axes and the model only: sampled again (seven curves, and
    // the plot's comparison of each with what it drew) only when they change, not for each n
    const familyKey = `${key}|${s.model}`;
    if (familyKey !== this.familyKey) {
      this.familyKey = familyKey;
      FAMILY.forEach((n, i) => p.line(`family${i}`, curve(n), { stroke: '#9aa3b2', 'stroke-width': 1, 'data-n': n }));
    }
    if (s.model === 'phong') {
      const m = blinnMatchingExponent(s.n);
      p.line('other', curve(m, 'blinn'), { stroke: '#b35900', 'stroke-width': 1.5, 'stroke-dasharray': '6 4', 'data-n': m });
      // where the two still differ: Blinn-Phong's tails are wider (on the log axis they dominate)
      const w = Math.min(90, halfMaxAngleOf('phong', s.n));
      p.line('difference', samplePeaked((x) => lobeOf('blinn', x, m) - lobeOf('phong', x, s.n), -span, span, { peak: 0, width: w }), { stroke: '#b35900', 'stroke-width': 1, 'stroke-opacity': 0.7 });
    } else {
      p.remove('difference');
      p.line('other', curve(s.n, 'phong'), { stroke: '#7b2d8e', 'stroke-width': 1.5, 'stroke-dasharray': '6 4', 'data-n': s.n });
    }
    const main = curve(s.n);
    p.line('current', main, { stroke: '#0b5cad', 'stroke-width': 3, 'data-n': s.n, 'data-samples': main.length });
    if (s.precision === 'mediump') {
      // what the fp16 shader computes with pow: the base rounded to a half float first, so it steps
      const base = (x: number): number => Math.cos(((s.model === 'phong' ? x : x / 2) * Math.PI) / 180);
      const pts = samplePeaked((x) => specularLobeHalf(base(x), s.n), -span, span, { peak: 0, width: Math.max(half, s.zoom ? span / 4 : 3), perWidth: 120 });
      p.line('fp16', pts, { stroke: '#c0392b', 'stroke-width': 1.5 });
    } else p.remove('fp16');
    p.hline('halfline', 0.5, { 'stroke-dasharray': '2 3' });
    if (half < 90) {
      // labelled on the left line, where the text has room up to the plot's right edge
      p.vline('halfmax', half);
      p.vline('halfmin', -half, `half max ±${formatNumber(half, 3)}°`);
    } else {
      p.remove('halfmax');
      p.remove('halfmin');
    }
    // beyond φ = 90° − θ the viewer is below the surface: the lobe is still drawn (it is the
    // formula), but nothing reaches a viewer there, so the viewer's point drops to 0
    const horizon = 90 - s.theta;
    this.horizonShown = horizon < span;
    if (this.horizonShown) p.vline('horizon', horizon, 'horizon'); // one word: the caption says what it means (a longer label ran past a narrow column)
    else p.remove('horizon');
    const seen = viewerAbove(s.theta, s.phi);
    p.point('current-point', Math.max(-span, Math.min(span, s.phi)), seen ? lobeOf(s.model, s.phi, s.n) : 0, seen ? '' : 'viewer below: 0', { fill: '#b35900', r: 5 });
  }
}
