import { halfMaxAngleOf } from '../../model/phong.ts';
import { FigureText } from '../../plot/figure-text.ts';
import { polarPath, polarPoint } from '../../plot/polar.ts';
import { samplePeaked } from '../../plot/sample.ts';
import { svg } from '../../ui/dom.ts';
import { intensityParts, SLIDE74_INCIDENCE, type IntensityParts, type PhongState } from './model.ts';

const CW = 112, CH = 78, LEFT = 56, TOP = 22;
const COLUMNS: ReadonlyArray<[keyof IntensityParts, string, string]> = [
  ['ambient', 'ρ ambient', '#6b7280'],
  ['diffuse', 'ρ diffuse', '#1b7f3b'],
  ['specular', 'ρ specular', '#0b5cad'],
  ['total', 'ρ total', '#1b1f24'],
];

/**
 * Slide 74: polar plots of the reflected intensity against the viewing direction, for light at
 * incidence 60°, 25° and 0°. The slide labels its rows φ_i; that φ_i is the angle of incidence
 * (l from n, the θ of the other figures), not the φ between v and r of the falloff plot: ambient (a half circle k_a), diffuse (a half circle k_d cos θi),
 * specular (the lobe around r) and their sum. One scale for all twelve; curves beyond a cell
 * are clipped.
 */
export class IntensityPlots {
  readonly element: SVGSVGElement;
  private paths: SVGPathElement[][] = [];
  private scaleText: SVGTextElement;
  private text: FigureText;

  constructor() {
    const w = LEFT + CW * 4 + 8, hgt = TOP + CH * 3 + 22;
    this.element = svg('svg', { 'data-plot': 'intensity', class: 'plot', viewBox: `0 0 ${w} ${hgt}`, width: w, height: hgt, role: 'img', 'aria-label': 'Polar plots of ambient, diffuse, specular and total reflected intensity for incidence φi = 60°, 25° and 0°' });
    const clipBase = `cell-${Math.random().toString(36).slice(2, 8)}`;
    const defs = svg('defs');
    this.element.append(defs);
    // each column's header fits its cell (set smaller on a narrow stage column rather than hidden)
    COLUMNS.forEach(([, label], j) => this.element.append(svg('text', { x: LEFT + CW * j + CW / 2, y: 14, 'text-anchor': 'middle', 'data-fit-width': CW - 6 }, label)));
    SLIDE74_INCIDENCE.forEach((ti, i) => {
      const row: SVGPathElement[] = [];
      this.element.append(svg('text', { x: 4, y: TOP + CH * i + CH / 2 + 4, 'data-text': 'tick' }, `φi = ${ti}°`));
      COLUMNS.forEach(([, , colour], j) => {
        const x0 = LEFT + CW * j, y0 = TOP + CH * i;
        const id = `${clipBase}-${i}-${j}`;
        defs.append(svg('clipPath', { id }, svg('rect', { x: x0, y: y0, width: CW, height: CH })));
        const cx = x0 + CW / 2, cy = y0 + CH - 6;
        const [lx, ly] = polarPoint(-ti, 40, cx, cy);
        const [rx, ry] = polarPoint(ti, 40, cx, cy);
        const path = svg('path', { fill: colour, 'fill-opacity': 0.15, stroke: colour, 'stroke-width': 1.5, 'clip-path': `url(#${id})` });
        this.element.append(
          svg('rect', { x: x0 + 1, y: y0 + 1, width: CW - 2, height: CH - 2, fill: 'none', stroke: '#e3e5e8' }),
          svg('line', { x1: x0 + 6, x2: x0 + CW - 6, y1: cy, y2: cy, stroke: '#555' }),
          svg('line', { x1: cx, y1: cy, x2: lx, y2: ly, stroke: '#b35900', 'stroke-dasharray': '3 2' }),
          svg('line', { x1: cx, y1: cy, x2: rx, y2: ry, stroke: '#7b2d8e', 'stroke-dasharray': '1 2' }),
          path,
        );
        row.push(path);
      });
      this.paths.push(row);
    });
    this.scaleText = svg('text', { x: LEFT, y: TOP + CH * 3 + 16, 'data-text': 'tick' });
    this.element.append(this.scaleText);
    this.text = new FigureText(this.element);
  }

  update(s: PhongState): void {
    const width = Math.min(90, halfMaxAngleOf(s.model, s.n));
    const curves = SLIDE74_INCIDENCE.map((ti) => samplePeaked((a) => a, -90, 90, { peak: ti, width, perWidth: 12 }).map(([a]) => [a, intensityParts(s, ti, a)] as const));
    // one scale for every cell: the largest ambient + diffuse + k_s (an unnormalised peak)
    const full = Math.max(1e-6, s.ka + s.kd + s.ks);
    const scale = (CH - 12) / full;
    curves.forEach((pts, i) => {
      COLUMNS.forEach(([key], j) => {
        this.paths[i]![j]!.setAttribute('d', polarPath(pts.map(([a, p]) => [a, p[key]] as const), LEFT + CW * j + CW / 2, TOP + CH * i + CH - 6, scale, true));
      });
    });
    this.text.refresh();
    this.scaleText.textContent = `full height = k_a + k_d + k_s = ${+full.toPrecision(3)}${s.normalized ? ' (lobes run off)' : ''}`; // what is dashed: in the caption
  }
}
