import './plot.css';
import { svg } from '../ui/dom.ts';
import { formatNumber } from '../ui/format.ts';
import { DEFAULT_SIZES, FigureText, textSizes, type TextSizes } from './figure-text.ts';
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
  /** the size before layout, and the aspect ratio when the container sets no height */
  width?: number;
  height?: number;
  x: AxisOptions;
  y: AxisOptions;
}

/** The smallest margins: at the default text sizes a plot looks as it always did. */
const M = { top: 12, right: 16, bottom: 40, left: 52 };

/** Label priorities for the declutter: axes first, then the current state, then the rest. */
const PRIORITY = { title: 110, tick: 100, vline: 50 } as const;

type Attrs = Record<string, string | number>;

interface Layer {
  el: SVGElement;
  /** the arguments it was last drawn from, as JSON ('' draws again whatever comes) */
  args: string;
  /** draws the layer from its stored arguments at the current scales */
  draw(): void;
}

/**
 * An SVG plot with axes: crisp on a projector, inspectable, accessible. It follows its box: once
 * laid out, 1 viewBox unit is 1 CSS px, margins follow the text sizes (--tick-text,
 * --label-text), and every layer is redrawn from its stored arguments when the size changes.
 * Layers are addressed by id and updated in place, so redrawing a curve does not rebuild the plot.
 */
export class Plot {
  readonly element: SVGSVGElement;
  x!: Scale;
  y!: Scale;
  /** the current size in viewBox units (CSS px once laid out) */
  width: number;
  height: number;
  /** called after every relayout, for callers that draw into `element` themselves */
  onLayout: (() => void) | null = null;
  private layers = new Map<string, Layer>();
  private axes: SVGGElement;
  private content: SVGGElement;
  private clipRect: SVGRectElement;
  private text: FigureText;
  private sizes: TextSizes = DEFAULT_SIZES;
  private m = { ...M };

  constructor(private o: PlotOptions) {
    this.width = positive(o.width, 480);
    this.height = positive(o.height, 280);
    this.element = svg('svg', { 'data-plot': o.name, 'data-fluid': '', class: 'plot', viewBox: `0 0 ${this.width} ${this.height}`, width: this.width, height: this.height, role: 'img', 'aria-label': o.title });
    this.element.style.aspectRatio = `${this.width} / ${this.height}`; // CSSOM: allowed under a strict CSP
    this.element.style.setProperty('--plot-natural', `${this.width}px`); // the document layout keeps this width
    this.element.append(svg('title', {}, o.title));
    this.axes = svg('g', { class: 'axis' });
    const clipId = `clip-${o.name}-${Math.random().toString(36).slice(2, 8)}`;
    this.clipRect = svg('rect');
    this.content = svg('g', { 'clip-path': `url(#${clipId})` });
    this.element.append(svg('defs', {}, svg('clipPath', { id: clipId }, this.clipRect)), this.axes, this.content);
    this.text = new FigureText(this.element, (w, h) => this.resize(w, h));
    this.layout();
  }

  private makeScale(a: AxisOptions, range: [number, number]): Scale {
    return a.log ? logScale(a.domain, range) : linearScale(a.domain, range);
  }

  /** Change an axis (e.g. switch y to logarithmic) and redraw the axes and every layer. */
  setAxis(which: 'x' | 'y', a: AxisOptions): void {
    // the same axis again (a panel sets its axes on every change) lays nothing out again
    const old = this.o[which];
    if (old.format === a.format && JSON.stringify(old) === JSON.stringify(a)) return;
    this.o = { ...this.o, [which]: a };
    this.layout();
  }

  private resize(width: number, height: number): void {
    this.width = width;
    this.height = height;
    this.element.setAttribute('viewBox', `0 0 ${+width.toFixed(2)} ${+height.toFixed(2)}`);
    this.layout();
  }

  /** Margins from the text sizes, then scales, axes and every layer. */
  private layout(): void {
    this.sizes = textSizes(this.element);
    const { tick, label } = this.sizes;
    const yLabels = this.ticksOf('y').map(([, s]) => s);
    const xLabels = this.ticksOf('x').map(([, s]) => s);
    const yTickW = Math.max(0, ...yLabels.map((s) => this.textWidth(s, tick)));
    const lastX = xLabels[xLabels.length - 1] ?? '';
    this.m = {
      top: Math.max(M.top, Math.ceil(0.6 * tick)),
      right: Math.max(M.right, Math.ceil(this.textWidth(lastX, tick) / 2 + 4)),
      bottom: Math.max(M.bottom, Math.ceil(8 + 1.25 * tick + 1.2 * label)),
      left: Math.max(M.left, Math.ceil(labelX(label) + 0.25 * label + 10 + yTickW)),
    };
    const { top, right, bottom, left } = this.m;
    // never an inverted range: a box too small for its margins still draws, just cramped
    const x1 = Math.max(left + 1, this.width - right), y0 = Math.max(top + 1, this.height - bottom);
    this.x = this.makeScale(this.o.x, [left, x1]);
    this.y = this.makeScale(this.o.y, [y0, top]);
    for (const [k, v] of Object.entries({ x: left, y: top - 2, width: x1 - left, height: y0 - top + 4 })) this.clipRect.setAttribute(k, String(v));
    this.drawAxes();
    for (const l of this.layers.values()) l.draw();
    this.onLayout?.();
    this.text.refresh();
  }

  private ticksOf(which: 'x' | 'y'): Array<[number, string]> {
    const a = this.o[which];
    const f = a.format ?? ((v: number) => formatNumber(v));
    const t = a.ticks ?? (a.log ? decades(a.domain) : niceTicks(...a.domain, which === 'x' ? 6 : 5));
    return t.map((v) => [v, f(v)]);
  }

  /** Rendered width of a string: measured once laid out, estimated (0.6 em a character) before. */
  private textWidth(s: string, size: number): number {
    if (!s) return 0;
    if (this.element.isConnected) {
      const probe = svg('text', { 'data-text': 'tick' }, s);
      probe.style.fontSize = `${size}px`;
      this.axes.append(probe);
      const w = probe.getComputedTextLength();
      probe.remove();
      if (w > 0) return w;
    }
    return 0.6 * size * s.length;
  }

  private drawAxes(): void {
    const { x, y } = this;
    const { tick, label } = this.sizes;
    const g = this.axes;
    g.replaceChildren();
    const x0 = x.range[0], x1 = x.range[1], y0 = y.range[0], y1 = y.range[1];
    const tickText = (attrs: Attrs, s: string): SVGTextElement => svg('text', { ...attrs, 'data-text': 'tick', 'data-priority': PRIORITY.tick, 'data-place': '' }, s);
    g.append(svg('rect', { x: x0, y: y1, width: x1 - x0, height: y0 - y1, fill: 'none', stroke: '#8a8f99' }));
    for (const [t, s] of this.ticksOf('x')) {
      const px = x(t);
      if (!Number.isFinite(px)) continue;
      g.append(svg('line', { x1: px, x2: px, y1: y0, y2: y1, stroke: '#e3e5e8' }), tickText({ x: px, y: y0 + 4 + tick, 'text-anchor': 'middle' }, s));
    }
    for (const [t, s] of this.ticksOf('y')) {
      const py = y(t);
      if (!Number.isFinite(py)) continue;
      g.append(svg('line', { x1: x0, x2: x1, y1: py, y2: py, stroke: '#e3e5e8' }), tickText({ x: x0 - 6, y: py + tick / 3, 'text-anchor': 'end' }, s));
    }
    const title = { 'data-priority': PRIORITY.title, 'data-place': '', 'text-anchor': 'middle' };
    g.append(svg('text', { ...title, x: (x0 + x1) / 2, y: this.height - Math.max(6, 0.3 * label) }, this.o.x.label));
    const lx = labelX(label), ly = (y0 + y1) / 2;
    g.append(svg('text', { ...title, x: lx, y: ly, transform: `rotate(-90 ${lx} ${ly})` }, this.o.y.label));
  }

  /** The layer's element (created, or replaced if its tag changed), drawn now and on relayout. */
  /**
   * Draw layer `id` from `args`, or leave it as it is when it was last drawn from equal ones: a
   * panel sets every layer on every change, and most of them (a falloff curve while the
   * shininess moves) did not change; redrawing them cost DOM writes and a relabelling. Equal
   * as JSON, where NaN and ±Infinity are all null: each draws the same (nothing, or a break).
   */
  private layer<K extends keyof SVGElementTagNameMap>(id: string, tag: K, args: readonly unknown[], draw: (e: SVGElementTagNameMap[K]) => void): void {
    let l = this.layers.get(id);
    const key = JSON.stringify(args);
    if (l && l.el.tagName === tag && l.args === key) return;
    if (!l || l.el.tagName !== tag) {
      l?.el.remove();
      const el = svg(tag, { 'data-layer': id });
      this.content.append(el);
      l = { el, args: '', draw: () => {} };
      this.layers.set(id, l);
    }
    const el = l.el as SVGElementTagNameMap[K];
    l.args = key;
    l.draw = () => draw(el);
    l.draw();
    this.text.refresh();
  }

  /** A polyline through data points (non-finite points break the line). */
  line(id: string, points: ReadonlyArray<readonly [number, number]>, attrs: Attrs = {}): void {
    const pts = points.map(([a, b]) => [a, b] as const); // our own copy: the caller may reuse its arrays
    this.layer(id, 'path', [pts, attrs], (p) => {
      let d = '';
      let pen = false;
      for (const [a, b] of pts) {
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
    });
  }

  /**
   * A labelled point. Its circle and text are updated in place, so what a caller adds to the
   * layer's group (a title, listeners) survives a relayout.
   */
  point(id: string, x: number, y: number, label = '', attrs: Attrs = {}): void {
    this.layer(id, 'g', [x, y, label, attrs], (g) => {
      const cx = this.x(x), cy = this.y(y);
      const circle = part(g, 'circle');
      for (const [k, v] of Object.entries({ cx, cy, r: 4, fill: '#333', ...attrs })) circle.setAttribute(k, String(v));
      circle.setAttribute('data-obstacle', ''); // labels keep off the marks
      const old = g.querySelector(':scope > text[data-part]');
      if (!label || !Number.isFinite(cx) || !Number.isFinite(cy)) {
        old?.remove();
        return;
      }
      const t = part(g, 'text');
      const off = Math.max(6, 0.4 * this.sizes.tick);
      for (const [k, v] of Object.entries({ x: cx + off, y: cy - off, 'data-text': 'tick', 'data-anchor': `${cx.toFixed(2)} ${cy.toFixed(2)}` })) t.setAttribute(k, String(v));
      t.textContent = label;
    });
  }

  /**
   * A horizontal interval from x0 to x1 at height y (an interquartile bar on a time axis), with
   * end caps `cap` px tall so that a bar shorter than its point's mark still shows where it ends.
   */
  xInterval(id: string, x0: number, x1: number, y: number, attrs: Attrs = {}, cap = 10): void {
    this.layer(id, 'g', [x0, x1, y, attrs, cap], (g) => {
      const a = this.x(x0), b = this.x(x1), py = this.y(y);
      const line = (part: string, xa: number, xb: number, h: number): SVGLineElement => svg('line', { stroke: '#333', 'stroke-width': 2, ...attrs, ...(h ? { 'stroke-dasharray': 'none' } : {}), x1: xa, x2: xb, y1: py - h, y2: py + h, 'data-part': part });
      g.replaceChildren(...([a, b, py].every(Number.isFinite) ? [line('bar', a, b, 0), line('cap', a, a, cap / 2), line('cap', b, b, cap / 2)] : []));
    });
  }

  /** A vertical line at x with an optional label (beside the line, or on its other side). */
  vline(id: string, x: number, label = '', attrs: Attrs = {}): void {
    this.layer(id, 'g', [x, label, attrs], (g) => {
      const px = this.x(x);
      const top = this.y.range[1];
      g.replaceChildren(svg('line', { x1: px, x2: px, y1: this.y.range[0], y2: top, stroke: '#b35900', 'stroke-dasharray': '4 3', ...attrs }));
      if (!label || !Number.isFinite(px)) return;
      const size = this.sizes.label;
      const y = top + Math.max(12, Math.round(0.85 * size));
      g.append(svg('text', { x: px + 4, y, 'data-priority': PRIORITY.vline, 'data-anchor': `${px.toFixed(2)} ${(y - size * 0.35).toFixed(2)}`, 'data-place': 'w se sw' }, label));
    });
  }

  /** A horizontal line at y. */
  hline(id: string, y: number, attrs: Attrs = {}): void {
    this.layer(id, 'line', [y, attrs], (l) => {
      const py = this.y(y);
      for (const [k, v] of Object.entries({ x1: this.x.range[0], x2: this.x.range[1], y1: py, y2: py, stroke: '#8a8f99', ...attrs })) l.setAttribute(k, String(v));
    });
  }

  remove(id: string): void {
    this.layers.get(id)?.el.remove();
    this.layers.delete(id);
    this.text.refresh();
  }
}

/** The baseline of the rotated y-axis title: its glyphs stay inside the left edge. */
function labelX(label: number): number {
  return Math.max(12, Math.floor(0.86 * label));
}

function positive(v: number | undefined, fallback: number): number {
  return v !== undefined && v > 0 && Number.isFinite(v) ? v : fallback;
}

/** The child of `g` that a layer owns, marked data-part. */
function part<K extends 'circle' | 'text'>(g: SVGGElement, tag: K): SVGElementTagNameMap[K] {
  const e = g.querySelector<SVGElementTagNameMap[K]>(`:scope > ${tag}[data-part]`);
  if (e) return e;
  const n = svg(tag, { 'data-part': '' });
  if (tag === 'circle') g.prepend(n);
  else g.querySelector(':scope > circle[data-part]')?.after(n);
  return n;
}

function decades([a, b]: readonly [number, number]): number[] {
  const out: number[] = [];
  if (!(a > 0 && b > 0)) return out;
  for (let k = Math.ceil(Math.log10(a)); k <= Math.floor(Math.log10(b)); k++) out.push(Math.pow(10, k));
  return out;
}
