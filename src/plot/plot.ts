import { svg } from '../ui/dom.ts';
import { formatNumber } from '../ui/format.ts';
import { linearScale, logScale, niceTicks, type Scale } from './scale.ts';

export interface AxisOptions {
  domain: readonly [number, number];
  label: string;
  ticks?: readonly number[];
  log?: boolean;
  format?: (x: number) => string;
}

export interface PlotOptions {
  /** becomes data-plot */
  name: string;
  /** accessible title */
  title: string;
  width?: number;
  height?: number;
  x: AxisOptions;
  y: AxisOptions;
}

const M = { top: 12, right: 16, bottom: 40, left: 52 };

/**
 * An SVG plot with axes: crisp on a projector, inspectable, accessible. Layers are addressed by
 * id and updated in place, so redrawing a curve does not rebuild the plot.
 */
export class Plot {
  readonly element: SVGSVGElement;
  x: Scale;
  y: Scale;
  private layers = new Map<string, SVGElement>();
  private axes: SVGGElement;
  private content: SVGGElement;
  readonly width: number;
  readonly height: number;

  constructor(private o: PlotOptions) {
    this.width = o.width ?? 480;
    this.height = o.height ?? 280;
    this.element = svg('svg', { 'data-plot': o.name, class: 'plot', viewBox: `0 0 ${this.width} ${this.height}`, width: this.width, height: this.height, role: 'img', 'aria-label': o.title });
    this.element.append(svg('title', {}, o.title));
    this.axes = svg('g', { class: 'axis' });
    const clipId = `clip-${o.name}-${Math.random().toString(36).slice(2, 8)}`;
    const clip = svg('clipPath', { id: clipId }, svg('rect', { x: M.left, y: M.top - 2, width: this.width - M.left - M.right, height: this.height - M.top - M.bottom + 4 }));
    this.content = svg('g', { 'clip-path': `url(#${clipId})` });
    this.element.append(svg('defs', {}, clip), this.axes, this.content);
    this.x = this.makeScale(o.x, [M.left, this.width - M.right]);
    this.y = this.makeScale(o.y, [this.height - M.bottom, M.top]);
    this.drawAxes();
  }

  private makeScale(a: AxisOptions, range: [number, number]): Scale {
    return a.log ? logScale(a.domain, range) : linearScale(a.domain, range);
  }

  /** Change an axis (e.g. switch y to logarithmic) and redraw the axes. */
  setAxis(which: 'x' | 'y', a: AxisOptions): void {
    this.o = { ...this.o, [which]: a };
    if (which === 'x') this.x = this.makeScale(a, [M.left, this.width - M.right]);
    else this.y = this.makeScale(a, [this.height - M.bottom, M.top]);
    this.drawAxes();
  }

  private drawAxes(): void {
    const { x, y } = this;
    const g = this.axes;
    g.replaceChildren();
    const x0 = M.left, x1 = this.width - M.right, y0 = this.height - M.bottom, y1 = M.top;
    g.append(svg('rect', { x: x0, y: y1, width: x1 - x0, height: y0 - y1, fill: 'none', stroke: '#8a8f99' }));
    const fx = this.o.x.format ?? ((v: number) => formatNumber(v));
    const fy = this.o.y.format ?? ((v: number) => formatNumber(v));
    const xt = this.o.x.ticks ?? (this.o.x.log ? decades(this.o.x.domain) : niceTicks(...this.o.x.domain, 6));
    const yt = this.o.y.ticks ?? (this.o.y.log ? decades(this.o.y.domain) : niceTicks(...this.o.y.domain, 5));
    for (const t of xt) {
      const px = x(t);
      g.append(svg('line', { x1: px, x2: px, y1: y0, y2: y1, stroke: '#e3e5e8' }), svg('text', { x: px, y: y0 + 16, 'text-anchor': 'middle' }, fx(t)));
    }
    for (const t of yt) {
      const py = y(t);
      g.append(svg('line', { x1: x0, x2: x1, y1: py, y2: py, stroke: '#e3e5e8' }), svg('text', { x: x0 - 6, y: py + 4, 'text-anchor': 'end' }, fy(t)));
    }
    g.append(svg('text', { x: (x0 + x1) / 2, y: this.height - 6, 'text-anchor': 'middle' }, this.o.x.label));
    g.append(svg('text', { x: 12, y: (y0 + y1) / 2, 'text-anchor': 'middle', transform: `rotate(-90 12 ${(y0 + y1) / 2})` }, this.o.y.label));
  }

  private layer<K extends keyof SVGElementTagNameMap>(id: string, tag: K): SVGElementTagNameMap[K] {
    let e = this.layers.get(id);
    if (!e || e.tagName !== tag) {
      e?.remove();
      e = svg(tag, { 'data-layer': id });
      this.layers.set(id, e);
      this.content.append(e);
    }
    return e as SVGElementTagNameMap[K];
  }

  /** A polyline through data points (non-finite points break the line). */
  line(id: string, points: ReadonlyArray<readonly [number, number]>, attrs: Record<string, string | number> = {}): void {
    const p = this.layer(id, 'path');
    let d = '';
    let pen = false;
    for (const [a, b] of points) {
      const px = this.x(a), py = this.y(b);
      if (!Number.isFinite(px) || !Number.isFinite(py)) {
        pen = false;
        continue;
      }
      d += `${pen ? 'L' : 'M'}${px.toFixed(2)},${py.toFixed(2)}`;
      pen = true;
    }
    p.setAttribute('d', d);
    p.setAttribute('fill', 'none');
    p.setAttribute('stroke', '#333');
    p.setAttribute('stroke-width', '2');
    for (const [k, v] of Object.entries(attrs)) p.setAttribute(k, String(v));
  }

  /** A labelled point. */
  point(id: string, x: number, y: number, label = '', attrs: Record<string, string | number> = {}): void {
    const g = this.layer(id, 'g');
    g.replaceChildren(svg('circle', { cx: this.x(x), cy: this.y(y), r: 4, fill: '#333', ...attrs }));
    if (label) g.append(svg('text', { x: this.x(x) + 6, y: this.y(y) - 6 }, label));
  }

  /** A vertical line at x with an optional label. */
  vline(id: string, x: number, label = '', attrs: Record<string, string | number> = {}): void {
    const g = this.layer(id, 'g');
    const px = this.x(x);
    g.replaceChildren(svg('line', { x1: px, x2: px, y1: this.y.range[0], y2: this.y.range[1], stroke: '#b35900', 'stroke-dasharray': '4 3', ...attrs }));
    if (label) g.append(svg('text', { x: px + 4, y: this.y.range[1] + 12 }, label));
  }

  /** A horizontal line at y. */
  hline(id: string, y: number, attrs: Record<string, string | number> = {}): void {
    const g = this.layer(id, 'line');
    const py = this.y(y);
    for (const [k, v] of Object.entries({ x1: this.x.range[0], x2: this.x.range[1], y1: py, y2: py, stroke: '#8a8f99', ...attrs })) g.setAttribute(k, String(v));
  }

  remove(id: string): void {
    this.layers.get(id)?.remove();
    this.layers.delete(id);
  }
}

function decades([a, b]: readonly [number, number]): number[] {
  const out: number[] = [];
  for (let k = Math.ceil(Math.log10(a)); k <= Math.floor(Math.log10(b)); k++) out.push(Math.pow(10, k));
  return out;
}
