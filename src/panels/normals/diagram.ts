import type { Vec3 } from '../../model/vec.ts';
import { FigureText } from '../../plot/figure-text.ts';
import { h, svg } from '../../ui/dom.ts';
import { ROLE_COLOURS } from '../../ui/palette.ts';
import type { computed, NormalsState } from './model.ts';
import { order } from './model.ts';

const W = 420, H = 420, S = 11; // viewBox, and pixels per unit
/** Oblique projection of the diagram: x right, y up, z toward the viewer drawn down-left. */
function project(p: Vec3): [number, number] {
  return [W / 2 + (p[0] - 0.4 * p[2]) * S, H / 2 - (p[1] - 0.3 * p[2]) * S];
}

/**
 * The triangle whose three points form two vectors (slides 108–110): its points (drag them: x and y change, z stays; or focus one
 * and use the arrow keys), the two edge vectors from the first point sent, and their cross
 * product from the centroid. The fill says which side faces the eye (on +z).
 */
export class TriangleDiagram {
  readonly element: HTMLElement;
  private root: SVGSVGElement;
  private fill: SVGPolygonElement;
  private arrows: SVGGElement;
  private handles: SVGGElement[] = [];
  private caption: HTMLElement;
  private text: FigureText;

  constructor(onMove: (name: 'p0' | 'p1' | 'p2', p: Vec3) => void, current: () => NormalsState) {
    this.root = svg('svg', { 'data-plot': 'triangle', class: 'plot', viewBox: `0 0 ${W} ${H}`, width: W, height: H, role: 'group', 'aria-label': 'The triangle, its edge vectors and their cross product' });
    this.text = new FigureText(this.root);
    const defs = svg('defs', {}, svg('marker', { id: 'nrm-arrow', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 7, markerHeight: 7, orient: 'auto-start-reverse' }, svg('path', { d: 'M0,0 L10,5 L0,10 z', fill: 'context-stroke' })));
    const axes = svg('g', { stroke: '#999', 'stroke-width': 1 });
    for (const [a, label] of [[[8, 0, 0], 'x'], [[0, 8, 0], 'y'], [[0, 0, 8], 'z (toward the eye)']] as const) {
      const [x0, y0] = project([0, 0, 0]), [x1, y1] = project(a as Vec3);
      axes.append(svg('line', { x1: x0, y1: y0, x2: x1, y2: y1, 'stroke-dasharray': '3 3' }), svg('text', { x: x1 + 4, y: y1 - 4, fill: '#777', stroke: 'none', 'font-size': 13, 'data-priority': 5, 'data-place': 'ne e n s' }, label));
    }
    this.fill = svg('polygon', { 'stroke-width': 2, stroke: '#555' });
    this.arrows = svg('g');
    this.root.append(defs, axes, this.fill, this.arrows);
    (['p0', 'p1', 'p2'] as const).forEach((name, i) => {
      const g = svg('g', { class: 'handle', tabindex: 0, role: 'slider', 'aria-label': `Vertex ${name} (drag, or arrow keys; Shift for fine steps)` }, svg('circle', { r: 11, fill: '#ffb000', stroke: '#7a4a00', 'stroke-width': 2 }), svg('text', { 'text-anchor': 'middle', dy: -15, 'font-size': 14, 'data-priority': 30, 'data-place': 'n s e w' }, name));
      let dragging = false;
      g.addEventListener('pointerdown', (e) => {
        dragging = true;
        g.setPointerCapture(e.pointerId);
        e.preventDefault();
      });
      g.addEventListener('pointermove', (e) => {
        if (!dragging) return;
        // client pixels to the diagram's coordinates (the viewBox follows the triangle)
        const m = this.root.getScreenCTM();
        if (!m) return;
        const pt = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
        const sx = pt.x, sy = pt.y;
        const p = current().p[i]!;
        const clamp = (x: number): number => Math.round(Math.min(12, Math.max(-12, x)) * 4) / 4;
        onMove(name, [clamp((sx - W / 2) / S + 0.4 * p[2]), clamp((H / 2 - sy) / S + 0.3 * p[2]), p[2]]);
      });
      const end = (): void => {
        dragging = false;
      };
      g.addEventListener('pointerup', end);
      g.addEventListener('pointercancel', end);
      g.addEventListener('keydown', (e) => {
        const d: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
        const k = d[e.key];
        if (!k) return;
        e.preventDefault();
        const step = e.shiftKey ? 0.25 : 1;
        const p = current().p[i]!;
        const c = (x: number): number => Math.min(12, Math.max(-12, x));
        onMove(name, [c(p[0] + k[0] * step), c(p[1] + k[1] * step), p[2]]);
      });
      this.handles.push(g);
      this.root.append(g);
    });
    this.caption = h('figcaption');
    this.element = h('figure', { class: 'diagram' }, this.root, this.caption);
  }

  update(s: NormalsState, c: ReturnType<typeof computed>): void {
    const o = order(s);
    const q = o.map(({ index }) => s.p[index]!);
    this.fill.setAttribute('points', q.map((p) => project(p).join(',')).join(' '));
    const front = c.facing === 'front';
    this.fill.setAttribute('fill', front ? 'rgba(0, 158, 115, 0.35)' : 'rgba(120, 120, 120, 0.25)');
    this.fill.setAttribute('stroke-dasharray', front ? '' : '6 4');
    this.handles.forEach((g, i) => {
      const [x, y] = project(s.p[i]!);
      g.setAttribute('transform', `translate(${x.toFixed(2)},${y.toFixed(2)})`);
      const k = o.findIndex((e) => e.index === i);
      g.querySelector('text')!.textContent = `p${i} (${k + 1}.)`;
      g.setAttribute('aria-valuetext', `p${i} = ${s.p[i]!.join(', ')}`);
    });
    this.arrows.replaceChildren();
    const arrow = (from: Vec3, to: Vec3, colour: string, label: string): void => {
      const [x0, y0] = project(from), [x1, y1] = project(to);
      this.arrows.append(svg('line', { x1: x0, y1: y0, x2: x1, y2: y1, stroke: colour, 'stroke-width': 3, 'marker-end': 'url(#nrm-arrow)' }), svg('text', { x: x1 + 6, y: y1 + 4, fill: colour, 'font-size': 16, 'paint-order': 'stroke', stroke: '#fff', 'stroke-width': 3, 'data-priority': 40, 'data-anchor': `${x1.toFixed(2)} ${y1.toFixed(2)}`, 'data-place': 'e w n s ne se' }, label));
    };
    const a = q[0]!;
    arrow(a, q[1]!, ROLE_COLOURS.light, 'u');
    arrow(a, q[2]!, ROLE_COLOURS.view, 'v');
    const centroid: Vec3 = [(q[0]![0] + q[1]![0] + q[2]![0]) / 3, (q[0]![1] + q[1]![1] + q[2]![1]) / 3, (q[0]![2] + q[1]![2] + q[2]![2]) / 3];
    const L = 5; // the unit normal drawn 5 units long
    arrow(centroid, [centroid[0] + L * c.unit[0], centroid[1] + L * c.unit[1], centroid[2] + L * c.unit[2]], ROLE_COLOURS.normal, 'n');
    // fit the view to the triangle, the origin and the normal's tip, with a margin for labels
    const pts = [...q, [0, 0, 0] as Vec3, [centroid[0] + L * c.unit[0], centroid[1] + L * c.unit[1], centroid[2] + L * c.unit[2]] as Vec3].map(project);
    const x0 = Math.min(...pts.map((p) => p[0])) - 50, x1 = Math.max(...pts.map((p) => p[0])) + 50;
    const y0 = Math.min(...pts.map((p) => p[1])) - 50, y1 = Math.max(...pts.map((p) => p[1])) + 50;
    const side = Math.max(x1 - x0, y1 - y0, 120);
    this.root.setAttribute('viewBox', `${((x0 + x1 - side) / 2).toFixed(1)} ${((y0 + y1 - side) / 2).toFixed(1)} ${side.toFixed(1)} ${side.toFixed(1)}`);
    this.caption.textContent = c.facing === 'edge-on'
      ? 'The triangle is seen exactly edge-on (or its points are collinear): n·e = 0, neither side faces the eye.'
      : `Sent in the order ${o.map((e) => e.name).join(', ')}, which runs ${front ? 'counter-clockwise' : 'clockwise'} on the screen. The normal points ${front ? 'toward the eye: the front face, drawn' : 'away from the eye: the back face, which back-face culling drops'}. Swap the order and the cross product changes sign.`;
    this.text.refresh(); // the one text scale, and no label on another
  }
}
