import { phongLobeAngle } from '../../model/phong.ts';
import { FigureText } from '../../plot/figure-text.ts';
import { polarPath, polarPoint } from '../../plot/polar.ts';
import { samplePeaked } from '../../plot/sample.ts';
import { h, svg } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import { blinnInPlane, viewerAbove, type PhongState } from './model.ts';
import { halfMaxAngleOf } from '../../model/phong.ts';

const W = 400, H = 300;
const O = { x: W / 2, y: 240 };
const U = 120; // length of a unit vector
const LOBE = 150; // radius of the lobe at value 1

type Pt = readonly [number, number];

function arrow(colour: string, width = 3): { g: SVGGElement; set(from: Pt, to: Pt, label: string): void } {
  const line = svg('line', { stroke: colour, 'stroke-width': width });
  const head = svg('polygon', { fill: colour });
  // a vector's name outranks the value label: it says what the arrow is
  const text = svg('text', { fill: colour, 'font-weight': 600, 'data-priority': 20 });
  const g = svg('g', {}, line, head, text);
  return {
    g,
    set(from, to, label) {
      line.setAttribute('x1', from[0].toFixed(2));
      line.setAttribute('y1', from[1].toFixed(2));
      line.setAttribute('x2', to[0].toFixed(2));
      line.setAttribute('y2', to[1].toFixed(2));
      const dx = to[0] - from[0], dy = to[1] - from[1];
      const len = Math.hypot(dx, dy) || 1;
      const ux = dx / len, uy = dy / len;
      const b: Pt = [to[0] - 12 * ux, to[1] - 12 * uy];
      head.setAttribute('points', `${to[0].toFixed(2)},${to[1].toFixed(2)} ${(b[0] - 5 * uy).toFixed(2)},${(b[1] + 5 * ux).toFixed(2)} ${(b[0] + 5 * uy).toFixed(2)},${(b[1] - 5 * ux).toFixed(2)}`);
      text.setAttribute('x', (to[0] + 8 * ux - 4).toFixed(2));
      text.setAttribute('y', (to[1] + 8 * uy + 4).toFixed(2));
      text.setAttribute('data-anchor', `${to[0].toFixed(2)} ${to[1].toFixed(2)}`);
      text.textContent = label;
    },
  };
}

/**
 * The plane of incidence (slides 60–63, after Brown's "Reflection 2D"): the surface, n, l at
 * incidence θ, its mirror direction r, the viewer v (drag it, or use the arrow keys) and the
 * lobe as a polar curve: around r for Phong; around n for Blinn-Phong, with h built from the
 * unit l and v and the normalisation of l + v drawn.
 */
export class ReflectionDiagram {
  readonly element: HTMLElement;
  private lobe: SVGPathElement;
  private nA = arrow('#1b7f3b');
  private lA = arrow('#b35900');
  private rA = arrow('#7b2d8e');
  private vA = arrow('#0b5cad');
  private sA = arrow('#8a8f99', 2);
  private hA = arrow('#c0392b');
  private para: SVGPathElement;
  private mark: SVGCircleElement;
  private markText: SVGTextElement;
  private handle: SVGGElement;
  private handleDot: SVGCircleElement;
  private caption: HTMLElement;
  private s: PhongState | null = null;
  private text: FigureText;

  constructor(private readonly onPhi: (phiDeg: number) => void) {
    const root = svg('svg', { 'data-plot': 'reflection', class: 'plot', viewBox: `0 0 ${W} ${H}`, width: W, height: H, role: 'group', 'aria-label': 'The plane of incidence: n, l, r, v and the specular lobe' });
    const surface = svg('g', {}, svg('rect', { x: 10, y: O.y, width: W - 20, height: 16, fill: '#d9d4c7' }), svg('line', { x1: 10, x2: W - 10, y1: O.y, y2: O.y, stroke: '#555', 'stroke-width': 2 }));
    this.lobe = svg('path', { 'data-layer': 'lobe', fill: '#0b5cad', 'fill-opacity': 0.12, stroke: '#0b5cad', 'stroke-width': 1.5 });
    this.para = svg('path', { fill: 'none', stroke: '#8a8f99', 'stroke-dasharray': '4 3' });
    this.mark = svg('circle', { r: 4, fill: '#0b5cad' });
    this.markText = svg('text', { fill: '#0b5cad', 'data-priority': 10 });
    this.handleDot = svg('circle', { r: 11, fill: '#9cc3ef', stroke: '#0b5cad', 'stroke-width': 2, 'data-obstacle': '' }); // labels keep off it: it hid the value (0.858 read as 358)
    this.handle = svg('g', { class: 'handle', tabindex: 0, role: 'slider', 'aria-label': 'Viewer direction v: its angle φ from r (drag, or use the arrow keys; Shift for fine steps)', 'aria-valuemin': -90, 'aria-valuemax': 90 }, this.handleDot);
    root.append(surface, this.lobe, this.para, this.sA.g, this.nA.g, this.lA.g, this.rA.g, this.hA.g, this.vA.g, this.mark, this.markText, this.handle);
    this.caption = h('figcaption');
    this.element = h('figure', { class: 'diagram' }, root, this.caption);
    this.text = new FigureText(root);

    let dragging = false;
    const phiAt = (e: PointerEvent): number => {
      const r = root.getBoundingClientRect();
      const x = ((e.clientX - r.left) / r.width) * W - O.x;
      const y = O.y - ((e.clientY - r.top) / r.height) * H;
      const alpha = (Math.atan2(x, y) * 180) / Math.PI;
      const phi = Math.round((alpha - (this.s?.theta ?? 0)) * 10) / 10;
      return Math.max(-90, Math.min(90, phi));
    };
    this.handle.addEventListener('pointerdown', (e) => {
      dragging = true;
      this.handle.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    this.handle.addEventListener('pointermove', (e) => {
      if (dragging) this.onPhi(phiAt(e));
    });
    const end = (): void => {
      dragging = false;
    };
    this.handle.addEventListener('pointerup', end);
    this.handle.addEventListener('pointercancel', end);
    this.handle.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 0.1 : 2;
      let p = this.s?.phi ?? 0;
      if (e.key === 'ArrowLeft' || e.key === 'ArrowDown') p -= step;
      else if (e.key === 'ArrowRight' || e.key === 'ArrowUp') p += step;
      else if (e.key === 'Home') p = 0;
      else return;
      e.preventDefault();
      this.onPhi(Math.max(-90, Math.min(90, Math.round(p * 10) / 10)));
    });
  }

  update(s: PhongState): void {
    this.s = s;
    const o: Pt = [O.x, O.y];
    const at = (a: number, len = U): Pt => polarPoint(a, len, O.x, O.y);
    const alphaV = s.theta + s.phi;
    this.nA.set(o, at(0), 'n');
    this.lA.set(o, at(-s.theta), 'l');
    this.rA.set(o, at(s.theta), 'r');
    this.vA.set(o, at(alphaV), 'v');
    const [hx, hy] = at(alphaV, U + 22);
    this.handleDot.setAttribute('cx', hx.toFixed(2));
    this.handleDot.setAttribute('cy', hy.toFixed(2));
    this.handle.setAttribute('aria-valuenow', String(s.phi));
    this.handle.setAttribute('aria-valuetext', `v is ${s.phi} degrees from r`);
    const width = Math.min(90, halfMaxAngleOf(s.model, s.n));
    let value: number;
    let markAngle: number;
    if (s.model === 'phong') {
      // only above the surface: a lobe under the ground would promise light to nobody
      const pts = samplePeaked((a) => phongLobeAngle(a - s.theta, s.n), s.theta - 90, Math.min(90, s.theta + 90), { peak: s.theta, width });
      this.lobe.setAttribute('d', polarPath(pts, O.x, O.y, LOBE, true));
      value = viewerAbove(s.theta, s.phi) ? phongLobeAngle(s.phi, s.n) : 0;
      markAngle = alphaV;
      this.sA.g.setAttribute('visibility', 'hidden');
      this.hA.g.setAttribute('visibility', 'hidden');
      this.para.setAttribute('visibility', 'hidden');
      this.caption.textContent = `Phong: the lobe (cos φ)^n is centred on the mirror direction r = 2n(n·l) − l. The viewer at φ = ${formatNumber(s.phi)}° from r sees ${formatNumber(value, 4)} of the peak. Drag v.`;
    } else {
      // Blinn-Phong: the lobe (cos β)^n of h's angle β from n, centred on n
      const pts = samplePeaked((b) => phongLobeAngle(b, s.n), -90, 90, { peak: 0, width: width / 2 });
      this.lobe.setAttribute('d', polarPath(pts, O.x, O.y, LOBE, true));
      const l = at(-s.theta), v = at(alphaV);
      const sx = l[0] + v[0] - O.x, sy = l[1] + v[1] - O.y; // l + v, drawn to scale
      const len = Math.hypot(sx - O.x, sy - O.y) / U;
      value = viewerAbove(s.theta, s.phi) ? blinnInPlane(s.theta, s.phi, s.n) : 0;
      markAngle = s.phi / 2;
      this.sA.g.setAttribute('visibility', len > 1e-9 ? 'visible' : 'hidden');
      this.para.setAttribute('visibility', len > 1e-9 ? 'visible' : 'hidden');
      this.sA.set(o, [sx, sy], 'l + v');
      this.para.setAttribute('d', `M${l[0].toFixed(2)},${l[1].toFixed(2)}L${sx.toFixed(2)},${sy.toFixed(2)}L${v[0].toFixed(2)},${v[1].toFixed(2)}`);
      const hOk = 2 * s.theta + s.phi < 180;
      this.hA.g.setAttribute('visibility', hOk ? 'visible' : 'hidden');
      if (hOk) this.hA.set(o, at(s.phi / 2), 'h');
      this.caption.textContent = hOk
        ? `Blinn-Phong: h = (l + v) / |l + v|. The sum l + v (grey) has length ${formatNumber(len, 3)}, not 1 (the lecture’s (l + v)/2 has length ${formatNumber(len / 2, 3)}): it must be normalised. h is φ/2 = ${formatNumber(s.phi / 2)}° from n; (n·h)^n = ${formatNumber(value, 4)}.`
        : 'Blinn-Phong: v points exactly away from the light (or further): l + v has no direction, so there is no halfway vector and no highlight.';
    }
    const [mx, my] = polarPoint(markAngle, LOBE * value, O.x, O.y);
    this.mark.setAttribute('cx', mx.toFixed(2));
    this.mark.setAttribute('cy', my.toFixed(2));
    this.markText.setAttribute('x', (mx + 6).toFixed(2));
    this.markText.setAttribute('y', (my - 6).toFixed(2));
    this.markText.setAttribute('data-anchor', `${mx.toFixed(2)} ${my.toFixed(2)}`);
    this.markText.textContent = formatNumber(value, 3);
    if (!viewerAbove(s.theta, s.phi)) this.caption.textContent += ` But v is ${formatNumber(alphaV)}° from n, below the surface: no viewer can stand there, so nothing of the lobe reaches it (I_specular = 0).`;
    this.text.refresh();
  }
}
