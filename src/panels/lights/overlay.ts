import { add, cross, dot, length, normalize, scale, sub, type Vec3 } from '../../model/vec.ts';
import { replaceIfChanged, svg } from '../../ui/dom.ts';
import { FAR, FOVY_DEG, invertRigid, lookAt, mainView, NEAR, perspective, transformPoint, type LightsState, type Mat4, type PlacedLight } from './model.ts';

/** Where a point of a camera's view space lands on a width × height view (null: behind it). */
export function toScreen(proj: Mat4, pView: Vec3, width: number, height: number): [number, number] | null {
  const x = proj[0]! * pView[0] + proj[8]! * pView[2];
  const y = proj[5]! * pView[1] + proj[9]! * pView[2];
  const w = -pView[2];
  if (!(w > 1e-6)) return null;
  return [((x / w + 1) / 2) * width, ((1 - y / w) / 2) * height];
}

export const OUTSIDE_FOVY = 40;

/** The observer of the second view: off to the side, far enough to see the eye and the lights. */
export function outsideView(s: LightsState, placed: readonly PlacedLight[]): Mat4 {
  let extent = Math.max(2, length(s.eye));
  for (const l of placed) if (l.type === 'point' || l.type === 'spot') extent = Math.max(extent, length(l.posWorld));
  const at: Vec3 = scale(s.eye, 0.35);
  const from = add(at, scale(normalize([1, 0.55, -0.25]), extent * 2.6));
  return lookAt(from, at);
}

const COLOURS = ['#ffb000', '#4fc3f7', '#ff7043', '#ba68c8', '#aed581', '#f06292', '#fff176', '#90a4ae'];

function line(a: [number, number] | null, b: [number, number] | null, attrs: Record<string, string | number>): SVGElement | null {
  if (!a || !b) return null;
  return svg('line', { x1: a[0].toFixed(1), y1: a[1].toFixed(1), x2: b[0].toFixed(1), y2: b[1].toFixed(1), ...attrs });
}

function label(at: [number, number] | null, text: string, fill: string): SVGElement | null {
  if (!at) return null;
  return svg('text', { x: (at[0] + 7).toFixed(1), y: (at[1] - 7).toFixed(1), fill, class: 'gizmo-label', 'data-text': 'tick', 'data-anchor': `${at[0].toFixed(1)} ${at[1].toFixed(1)}` }, text);
}

/**
 * The outside view's gizmos, drawn over its canvas: the main camera with its frustum, and each
 * light (point: a dot; spot: a dot with its cone; directional: parallel arrows toward the
 * origin; ambient: named in the corner).
 */
export function drawOutside(layer: SVGSVGElement, s: LightsState, placed: readonly PlacedLight[], view: Mat4, width: number, height: number, labelSize = 12): void {
  const proj = perspective(OUTSIDE_FOVY, width / height, NEAR, FAR);
  const P = (w: Vec3): [number, number] | null => toScreen(proj, transformPoint(view, w), width, height);
  const items: Array<SVGElement | null> = [];
  // the main camera: eye point and frustum out to just past the sphere
  const camToWorld = invertRigid(mainView(s));
  const depth = length(s.eye) + 1;
  const t = Math.tan((FOVY_DEG * Math.PI) / 360) * depth;
  const eyeS = P(s.eye);
  const corners = [[-t, -t], [t, -t], [t, t], [-t, t]].map(([x, y]) => P(transformPoint(camToWorld, [x!, y!, -depth])));
  for (const c of corners) items.push(line(eyeS, c, { stroke: '#9ad', 'stroke-width': 1.2 }));
  for (let i = 0; i < 4; i++) items.push(line(corners[i]!, corners[(i + 1) % 4]!, { stroke: '#9ad', 'stroke-width': 1.2, 'stroke-dasharray': '4 3' }));
  // the camera's up direction, so its orientation reads
  items.push(line(eyeS, P(transformPoint(camToWorld, [0, 0.6, 0])), { stroke: '#9ad', 'stroke-width': 2 }));
  if (eyeS) items.push(svg('circle', { cx: eyeS[0].toFixed(1), cy: eyeS[1].toFixed(1), r: 5, fill: '#9ad' }), label(eyeS, 'eye', '#cde'));
  let ambientY = 4 + labelSize; // one line per ambient light, at the figures' tick size
  for (const l of placed) {
    const col = COLOURS[l.index % COLOURS.length]!;
    const name = `L${l.index}`;
    if (l.type === 'ambient') {
      items.push(svg('text', { x: 8, y: ambientY, fill: col, class: 'gizmo-label', 'data-text': 'tick', 'data-priority': 10, 'data-place': '' }, `${name}: ambient (everywhere)`));
      ambientY += 1.3 * labelSize;
      continue;
    }
    if (l.type === 'directional') {
      const d = normalize(l.posWorld);
      // three parallel arrows arriving from the light's direction
      const side = normalize(Math.abs(d[1]) < 0.9 ? cross(d, [0, 1, 0]) : cross(d, [1, 0, 0]));
      for (const o of [-0.8, 0, 0.8]) {
        const end = add(scale(d, 1.3), scale(side, o));
        const start = add(end, scale(d, 2));
        items.push(line(P(start), P(end), { stroke: col, 'stroke-width': 2, 'marker-end': 'url(#gizmo-arrow)' }));
      }
      items.push(label(P(add(scale(d, 3.4), [0, 0, 0])), `${name}: directional`, col));
      continue;
    }
    const at = P(l.posWorld);
    if (l.type === 'spot') {
      const axis = normalize(l.dirWorld);
      const reach = Math.max(1, length(l.posWorld));
      if (l.cutoff < 180) {
        const side = normalize(Math.abs(axis[1]) < 0.9 ? cross(axis, [0, 1, 0]) : cross(axis, [1, 0, 0]));
        const up = cross(side, axis);
        const r = Math.tan((Math.min(l.cutoff, 89) * Math.PI) / 180) * reach;
        for (const [a, b] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
          const end = add(add(l.posWorld, scale(axis, reach)), add(scale(side, a! * r), scale(up, b! * r)));
          items.push(line(at, P(end), { stroke: col, 'stroke-width': 1, 'stroke-opacity': 0.8 }));
        }
      }
      items.push(line(at, P(add(l.posWorld, scale(axis, reach))), { stroke: col, 'stroke-width': 2, 'stroke-dasharray': '5 3' }));
    }
    if (at) items.push(svg('circle', { cx: at[0].toFixed(1), cy: at[1].toFixed(1), r: 6, fill: col, stroke: '#000' }), label(at, `${name}: ${l.type}`, col));
  }
  replaceIfChanged(layer, arrowDefs(), ...items.filter((x): x is SVGElement => x !== null));
}

function arrowDefs(): SVGElement {
  return svg('defs', {}, svg('marker', { id: 'gizmo-arrow', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 6, markerHeight: 6, orient: 'auto-start-reverse' }, svg('path', { d: 'M0,0 L10,5 L0,10 z', fill: 'context-stroke' })));
}

/**
 * The probe's vectors n, l, v, r, h drawn at the probed point of the main view, and the point
 * and spot lights that are in front of the camera as labelled dots.
 */
export function drawProbe(layer: SVGSVGElement, hit: { p: Vec3; n: Vec3; v: Vec3; l: Vec3 | null } | null, px: [number, number], width: number, height: number, lightsView: ReadonlyArray<{ index: number; position: Vec3 | null }> = []): void {
  const items: SVGElement[] = [svg('circle', { cx: px[0] + 0.5, cy: px[1] + 0.5, r: 6, fill: 'none', stroke: '#ff3b8d', 'stroke-width': 2 })];
  const proj = perspective(FOVY_DEG, width / height, NEAR, FAR);
  for (const l of lightsView) {
    if (!l.position) continue;
    const at = toScreen(proj, l.position, width, height);
    if (!at || at[0] < 0 || at[1] < 0 || at[0] > width || at[1] > height) continue;
    const col = COLOURS[l.index % COLOURS.length]!;
    items.push(svg('circle', { cx: at[0].toFixed(1), cy: at[1].toFixed(1), r: 5, fill: col, stroke: '#000' }));
    const t = label(at, `L${l.index}`, col);
    if (t) items.push(t);
  }
  if (hit) {
    const from = toScreen(proj, hit.p, width, height);
    const arrow = (d: Vec3, text: string, colour: string): void => {
      const to = toScreen(proj, add(hit.p, scale(d, 0.45)), width, height);
      const e = line(from, to, { stroke: colour, 'stroke-width': 2.5, 'marker-end': 'url(#probe-arrow)' });
      if (e) items.push(e);
      const t = label(to, text, colour);
      if (t) items.push(t);
    };
    arrow(hit.n, 'n', '#4caf50');
    arrow(hit.v, 'v', '#90caf9');
    if (hit.l) {
      const r = sub(scale(hit.n, 2 * dot(hit.n, hit.l)), hit.l);
      const hv = normalize(add(hit.l, hit.v));
      arrow(hit.l, 'l', '#ffb000');
      arrow(r, 'r', '#ef5350');
      arrow(hv, 'h', '#ce93d8');
    }
  }
  const defs = svg('defs', {}, svg('marker', { id: 'probe-arrow', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 5, markerHeight: 5, orient: 'auto-start-reverse' }, svg('path', { d: 'M0,0 L10,5 L0,10 z', fill: 'context-stroke' })));
  replaceIfChanged(layer, defs, ...items);
}

