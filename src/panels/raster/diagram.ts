import { encodeColour } from '../../model/encode.ts';
import type { Point, Triple } from '../../model/raster.ts';
import { FigureText } from '../../plot/figure-text.ts';
import { svg } from '../../ui/dom.ts';
import type { RasterResult, RasterState } from './model.ts';
import { GRID } from './schema.ts';

/** Diagram units per pixel of the grid (the grid is drawn large: one pixel is a 30-unit cell). */
const U = 30;
const MARGIN = 22;
const f2 = (x: number): string => x.toFixed(2);
const css = (c: Triple, gamma: boolean): string => {
  const [r, g, b] = encodeColour([c[0], c[1], c[2]], { gamma });
  return `rgb(${Math.round(r * 255)}, ${Math.round(g * 255)}, ${Math.round(b * 255)})`;
};

export type HandleName = 'p' | 'p1' | 'p2' | 'p3';

/**
 * The pixel grid (slides 12–16): each cell one pixel, its centre dotted; the bounding box the
 * loop visits; the pixels the triangle covers filled with their interpolated colour; the three
 * sub-triangles whose areas are α, β, γ; the scanline through p with its two edge points.
 * The vertices and p are handles: drag them, or focus one and use the arrow keys.
 */
export class RasterDiagram {
  readonly element: SVGSVGElement;
  /** the one text scale, and no label on another (p on a vertex: their names would coincide) */
  private text: FigureText;
  private cells: SVGRectElement[] = [];
  private box: SVGRectElement;
  private current: SVGRectElement;
  private subs: SVGPolygonElement[];
  private subLabels: SVGTextElement[];
  private triangle: SVGPolygonElement;
  private scanline: SVGLineElement;
  private span: SVGLineElement;
  private edgeDots: SVGCircleElement[];
  private handles: Record<HandleName, SVGGElement>;
  private state: RasterState | null = null;
  private result: RasterResult | null = null;
  private gamma = false;

  constructor(private readonly onMove: (name: HandleName, at: Point) => void) {
    const W = GRID.width * U, H = GRID.height * U;
    this.element = svg('svg', { 'data-plot': 'pixels', class: 'plot raster-diagram', viewBox: `${-MARGIN} ${-MARGIN} ${W + 2 * MARGIN} ${H + 2 * MARGIN}`, role: 'group', 'aria-roledescription': 'diagram', 'aria-label': `A ${GRID.width} by ${GRID.height} pixel grid with the triangle p1 p2 p3 and the point p. Tab to a handle and use the arrow keys to move it.` });
    this.text = new FigureText(this.element);
    const grid = svg('g', { class: 'cells' });
    for (let y = 0; y < GRID.height; y++) {
      for (let x = 0; x < GRID.width; x++) {
        const cell = svg('rect', { x: x * U, y: y * U, width: U, height: U, fill: '#ffffff', stroke: '#d5d8de', 'stroke-width': 1 });
        this.cells.push(cell);
        grid.append(cell);
      }
    }
    const centres = svg('g', { class: 'centres', fill: '#9aa0a8' });
    for (let y = 0; y < GRID.height; y++) for (let x = 0; x < GRID.width; x++) centres.append(svg('circle', { cx: (x + 0.5) * U, cy: (y + 0.5) * U, r: 1.6 }));
    this.box = svg('rect', { fill: 'none', stroke: '#b35900', 'stroke-width': 2.5, 'stroke-dasharray': '8 5' });
    this.current = svg('rect', { fill: 'none', stroke: '#111', 'stroke-width': 4, visibility: 'hidden' });
    this.subs = [0, 1, 2].map(() => svg('polygon', { 'fill-opacity': 0.12, stroke: '#333', 'stroke-width': 1, 'stroke-dasharray': '3 3' }));
    this.subLabels = ['A_P1', 'A_P2', 'A_P3'].map(() => svg('text', { 'font-size': 15, 'font-weight': 700, 'text-anchor': 'middle', 'dominant-baseline': 'middle', fill: '#222', stroke: '#fff', 'stroke-width': 3, 'paint-order': 'stroke' }));
    this.triangle = svg('polygon', { fill: 'none', stroke: '#111', 'stroke-width': 2.5, 'stroke-linejoin': 'round' });
    this.scanline = svg('line', { stroke: '#0b5cad', 'stroke-width': 1.5, 'stroke-dasharray': '6 4' });
    this.span = svg('line', { stroke: '#0b5cad', 'stroke-width': 4, 'stroke-linecap': 'round' });
    this.edgeDots = [0, 1].map(() => svg('circle', { r: 6, fill: '#fff', stroke: '#0b5cad', 'stroke-width': 3 }));
    const handle = (name: HandleName, label: string): SVGGElement => {
      const g = svg('g', { class: 'handle', tabindex: 0, role: 'slider', 'aria-label': `${label}: arrow keys move it by a quarter pixel, with Shift by one pixel`, 'data-handle': name });
      g.append(svg('circle', { r: 16, fill: 'transparent' }), svg('circle', { class: 'dot', r: name === 'p' ? 7 : 9, stroke: '#111', 'stroke-width': 2.5, fill: name === 'p' ? '#fff' : '#888' }), svg('text', { x: 14, y: -12, 'font-size': 17, 'font-weight': 700, fill: '#111', stroke: '#fff', 'stroke-width': 3.5, 'paint-order': 'stroke', 'data-priority': name === 'p' ? 20 : 30 }, label));
      this.drag(g, name);
      return g;
    };
    this.handles = { p1: handle('p1', 'p1'), p2: handle('p2', 'p2'), p3: handle('p3', 'p3'), p: handle('p', 'p') };
    this.element.append(svg('title', {}, 'Pixel grid: the triangle, its covered pixels and the barycentric construction'), grid, centres, this.box, ...this.subs, this.triangle, this.scanline, this.span, ...this.edgeDots, ...this.subLabels, this.current, this.handles.p1, this.handles.p2, this.handles.p3, this.handles.p);
  }

  private drag(g: SVGGElement, name: HandleName): void {
    let active = false;
    const to = (e: PointerEvent): void => {
      const m = this.element.getScreenCTM();
      if (!m) return;
      const q = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
      const snap = (v: number, max: number): number => Math.min(max, Math.max(0, Math.round((v / U) * 4) / 4));
      this.onMove(name, [snap(q.x, 24), snap(q.y, 24)]);
    };
    g.addEventListener('pointerdown', (e) => {
      active = true;
      g.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    g.addEventListener('pointermove', (e) => active && to(e));
    g.addEventListener('pointerup', () => (active = false));
    g.addEventListener('pointercancel', () => (active = false));
    g.addEventListener('keydown', (e) => {
      const s = this.state;
      if (!s) return;
      const d = e.shiftKey ? 1 : 0.25;
      const at = name === 'p' ? s.p : s.verts[Number(name[1]) - 1]!;
      const by: Record<string, [number, number]> = { ArrowLeft: [-d, 0], ArrowRight: [d, 0], ArrowUp: [0, -d], ArrowDown: [0, d] };
      const step = by[e.key];
      if (!step) return;
      e.preventDefault();
      this.onMove(name, [Math.min(24, Math.max(0, at[0] + step[0])), Math.min(24, Math.max(0, at[1] + step[1]))]);
    });
  }

  /** Show the state; `upTo` (the animation) shows only the first upTo pixels of the loop as visited. */
  update(s: RasterState, r: RasterResult, gamma: boolean, upTo: number | null = null): void {
    this.state = s;
    this.result = r;
    this.gamma = gamma;
    // a vertex off the grid (y up to 24) widens the picture rather than leaving the handle out of reach
    const xs = [0, GRID.width, ...s.verts.map((v) => v[0]), s.p[0]], ys = [0, GRID.height, ...s.verts.map((v) => v[1]), s.p[1]];
    const x0 = Math.min(...xs) * U - MARGIN, y0 = Math.min(...ys) * U - MARGIN;
    this.element.setAttribute('viewBox', `${f2(x0)} ${f2(y0)} ${f2(Math.max(...xs) * U + MARGIN - x0)} ${f2(Math.max(...ys) * U + MARGIN - y0)}`);
    this.showPixels(upTo);
    const { box } = r.cover;
    const empty = box.x0 > box.x1 || box.y0 > box.y1;
    this.box.setAttribute('visibility', empty ? 'hidden' : 'visible');
    if (!empty) {
      this.box.setAttribute('x', String(box.x0 * U));
      this.box.setAttribute('y', String(box.y0 * U));
      this.box.setAttribute('width', String((box.x1 - box.x0 + 1) * U));
      this.box.setAttribute('height', String((box.y1 - box.y0 + 1) * U));
    }
    const pts = (...q: Point[]): string => q.map((v) => `${f2(v[0] * U)},${f2(v[1] * U)}`).join(' ');
    const [a, b, c] = s.verts;
    this.triangle.setAttribute('points', pts(a, b, c));
    // A_Pk: the triangle with p in place of pk, tinted with ck
    const sub: [Point, Point, Point][] = [[s.p, b, c], [a, s.p, c], [a, b, s.p]];
    sub.forEach((t, k) => {
      this.subs[k]!.setAttribute('points', pts(...t));
      this.subs[k]!.setAttribute('fill', css(s.colours[k]!, gamma));
      const cx = (t[0][0] + t[1][0] + t[2][0]) / 3, cy = (t[0][1] + t[1][1] + t[2][1]) / 3;
      const label = this.subLabels[k]!;
      label.setAttribute('x', f2(cx * U));
      label.setAttribute('y', f2(cy * U));
      const w = [r.bary.alpha, r.bary.beta, r.bary.gamma][k]!;
      label.textContent = `${['α', 'β', 'γ'][k]} = ${w.toFixed(2).replace('-', '−')}`;
    });
    const x1 = Math.min(...xs) * U - MARGIN, x2 = Math.max(...xs) * U + MARGIN;
    this.scanline.setAttribute('x1', f2(x1));
    this.scanline.setAttribute('x2', f2(x2));
    this.scanline.setAttribute('y1', f2(s.p[1] * U));
    this.scanline.setAttribute('y2', f2(s.p[1] * U));
    const scan = r.scan;
    for (const e of [this.span, ...this.edgeDots]) e.setAttribute('visibility', scan ? 'visible' : 'hidden');
    if (scan) {
      this.span.setAttribute('x1', f2(scan.left.x * U));
      this.span.setAttribute('x2', f2(scan.right.x * U));
      this.span.setAttribute('y1', f2(s.p[1] * U));
      this.span.setAttribute('y2', f2(s.p[1] * U));
      [scan.left, scan.right].forEach((e, k) => {
        this.edgeDots[k]!.setAttribute('cx', f2(e.x * U));
        this.edgeDots[k]!.setAttribute('cy', f2(s.p[1] * U));
        this.edgeDots[k]!.setAttribute('fill', css(e.value, gamma));
      });
    }
    const place = (name: HandleName, at: Point, colour?: Triple): void => {
      const g = this.handles[name];
      g.setAttribute('transform', `translate(${f2(at[0] * U)} ${f2(at[1] * U)})`);
      g.setAttribute('aria-valuetext', `(${at[0]}, ${at[1]})`);
      if (colour) g.querySelector('.dot')!.setAttribute('fill', css(colour, gamma));
    };
    place('p1', a, s.colours[0]);
    place('p2', b, s.colours[1]);
    place('p3', c, s.colours[2]);
    place('p', s.p, r.colour.map((v) => Math.min(1, Math.max(0, v))) as unknown as Triple);
    this.text.refresh();
  }

  /** Fill the covered pixels of the loop's first `upTo` steps (all of them when null); mark the current one. */
  showPixels(upTo: number | null): void {
    const r = this.result;
    if (!r) return;
    for (const cell of this.cells) cell.setAttribute('fill', '#ffffff');
    const n = upTo === null ? r.cover.pixels.length : Math.min(upTo, r.cover.pixels.length);
    for (let i = 0; i < n; i++) {
      const q = r.cover.pixels[i]!;
      const cell = this.cells[q.y * GRID.width + q.x]!;
      cell.setAttribute('fill', q.covered ? css(r.pixelColour(q.x, q.y), this.gamma) : '#eceef1');
    }
    const at = upTo !== null && n > 0 ? r.cover.pixels[n - 1] : undefined;
    this.current.setAttribute('visibility', at ? 'visible' : 'hidden');
    if (at) {
      this.current.setAttribute('x', String(at.x * U));
      this.current.setAttribute('y', String(at.y * U));
      this.current.setAttribute('width', String(U));
      this.current.setAttribute('height', String(U));
    }
  }
}
