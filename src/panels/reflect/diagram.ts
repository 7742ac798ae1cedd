import { length, scale, type Vec3 } from '../../model/vec.ts';
import { FigureText } from '../../plot/figure-text.ts';
import { formatNumber } from '../../ui/format.ts';
import { h, svg } from '../../ui/dom.ts';
import type { Derivation, ReflectState, Step } from './model.ts';

export const W = 400, H = 330;
/** margin for labels around the fitted construction, pixels */
const MARGIN = 36;
/** the largest drawing scale: pixels per unit length */
const UMAX = 120;
const COLOURS = { n: '#1b7f3b', l: '#b35900', p: '#7b3fa0', r: '#c0392b', mirror: '#333a45', surface: '#d9d4c7' };

/** How model units map to the diagram: origin O (pixels) and scale U (pixels per unit). */
export interface Fit {
  ox: number;
  oy: number;
  u: number;
}

/**
 * The scale and origin of the diagram for a tilt and a length of N. They depend on τ and |N|
 * only (the worst case over every θ): dragging L never rescales the picture under the pointer.
 * In N's frame (t̂ = tangent, n̂ = normal) every drawn point lies in x ∈ [−1, 1],
 * y ∈ [min(0, 2k − 1), max(1, |N|, 2k)] with k = |N|²: R = (sin θ, (2k − 1) cos θ), 2P = (0, 2k cos θ).
 */
export function fitFor(ntilt: number, nlen: number): Fit {
  const k = nlen * nlen;
  const y0 = Math.min(0, 2 * k - 1), y1 = Math.max(1, nlen, 2 * k);
  const t = (ntilt * Math.PI) / 180;
  const tx = Math.cos(t), ty = Math.sin(t), nx = -Math.sin(t), ny = Math.cos(t);
  let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
  for (const [a, b] of [[-1, y0], [1, y0], [-1, y1], [1, y1]] as const) {
    const x = a * tx + b * nx, y = a * ty + b * ny;
    minX = Math.min(minX, x);
    maxX = Math.max(maxX, x);
    minY = Math.min(minY, y);
    maxY = Math.max(maxY, y);
  }
  const u = Math.min(UMAX, (W - 2 * MARGIN) / (maxX - minX), (H - 2 * MARGIN) / (maxY - minY));
  return { ox: W / 2 - (u * (minX + maxX)) / 2, oy: H / 2 + (u * (minY + maxY)) / 2, u };
}

const f2 = (x: number): string => x.toFixed(2);

/** An arrow from a to b (pixels): a line and a filled head that keeps its size. */
class Arrow {
  readonly g: SVGGElement;
  private line: SVGLineElement;
  private head: SVGPolygonElement;

  constructor(colour: string, width: number, dashed = false) {
    this.line = svg('line', { stroke: colour, 'stroke-width': width, 'stroke-linecap': 'round', 'stroke-dasharray': dashed ? '6 4' : undefined });
    this.head = svg('polygon', { fill: colour });
    this.g = svg('g', {}, this.line, this.head);
  }

  set(ax: number, ay: number, bx: number, by: number, visible = true): void {
    this.g.setAttribute('visibility', visible ? 'visible' : 'hidden');
    const dx = bx - ax, dy = by - ay, len = Math.hypot(dx, dy);
    const head = Math.min(12, len * 0.45);
    const ux = len > 0 ? dx / len : 0, uy = len > 0 ? dy / len : 0;
    const ex = bx - ux * head, ey = by - uy * head;
    this.line.setAttribute('x1', f2(ax));
    this.line.setAttribute('y1', f2(ay));
    this.line.setAttribute('x2', f2(ex));
    this.line.setAttribute('y2', f2(ey));
    const w = head * 0.45;
    this.head.setAttribute('points', `${f2(bx)},${f2(by)} ${f2(ex - uy * w)},${f2(ey + ux * w)} ${f2(ex + uy * w)},${f2(ey - ux * w)}`);
  }
}

/** A label: the vectors' names at the label size; annotations (data-text="tick") at the tick size. */
function text(colour: string, content = '', extra: Record<string, string | number> = {}): SVGTextElement {
  return svg('text', { fill: colour, 'font-weight': 600, 'text-anchor': 'middle', 'dominant-baseline': 'middle', 'data-priority': 20, ...extra }, content);
}

export interface DiagramEvents {
  /** a drag or a key on a handle */
  set(changes: { theta?: number; ntilt?: number; nlen?: number }): void;
  /** arrow keys on the diagram itself */
  step(c: StepCommand): void;
}

/** Keys that step the derivation: shared by the diagram and the step buttons. */
export function stepKey(e: KeyboardEvent): StepCommand | null {
  if (e.altKey || e.ctrlKey || e.metaKey) return null;
  switch (e.key) {
    case 'ArrowRight':
    case 'ArrowDown':
    case 'PageDown':
      return { by: 1 };
    case 'ArrowLeft':
    case 'ArrowUp':
    case 'PageUp':
      return { by: -1 };
    case 'Home':
      return { to: 1 };
    case 'End':
      return { to: 4 };
    default:
      return null;
  }
}

/** Move by some steps, or go to one. */
export type StepCommand = { by: number } | { to: Step };

export function applyStep(current: Step, c: StepCommand): Step {
  const t = 'to' in c ? c.to : current + c.by;
  return Math.min(4, Math.max(1, t)) as Step;
}

/**
 * The plane of incidence, drawn to scale: N (tiltable, green), L (draggable, orange), and the
 * construction of each step. Pointer and arrow keys on the handles change θ and τ; arrow keys
 * on the diagram itself step through the derivation.
 */
export class ReflectDiagram {
  readonly element: SVGSVGElement;
  private fit: Fit = fitFor(0, 1);
  private frozen: Fit | null = null;
  private state: ReflectState | null = null;
  private surface: SVGPolygonElement;
  private surfaceLine: SVGPolygonElement;
  private n = new Arrow(COLOURS.n, 3);
  private l = new Arrow(COLOURS.l, 3);
  private p = new Arrow(COLOURS.p, 4);
  private twoP = new Arrow(COLOURS.p, 2.5);
  private r = new Arrow(COLOURS.r, 3.5);
  private minusL = new Arrow(COLOURS.l, 2, true);
  private mirror = new Arrow(COLOURS.mirror, 2, true);
  private drop: SVGLineElement;
  private rightAngle: SVGPolylineElement;
  private trueFoot: SVGCircleElement;
  private parallelogram: SVGPolygonElement;
  private arcIn: SVGPathElement;
  private arcOut: SVGPathElement;
  private labels: Record<'n' | 'l' | 'p' | 'twoP' | 'r' | 'mirror' | 'thetaIn' | 'thetaOut' | 'minusL', SVGTextElement>;
  private nHandle: SVGGElement;
  private nDot: SVGCircleElement;
  private lHandle: SVGGElement;
  private lDot: SVGCircleElement;
  private text: FigureText;
  private last: Derivation | null = null;

  constructor(private readonly events: DiagramEvents) {
    const s = svg('svg', { 'data-plot': 'construction', class: 'plot reflect-diagram', viewBox: `0 0 ${W} ${H}`, width: W, height: H, tabindex: 0, role: 'group', 'aria-roledescription': 'diagram', 'aria-label': 'The plane of incidence. Arrow keys: previous or next step of the derivation. Tab to the L and N handles to move them.' });
    this.element = s;
    // a new size changes the text's size in user units: lay the labels out again
    this.text = new FigureText(s, () => {
      if (this.state && this.last) this.update(this.state, this.last);
    });
    s.append(svg('rect', { x: 0, y: 0, width: W, height: H, fill: '#ffffff' }));
    this.surface = svg('polygon', { fill: COLOURS.surface });
    this.surfaceLine = svg('polygon', { fill: '#555' });
    this.parallelogram = svg('polygon', { fill: COLOURS.p, 'fill-opacity': 0.08, stroke: COLOURS.p, 'stroke-width': 1, 'stroke-dasharray': '4 3' });
    this.drop = svg('line', { stroke: '#666', 'stroke-width': 1.5, 'stroke-dasharray': '4 3' });
    this.rightAngle = svg('polyline', { fill: 'none', stroke: '#666', 'stroke-width': 1.2 });
    this.trueFoot = svg('circle', { r: 4.5, fill: '#fff', stroke: COLOURS.mirror, 'stroke-width': 2 });
    this.arcIn = svg('path', { fill: 'none', stroke: COLOURS.l, 'stroke-width': 1.5 });
    this.arcOut = svg('path', { fill: 'none', stroke: COLOURS.r, 'stroke-width': 1.5 });
    this.labels = {
      n: text(COLOURS.n, 'N'),
      l: text(COLOURS.l, 'L'),
      p: text(COLOURS.p, 'P'),
      twoP: text(COLOURS.p, '2P'),
      r: text(COLOURS.r, 'R'),
      mirror: text(COLOURS.mirror, 'mirror', { 'data-text': 'tick', 'font-weight': 400, 'data-priority': 0 }),
      thetaIn: text(COLOURS.l, 'θ', { 'data-text': 'tick', 'data-priority': 10 }),
      thetaOut: text(COLOURS.r, 'θ', { 'data-text': 'tick', 'data-priority': 10 }),
      minusL: text(COLOURS.l, '−L', { 'data-text': 'tick', 'data-priority': 10 }),
    };
    this.nDot = svg('circle', { r: 9, fill: COLOURS.n, 'fill-opacity': 0.25, stroke: COLOURS.n, 'stroke-width': 2, 'data-obstacle': '' });
    this.nHandle = svg('g', { class: 'handle', tabindex: 0, role: 'slider', 'aria-label': 'Normal N: left and right tilt it, up and down change its length', 'aria-valuemin': -45, 'aria-valuemax': 45 }, this.nDot);
    this.lDot = svg('circle', { r: 11, fill: '#ffb000', 'fill-opacity': 0.85, stroke: '#7a4a00', 'stroke-width': 2, 'data-obstacle': '' });
    this.lHandle = svg('g', { class: 'handle', tabindex: 0, role: 'slider', 'aria-label': 'Light direction L: drag, or use the arrow keys (Shift for fine steps)', 'aria-valuemin': -89, 'aria-valuemax': 89 }, this.lDot);
    s.append(
      this.surface,
      this.surfaceLine,
      this.parallelogram,
      this.drop,
      this.rightAngle,
      this.arcIn,
      this.arcOut,
      this.mirror.g,
      this.twoP.g,
      this.minusL.g,
      this.r.g,
      this.n.g,
      this.p.g,
      this.l.g,
      this.trueFoot,
      ...Object.values(this.labels),
      svg('rect', { x: 0.5, y: 0.5, width: W - 1, height: H - 1, fill: 'none', stroke: '#c9ccd2', 'pointer-events': 'none' }),
      this.nHandle,
      this.lHandle,
    );

    s.addEventListener('keydown', (e) => {
      if (e.target !== s) return; // a handle has its own keys
      const k = stepKey(e);
      if (k === null) return;
      e.preventDefault();
      this.events.step(k);
    });
    this.dragging(this.lHandle, (x, y) => {
      const st = this.state;
      if (!st) return;
      const a = (Math.atan2(-x, y) * 180) / Math.PI; // counter-clockwise from +y
      this.events.set({ theta: clampRound(wrap(a - st.ntilt), -89, 89) });
    });
    this.dragging(this.nHandle, (x, y) => {
      const a = (Math.atan2(-x, y) * 180) / Math.PI;
      this.events.set({ ntilt: clampRound(a, -45, 45), nlen: Math.min(3, Math.max(0.1, Math.round(Math.hypot(x, y) * 100) / 100)) });
    });
    this.lHandle.addEventListener('keydown', (e) => {
      const st = this.state;
      if (!st) return;
      const d = e.shiftKey ? 0.5 : 5;
      let t = st.theta;
      if (e.key === 'ArrowLeft' || e.key === 'ArrowUp') t += d; // counter-clockwise
      else if (e.key === 'ArrowRight' || e.key === 'ArrowDown') t -= d;
      else if (e.key === 'Home') t = 0;
      else return;
      e.preventDefault();
      this.events.set({ theta: Math.min(89, Math.max(-89, t)) });
    });
    this.nHandle.addEventListener('keydown', (e) => {
      const st = this.state;
      if (!st) return;
      const ch: { ntilt?: number; nlen?: number } = {};
      const d = e.shiftKey ? 0.5 : 5;
      if (e.key === 'ArrowLeft') ch.ntilt = Math.min(45, st.ntilt + d);
      else if (e.key === 'ArrowRight') ch.ntilt = Math.max(-45, st.ntilt - d);
      else if (e.key === 'ArrowUp') ch.nlen = Math.min(3, Math.round((st.nlen + 0.1) * 100) / 100);
      else if (e.key === 'ArrowDown') ch.nlen = Math.max(0.1, Math.round((st.nlen - 0.1) * 100) / 100);
      else if (e.key === 'Home') {
        ch.ntilt = 0;
        ch.nlen = 1;
      } else return;
      e.preventDefault();
      this.events.set(ch);
    });
  }

  /** Pointer drags on a handle, reported in model units relative to O, with the fit frozen. */
  private dragging(handle: SVGGElement, move: (x: number, y: number) => void): void {
    let active = false;
    const at = (e: PointerEvent): void => {
      const fit = this.frozen ?? this.fit;
      const r = this.element.getBoundingClientRect();
      const px = ((e.clientX - r.left) / r.width) * W, py = ((e.clientY - r.top) / r.height) * H;
      move((px - fit.ox) / fit.u, (fit.oy - py) / fit.u);
    };
    handle.addEventListener('pointerdown', (e) => {
      active = true;
      this.frozen = this.fit;
      handle.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    handle.addEventListener('pointermove', (e) => {
      if (active) at(e);
    });
    const end = (): void => {
      if (!active) return;
      active = false;
      this.frozen = null;
      if (this.state) this.events.set({}); // redraw at the fitted scale
    };
    handle.addEventListener('pointerup', end);
    handle.addEventListener('pointercancel', end);
  }

  update(s: ReflectState, d: Derivation): void {
    this.state = s;
    this.last = d;
    const fit = this.frozen ?? fitFor(s.ntilt, s.nlen);
    this.fit = fit;
    const X = (v: Vec3 | readonly [number, number]): number => fit.ox + fit.u * v[0];
    const Y = (v: Vec3 | readonly [number, number]): number => fit.oy - fit.u * v[1];
    const ox = fit.ox, oy = fit.oy;
    const nHat: Vec3 = [d.N[0] / s.nlen, d.N[1] / s.nlen, 0];
    const tHat: Vec3 = [nHat[1], -nHat[0], 0];

    // the surface: a band below the tangent line through O, and the line itself as a thin band,
    // both clipped to the diagram so that nothing is drawn outside it
    const band = (from: number, to: number): string => {
      const reach = 600;
      const corner = (a: number, b: number): [number, number] => [ox + a * tHat[0] - b * nHat[0], oy - a * tHat[1] + b * nHat[1]];
      return clipToDiagram([corner(-reach, from), corner(reach, from), corner(reach, to), corner(-reach, to)])
        .map(([x, y]) => `${f2(x)},${f2(y)}`)
        .join(' ');
    };
    this.surface.setAttribute('points', band(0, 12));
    this.surfaceLine.setAttribute('points', band(-1, 1));

    const step: Step = s.step;
    const unitN = Math.abs(s.nlen - 1) < 1e-12;
    const pVec = step === 1 ? d.pCos : d.P;

    this.n.set(ox, oy, X(d.N), Y(d.N));
    this.l.set(ox, oy, X(d.L), Y(d.L));
    this.p.set(ox, oy, X(pVec), Y(pVec), step <= 3);
    this.twoP.set(ox, oy, X(d.twoP), Y(d.twoP), step >= 3);
    this.r.set(ox, oy, X(d.R), Y(d.R), step >= 3);
    this.r.g.setAttribute('opacity', step === 3 ? '0.55' : '1');
    this.minusL.set(X(d.twoP), Y(d.twoP), X(d.R), Y(d.R), step === 4);
    this.mirror.set(ox, oy, X(d.mirror), Y(d.mirror), step === 4 && !unitN);

    // the projection: drop from the tip of L perpendicular to the line of N
    const showDrop = step <= 2;
    this.drop.setAttribute('visibility', showDrop ? 'visible' : 'hidden');
    this.drop.setAttribute('x1', f2(X(d.L)));
    this.drop.setAttribute('y1', f2(Y(d.L)));
    this.drop.setAttribute('x2', f2(X(d.trueP)));
    this.drop.setAttribute('y2', f2(Y(d.trueP)));
    const fx = X(d.trueP), fy = Y(d.trueP);
    const side = Math.sign(d.L[0] * tHat[0] + d.L[1] * tHat[1]) || 1; // which side of N the tip of L is
    const m = 8;
    const a1x = fx - m * nHat[0], a1y = fy + m * nHat[1];
    const a2x = a1x + side * m * tHat[0], a2y = a1y - side * m * tHat[1];
    const a3x = fx + side * m * tHat[0], a3y = fy - side * m * tHat[1];
    this.rightAngle.setAttribute('points', `${f2(a1x)},${f2(a1y)} ${f2(a2x)},${f2(a2y)} ${f2(a3x)},${f2(a3y)}`);
    this.rightAngle.setAttribute('visibility', showDrop && Math.abs(s.theta) > 3 ? 'visible' : 'hidden');
    this.trueFoot.setAttribute('cx', f2(fx));
    this.trueFoot.setAttribute('cy', f2(fy));
    this.trueFoot.setAttribute('visibility', showDrop && !unitN ? 'visible' : 'hidden');

    this.parallelogram.setAttribute('points', ([[0, 0, 0], d.L, d.twoP, d.R] as Vec3[]).map((v) => `${f2(X(v))},${f2(Y(v))}`).join(' '));
    this.parallelogram.setAttribute('visibility', step === 3 ? 'visible' : 'hidden');

    // angle arcs: θ between N and L always; between N and R in step 4
    const arcR = Math.max(26, Math.min(48, fit.u * 0.38));
    // with |N| ≠ 1 the angle out is not θ: step 4 shows the numbers instead, further out
    const numeric = !unitN && step === 4;
    this.labels.thetaIn.textContent = numeric ? `${formatNumber(d.angleIn, 3)}°` : 'θ';
    this.labels.thetaOut.textContent = numeric ? `${formatNumber(d.angleOut, 3)}°` : 'θ';
    this.arc(this.arcIn, this.labels.thetaIn, nHat, d.L, arcR, true, numeric ? 24 : 11);
    this.arc(this.arcOut, this.labels.thetaOut, nHat, d.R, arcR + 6, step === 4, numeric ? 24 : 11);

    const place = (t: SVGTextElement, v: Vec3, visible: boolean, off = 15): void => {
      const len = length(v);
      const ux = len > 0 ? v[0] / len : nHat[0], uy = len > 0 ? v[1] / len : nHat[1];
      t.setAttribute('x', f2(X(v) + off * ux));
      t.setAttribute('y', f2(Y(v) - off * uy));
      t.setAttribute('visibility', visible ? 'visible' : 'hidden');
    };
    // labels beside N (P, 2P and N itself run along it) go on the side away from L
    const away = -side;
    const awayAnchor = away * tHat[0] < 0 ? 'end' : 'start';
    const beside = (t: SVGTextElement, v: Vec3, px: number, visible: boolean, label: string): void => {
      t.setAttribute('x', f2(X(v) + away * px * tHat[0]));
      t.setAttribute('y', f2(Y(v) - away * px * tHat[1]));
      t.setAttribute('text-anchor', awayAnchor);
      t.setAttribute('visibility', visible ? 'visible' : 'hidden');
      t.textContent = label;
    };
    const nText = step === 2 ? `N, |N| = ${formatNumber(s.nlen, 3)}` : 'N';
    beside(this.labels.n, d.N, 14, true, nText);
    this.labels.n.setAttribute('fill', step === 2 && !unitN ? COLOURS.r : COLOURS.n);
    place(this.labels.l, d.L, true, 22);
    this.labels.l.textContent = step === 2 ? 'L, |L| = 1' : 'L';
    this.labels.l.setAttribute('text-anchor', step === 2 ? (d.L[0] < 0 ? 'end' : 'start') : 'middle');
    const pLen = length(pVec);
    beside(this.labels.p, scale(pVec, 0.5), 10, step <= 3 && pLen * fit.u > 10, step === 1 ? 'P = N cos θ' : step === 2 ? 'P = N(N·L)' : 'P');
    if (step === 3) beside(this.labels.twoP, d.twoP, 12, true, '2P = R + L');
    else {
      place(this.labels.twoP, d.twoP, step === 4, 14); // above the tip: −L leaves it sideways
      this.labels.twoP.setAttribute('text-anchor', 'middle');
      this.labels.twoP.textContent = '2P';
    }
    // R's label on R's side of the line of N
    const rSide = Math.sign(d.R[0] * tHat[0] + d.R[1] * tHat[1]) || 1;
    place(this.labels.r, d.R, step >= 3, 16);
    this.labels.r.textContent = step === 4 ? 'R = 2P − L' : 'R';
    this.labels.r.setAttribute('text-anchor', step === 4 ? (rSide * tHat[0] < 0 ? 'end' : 'start') : 'middle');
    // −L beside the middle of its dashed arrow, on the side away from N
    const seg: Vec3 = [d.R[0] - d.twoP[0], d.R[1] - d.twoP[1], 0];
    const segLen = length(seg);
    let perp: Vec3 = segLen > 0 ? [-seg[1] / segLen, seg[0] / segLen, 0] : tHat;
    if (perp[0] * tHat[0] + perp[1] * tHat[1] < 0 === rSide > 0) perp = [-perp[0], -perp[1], 0];
    const mid: Vec3 = [(d.twoP[0] + d.R[0]) / 2 + (14 / fit.u) * perp[0], (d.twoP[1] + d.R[1]) / 2 + (14 / fit.u) * perp[1], 0];
    place(this.labels.minusL, mid, step === 4 && segLen * fit.u > 24, 0);
    place(this.labels.mirror, d.mirror, step === 4 && !unitN, 30);
    // the text's sizes in user units, for keeping labels inside the frame
    for (const t of Object.values(this.labels)) keepInside(t, this.text.userSize(t.getAttribute('data-text') === 'tick'));

    this.nDot.setAttribute('cx', f2(X(d.N)));
    this.nDot.setAttribute('cy', f2(Y(d.N)));
    this.nHandle.setAttribute('aria-valuenow', String(s.ntilt));
    this.nHandle.setAttribute('aria-valuetext', `tilt ${s.ntilt} degrees, length ${s.nlen}`);
    this.lDot.setAttribute('cx', f2(X(d.L)));
    this.lDot.setAttribute('cy', f2(Y(d.L)));
    this.lHandle.setAttribute('aria-valuenow', String(s.theta));
    this.lHandle.setAttribute('aria-valuetext', `${s.theta} degrees from the normal`);
    this.text.refresh();
  }

  /** An arc from the direction of a to that of b (unit n̂ and any vector), radius in pixels. */
  private arc(path: SVGPathElement, label: SVGTextElement, a: Vec3, b: Vec3, radius: number, visible: boolean, labelOffset: number): void {
    const fit = this.fit;
    const aa = Math.atan2(a[1], a[0]), ab = Math.atan2(b[1], b[0]);
    let delta = ab - aa;
    while (delta > Math.PI) delta -= 2 * Math.PI;
    while (delta < -Math.PI) delta += 2 * Math.PI;
    const show = visible && Math.abs(delta) > 0.02 && length(b) > 0;
    path.setAttribute('visibility', show ? 'visible' : 'hidden');
    label.setAttribute('visibility', show ? 'visible' : 'hidden');
    if (!show) return;
    const p0x = fit.ox + radius * Math.cos(aa), p0y = fit.oy - radius * Math.sin(aa);
    const p1x = fit.ox + radius * Math.cos(ab), p1y = fit.oy - radius * Math.sin(ab);
    const sweep = delta > 0 ? 0 : 1; // counter-clockwise in model space is anticlockwise on screen
    path.setAttribute('d', `M${f2(p0x)},${f2(p0y)} A${f2(radius)},${f2(radius)} 0 0 ${sweep} ${f2(p1x)},${f2(p1y)}`);
    const mid = aa + delta / 2;
    label.setAttribute('x', f2(fit.ox + (radius + labelOffset) * Math.cos(mid)));
    label.setAttribute('y', f2(fit.oy - (radius + labelOffset) * Math.sin(mid)));
  }
}

/** Sutherland–Hodgman: a convex polygon (pixels) clipped to the diagram's rectangle. */
export function clipToDiagram(poly: Array<[number, number]>): Array<[number, number]> {
  const edges: Array<[(p: [number, number]) => number]> = [[(p) => p[0]], [(p) => W - p[0]], [(p) => p[1]], [(p) => H - p[1]]];
  let out = poly;
  for (const [inside] of edges) {
    const input = out;
    out = [];
    for (let i = 0; i < input.length; i++) {
      const a = input[i]!, b = input[(i + 1) % input.length]!;
      const da = inside(a), db = inside(b);
      if (da >= 0) out.push(a);
      if ((da >= 0) !== (db >= 0)) {
        const t = da / (da - db);
        out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
      }
    }
  }
  return out;
}

/** Shift a label so that its (estimated) extent stays inside the diagram; size in user units. */
function keepInside(t: SVGTextElement, size: number): void {
  const w = 0.6 * size * (t.textContent ?? '').length; // a bold sans-serif averages ~0.6 em per character
  const anchor = t.getAttribute('text-anchor') ?? 'middle';
  const x = Number(t.getAttribute('x') ?? 0), y = Number(t.getAttribute('y') ?? 0);
  const left = anchor === 'start' ? x : anchor === 'end' ? x - w : x - w / 2;
  const shift = left < 4 ? 4 - left : left + w > W - 4 ? W - 4 - (left + w) : 0;
  if (shift !== 0) t.setAttribute('x', f2(x + shift));
  if (y < size / 2 + 2) t.setAttribute('y', f2(size / 2 + 2));
  else if (y > H - size / 2 - 2) t.setAttribute('y', f2(H - size / 2 - 2));
}

function wrap(a: number): number {
  while (a > 180) a -= 360;
  while (a < -180) a += 360;
  return a;
}

function clampRound(a: number, lo: number, hi: number): number {
  return Math.min(hi, Math.max(lo, Math.round(a * 2) / 2)); // half-degree steps
}

/** The step buttons: back, 1–4, next. Arrow keys step while any of them has focus. */
export class StepButtons {
  readonly element: HTMLElement;
  private numbered: HTMLButtonElement[] = [];
  private back: HTMLButtonElement;
  private next: HTMLButtonElement;

  constructor(onStep: (c: StepCommand) => void, titles: readonly string[]) {
    this.back = h('button', { type: 'button', class: 'step-back', 'data-step-button': 'back', 'aria-label': 'Back to the previous step', text: '◀ Back' });
    this.next = h('button', { type: 'button', class: 'step-next', 'data-step-button': 'next', 'aria-label': 'Next step', text: 'Next ▶' });
    this.back.addEventListener('click', () => onStep({ by: -1 }));
    this.next.addEventListener('click', () => onStep({ by: 1 }));
    const group = h('div', { class: 'step-buttons', role: 'group', 'aria-label': 'Derivation steps (arrow keys step while a button has focus)' }, this.back);
    titles.forEach((t, i) => {
      const b = h('button', { type: 'button', 'data-step-button': String(i + 1), 'aria-label': `Step ${i + 1}: ${t}`, title: t, text: String(i + 1) });
      b.addEventListener('click', () => onStep({ to: (i + 1) as Step }));
      this.numbered.push(b);
      group.append(b);
    });
    group.append(this.next);
    group.addEventListener('keydown', (e) => {
      const k = stepKey(e);
      if (k === null) return;
      e.preventDefault();
      onStep(k);
    });
    this.element = group;
  }

  update(step: Step): void {
    this.numbered.forEach((b, i) => {
      b.setAttribute('aria-pressed', String(i + 1 === step));
      b.classList.toggle('current', i + 1 === step);
    });
    // aria-disabled, not disabled: a disabled button drops the focus, and with it the arrow keys
    this.back.setAttribute('aria-disabled', String(step === 1));
    this.next.setAttribute('aria-disabled', String(step === 4));
  }
}
