import { cosDeg } from '../../model/lambert.ts';
import { FigureText } from '../../plot/figure-text.ts';
import { svg, h } from '../../ui/dom.ts';
import { ROLE_COLOURS } from '../../ui/palette.ts';

const W = 380, H = 330;
const O = { x: W / 2, y: 180 }; // where the beam's axis meets the surface
const BEAM = 60; // beam width in diagram units (the "w" of the labels)
const REACH = 140; // how far from the surface the light sits

/**
 * The cross-section of slide 55, drawn to scale: a parallel beam of fixed width w arriving at
 * angle θ from the normal covers w / cos θ of the surface, so each unit of area receives
 * cos θ of the energy. The light handle can be dragged, or moved with the arrow keys.
 */
export class BeamDiagram {
  readonly element: HTMLElement;
  private beam: SVGPolygonElement;
  private footprint: SVGLineElement;
  private footLabel: SVGTextElement;
  private handle: SVGGElement;
  private handleDot: SVGCircleElement;
  private axis: SVGLineElement;
  private caption: HTMLElement;
  private theta = 0;
  private aboveClip: string;
  private belowClip: string;
  private text: FigureText;

  constructor(private readonly onTheta: (thetaDeg: number) => void) {
    const s = svg('svg', { 'data-plot': 'beam', class: 'plot', viewBox: `0 0 ${W} ${H}`, width: W, height: H, role: 'group', 'aria-label': 'Cross-section: a beam of light meeting the surface' }); // group, not img: it holds a slider
    // the beam is drawn on the light's side only: above the surface, or below it (behind)
    const tag = Math.random().toString(36).slice(2, 8);
    this.aboveClip = `above-${tag}`;
    this.belowClip = `below-${tag}`;
    s.append(svg('defs', {}, svg('clipPath', { id: this.aboveClip }, svg('rect', { x: 0, y: 0, width: W, height: O.y })), svg('clipPath', { id: this.belowClip }, svg('rect', { x: 0, y: O.y + 14, width: W, height: H - O.y - 14 }))));
    this.beam = svg('polygon', { fill: '#ffcf66', 'fill-opacity': 0.55, stroke: '#b35900', 'stroke-width': 1 });
    this.axis = svg('line', { stroke: '#b35900', 'stroke-dasharray': '5 4' });
    const surface = svg('g', {}, svg('rect', { x: 20, y: O.y, width: W - 40, height: 14, fill: '#d9d4c7' }), svg('line', { x1: 20, x2: W - 20, y1: O.y, y2: O.y, stroke: '#555', 'stroke-width': 2 }));
    this.footprint = svg('line', { y1: O.y, y2: O.y, stroke: ROLE_COLOURS.mark, 'stroke-width': 6, 'stroke-linecap': 'butt' });
    this.footLabel = svg('text', { y: O.y + 30, 'text-anchor': 'middle', 'paint-order': 'stroke', stroke: '#fbfbf9', 'stroke-width': 4 });
    const normal = svg('g', {}, svg('line', { x1: O.x, y1: O.y, x2: O.x, y2: O.y - 120, stroke: ROLE_COLOURS.normal, 'stroke-width': 3 }), svg('polygon', { points: `${O.x - 6},${O.y - 112} ${O.x + 6},${O.y - 112} ${O.x},${O.y - 126}`, fill: ROLE_COLOURS.normal }), svg('text', { x: O.x + 8, y: O.y - 118, fill: '#00664a', 'data-priority': 20, 'data-anchor': `${O.x} ${O.y - 122}`, 'data-place': 'e w ne nw' }, 'n'));
    this.handleDot = svg('circle', { r: 12, fill: '#ffb000', stroke: '#7a4a00', 'stroke-width': 2, 'data-obstacle': '' });
    this.handle = svg('g', { class: 'handle', tabindex: 0, role: 'slider', 'aria-label': 'Light direction θ (drag, or use the arrow keys; Shift for fine steps)', 'aria-valuemin': -180, 'aria-valuemax': 180 }, this.handleDot, svg('text', { 'text-anchor': 'middle', dy: -16, 'data-place': 'n s e w' }, 'light'));
    s.append(this.beam, this.axis, surface, this.footprint, this.footLabel, normal, this.handle);
    this.caption = h('figcaption');
    this.element = h('figure', { class: 'diagram' }, s, this.caption);
    this.text = new FigureText(s);

    let dragging = false;
    const angleAt = (e: PointerEvent): number => {
      const r = s.getBoundingClientRect();
      const x = ((e.clientX - r.left) / r.width) * W - O.x;
      const y = O.y - ((e.clientY - r.top) / r.height) * H;
      return Math.round((Math.atan2(x, y) * 180) / Math.PI * 2) / 2; // half-degree steps
    };
    this.handle.addEventListener('pointerdown', (e) => {
      dragging = true;
      this.handle.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    this.handle.addEventListener('pointermove', (e) => {
      if (dragging) this.onTheta(angleAt(e));
    });
    const end = (): void => {
      dragging = false;
    };
    this.handle.addEventListener('pointerup', end);
    this.handle.addEventListener('pointercancel', end);
    this.handle.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 0.5 : 5;
      let t = this.theta;
      if (e.key === 'ArrowLeft' || e.key === 'ArrowDown') t -= step;
      else if (e.key === 'ArrowRight' || e.key === 'ArrowUp') t += step;
      else if (e.key === 'Home') t = 0;
      else return;
      e.preventDefault();
      this.onTheta(Math.max(-180, Math.min(180, t)));
    });
  }

  update(thetaDeg: number): void {
    this.theta = thetaDeg;
    const sin = cosDeg(90 - thetaDeg), cos = cosDeg(thetaDeg);
    const lx = sin, ly = cos; // toward the light, y up
    const px = cos, py = -sin; // across the beam
    const clip = `url(#${cos >= 0 ? this.aboveClip : this.belowClip})`;
    this.beam.setAttribute('clip-path', clip);
    this.axis.setAttribute('clip-path', clip);
    const toSvg = (x: number, y: number): string => `${(O.x + x).toFixed(2)},${(O.y - y).toFixed(2)}`;
    const far = 400;
    const half = BEAM / 2;
    this.beam.setAttribute('points', [toSvg(far * lx + half * px, far * ly + half * py), toSvg(far * lx - half * px, far * ly - half * py), toSvg(-far * lx - half * px, -far * ly - half * py), toSvg(-far * lx + half * px, -far * ly + half * py)].join(' '));
    this.axis.setAttribute('x1', String(O.x));
    this.axis.setAttribute('y1', String(O.y));
    this.axis.setAttribute('x2', (O.x + far * lx).toFixed(2));
    this.axis.setAttribute('y2', (O.y - far * ly).toFixed(2));
    const hx = O.x + REACH * lx, hy = O.y - REACH * ly;
    this.handleDot.setAttribute('cx', hx.toFixed(2));
    this.handleDot.setAttribute('cy', hy.toFixed(2));
    this.handle.querySelector('text')!.setAttribute('x', hx.toFixed(2));
    this.handle.querySelector('text')!.setAttribute('y', hy.toFixed(2));
    this.handle.querySelector('text')!.setAttribute('data-anchor', `${hx.toFixed(2)} ${hy.toFixed(2)}`);
    this.handle.setAttribute('aria-valuenow', String(thetaDeg));
    this.handle.setAttribute('aria-valuetext', `${thetaDeg} degrees from the normal`);
    const maxHalf = W / 2 - 20;
    if (cos > 0) {
      const foot = Math.min(maxHalf, half / cos);
      this.footprint.setAttribute('x1', (O.x - foot).toFixed(2));
      this.footprint.setAttribute('x2', (O.x + foot).toFixed(2));
      this.footprint.setAttribute('visibility', 'visible');
      this.footLabel.setAttribute('x', String(O.x));
      this.footLabel.textContent = half / cos > maxHalf ? 'footprint w / cos θ → ∞ at grazing light' : 'footprint = w / cos θ';
      this.caption.textContent = `The beam (width w) covers w / cos θ of the surface, so each unit of area receives cos θ of the energy: E₀ = E · cos θ (slide 55: E arriving, E₀ received per unit area).`;
    } else {
      this.footprint.setAttribute('visibility', 'hidden');
      this.footLabel.setAttribute('x', String(O.x));
      this.footLabel.textContent = cos === 0 ? 'grazing: the beam runs along the surface' : 'the light is behind the surface';
      this.caption.textContent = cos === 0 ? 'At exactly 90° the beam touches the surface along a line: no energy per unit area.' : 'With θ beyond 90° the light is below the surface: the lit side faces away, n·l < 0. The clamp max(0, n·l) makes this zero.';
    }
    this.text.refresh();
  }
}
