/**
 * No two labels of one figure overlap. The placement is a pure function on boxes (unit-tested in
 * Node); `declutter` measures an SVG's text, runs it, and moves or hides the labels.
 *
 * A label may declare, as attributes on its <text>:
 * - data-priority: higher is placed first (Plot gives ticks and axis titles 100);
 * - data-fit-width: the most width it may take, in its parent's units; it is set smaller to fit
 *   (as any text wider than its figure is, down to FIT_MIN of its size);
 * - data-anchor="x y": the point it labels, in its parent's user units;
 * - data-place: alternative places, tried in order after where it was drawn: compass points
 *   around the anchor (n s e w ne nw se sw), or up / down (its own height). Empty: none.
 * Elements with data-obstacle (a drag handle, say) are kept free of labels.
 */

export interface Box {
  x: number;
  y: number;
  w: number;
  h: number;
}

export interface LabelSpec {
  /** where it may go, best first; the first is where it was drawn */
  candidates: readonly Box[];
  priority: number;
  /** it has places of its own beyond where it was drawn (default: more than one candidate) */
  movable?: boolean;
  /** where it shows, if not all of placeLabels' `bounds` (a label in a clipped plot area) */
  bounds?: Box;
}

/** Interiors overlap (touching edges do not count); a box with no area overlaps nothing. */
export function intersects(a: Box, b: Box): boolean {
  if (!(a.w > 0 && a.h > 0 && b.w > 0 && b.h > 0)) return false;
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

function inside(a: Box, b: Box): boolean {
  return a.x >= b.x - 0.5 && a.y >= b.y - 0.5 && a.x + a.w <= b.x + b.w + 0.5 && a.y + a.h <= b.y + b.h + 0.5;
}

/**
 * Greedy placement: labels in priority order (ties: given order), each at its first candidate
 * that overlaps no label placed before it (nor an obstacle, if it has somewhere else to go),
 * preferring candidates inside `bounds`. A label with places of its own (movable) goes only
 * inside them: one that would stick out is cut off by the column around its figure, or by a
 * plot's clip, and a cut label on a projector is worse than none (its figure's caption or the
 * readouts say the same). A fixed label (a tick, an axis title) stays where it was drawn.
 * Returns the chosen candidate's index per label, or -1: no free place, hide it.
 */
export function placeLabels(labels: readonly LabelSpec[], obstacles: readonly Box[] = [], bounds?: Box): number[] {
  const order = labels.map((_, i) => i).sort((a, b) => labels[b]!.priority - labels[a]!.priority || a - b);
  const blocks = obstacles.filter((b) => Number.isFinite(b.x + b.y + b.w + b.h));
  const placed: Box[] = [];
  const out = labels.map(() => -1);
  for (const i of order) {
    const cands = labels[i]!.candidates;
    // a label with nowhere else to go (a tick) is not hidden for a mark drawn over it
    const movable = labels[i]!.movable ?? cands.length > 1;
    const free = (c: Box): boolean => Number.isFinite(c.x + c.y + c.w + c.h) && !placed.some((p) => intersects(c, p)) && !(movable && blocks.some((p) => intersects(c, p)));
    const within = labels[i]!.bounds ?? bounds;
    let k = within ? cands.findIndex((c) => inside(c, within) && free(c)) : -1;
    if (k < 0 && !(within && movable)) k = cands.findIndex(free);
    out[i] = k;
    if (k >= 0) placed.push(cands[k]!);
  }
  return out;
}

export type Place = 'n' | 's' | 'e' | 'w' | 'ne' | 'nw' | 'se' | 'sw' | 'up' | 'down';
const PLACES = new Set<string>(['n', 's', 'e', 'w', 'ne', 'nw', 'se', 'sw', 'up', 'down']);

/** Parse data-place; unknown words are ignored (bad input never throws). */
export function parsePlaces(s: string | null | undefined, hasAnchor: boolean): Place[] {
  if (s === null || s === undefined) return hasAnchor ? ['ne', 'nw', 'se', 'sw', 'e', 'w', 'n', 's'] : ['up', 'down'];
  return s.split(/[\s,]+/).filter((w): w is Place => PLACES.has(w) && (hasAnchor || w === 'up' || w === 'down'));
}

/**
 * The box as drawn, then the same box at each place. Around an anchor the nearest edge is a
 * small gap from it, so a label never leaves what it labels by more than its own height.
 */
export function candidatesOf(box: Box, places: readonly Place[], anchor?: readonly [number, number]): Box[] {
  const { w, h } = box;
  const g = Math.min(0.3 * h, 6);
  const out: Box[] = [box];
  for (const p of places) {
    if (p === 'up' || p === 'down') {
      out.push({ ...box, y: box.y + (p === 'up' ? -h : h) });
      continue;
    }
    if (!anchor) continue;
    const [ax, ay] = anchor;
    const x = p.includes('e') ? ax + g : p.includes('w') ? ax - g - w : ax - w / 2;
    const y = p.includes('n') ? ay - g - h : p.includes('s') ? ay + g : ay - h / 2;
    out.push({ x, y, w, h });
  }
  return out;
}

/**
 * The box moved the least distance that brings it inside `bounds`, on each axis where it fits;
 * null when it is inside already (or fits on neither axis). A label drawn past its figure's edge
 * (an axis title wider than the plot, a mark's label near the side) is cut off by the column
 * that scrolls around the figure: this is where it can go instead.
 */
export function clampInto(box: Box, bounds: Box): Box | null {
  const along = (x: number, w: number, lo: number, size: number): number => (w <= size ? Math.min(Math.max(x, lo), lo + size - w) : x);
  const x = along(box.x, box.w, bounds.x, bounds.w), y = along(box.y, box.h, bounds.y, bounds.h);
  return x === box.x && y === box.y ? null : { ...box, x, y };
}

const rectOf = (r: DOMRect): Box => ({ x: r.left, y: r.top, w: r.width, h: r.height });

/**
 * Where a text can be seen on screen: its figure, or the rectangle of the clip-path around it
 * (a plot's area: its layers are clipped to the axes). Plot writes clip-path="url(#id)".
 */
function visibleBox(t: SVGTextElement, figure: Box): Box {
  const g = t.closest<SVGGraphicsElement>('[clip-path]');
  const r = g?.ownerSVGElement?.querySelector<SVGRectElement>(`${g.getAttribute('clip-path')!.slice(4, -1)} rect`);
  const m = g?.getScreenCTM();
  if (!r || !m) return figure;
  const b = r.getBBox(), a = new DOMPoint(b.x, b.y).matrixTransform(m), z = new DOMPoint(b.x + b.width, b.y + b.height).matrixTransform(m);
  return { x: a.x, y: a.y, w: z.x - a.x, h: z.y - a.y };
}

/** Undo what an earlier pass did, so that every pass starts from the labels as drawn. */
function reset(t: SVGTextElement): void {
  if (t.hasAttribute('data-hidden-label')) {
    t.removeAttribute('data-hidden-label');
    t.style.visibility = '';
  }
  const base = t.getAttribute('data-fitted');
  if (base !== null) {
    t.removeAttribute('data-fitted');
    t.style.fontSize = base;
  }
  if (t.style.translate) t.style.translate = '';
}

/** The smallest share of its own size that fit() sets a text to. */
export const FIT_MIN = 0.6;

/**
 * A text wider (or taller) than where it shows (an axis title longer than a narrow plot) is set
 * smaller until it fits, down to FIT_MIN of its size: on a projector, a smaller line beats one
 * cut off at the side of its column. data-fitted keeps the size it had (its inline font-size,
 * FigureText's), for reset(). Returns its box on screen afterwards.
 */
function fit(t: SVGTextElement, cs: CSSStyleDeclaration, box: Box, within: Box, ctm: DOMMatrix | null): Box {
  // data-fit-width: the most it may take, in its parent's units (a column header of its cell)
  const own = Number(t.getAttribute('data-fit-width'));
  const room = own > 0 && ctm ? Math.min(within.w, own * Math.abs(ctm.a)) : within.w;
  const k = Math.min(room / box.w, within.h / box.h);
  const size = parseFloat(cs.fontSize);
  if (!(k < 1) || !(size > 0)) return box;
  t.setAttribute('data-fitted', t.style.fontSize);
  t.style.fontSize = `${(size * Math.max(FIT_MIN, 0.98 * k)).toFixed(2)}px`;
  return rectOf(t.getBoundingClientRect());
}

/**
 * Measure the visible text of `root` and move each label that overlaps one placed before it to
 * a free candidate, or hide it (visibility: hidden, data-hidden-label). Needs a rendered root:
 * detached, every box is empty and nothing changes.
 */
export function declutter(root: SVGSVGElement): void {
  const texts = [...root.querySelectorAll('text')];
  texts.forEach(reset);
  const bounds = rectOf(root.getBoundingClientRect());
  const items: Array<{ t: SVGTextElement; box: Box; within: Box; ctm: DOMMatrix | null }> = [];
  for (const t of texts) {
    if (!(t.textContent ?? '').trim()) continue;
    const cs = getComputedStyle(t);
    if (cs.visibility !== 'visible' || cs.display === 'none') continue;
    const drawn = rectOf(t.getBoundingClientRect());
    if (!(drawn.w > 0 && drawn.h > 0)) continue;
    // where it shows: the figure, or the plot area that clips it
    const within = visibleBox(t, bounds);
    const ctm = (t.parentNode as SVGGraphicsElement | null)?.getScreenCTM?.() ?? null;
    items.push({ t, box: fit(t, cs, drawn, within, ctm), within, ctm });
  }
  if (!items.length) return;
  const obstacles: Box[] = [];
  for (const o of root.querySelectorAll<SVGGraphicsElement>('[data-obstacle]')) {
    if (getComputedStyle(o).visibility !== 'visible') continue;
    obstacles.push(rectOf(o.getBoundingClientRect()));
  }
  const specs: LabelSpec[] = items.map(({ t, box, within, ctm }) => {
    const a = (t.getAttribute('data-anchor') ?? '').split(/[\s,]+/).map(Number);
    let anchor: [number, number] | undefined;
    if (ctm && a.length === 2 && a.every(Number.isFinite)) {
      const p = new DOMPoint(a[0], a[1]).matrixTransform(ctm);
      anchor = [p.x, p.y];
    }
    const priority = Number(t.getAttribute('data-priority') ?? 0);
    const candidates = candidatesOf(box, parsePlaces(t.getAttribute('data-place'), !!anchor), anchor);
    // each place pulled inside where the label shows where it would stick out (placeLabels
    // prefers the inside); not an axis tick's number (a tick label with no other place): it
    // stays at its tick
    const tickNumber = t.getAttribute('data-text') === 'tick' && t.getAttribute('data-place') === '';
    const pulled = tickNumber ? [] : candidates.map((c) => clampInto(c, within)).filter((c): c is Box => c !== null);
    return { candidates: [...candidates, ...pulled], priority: Number.isFinite(priority) ? priority : 0, movable: candidates.length > 1, bounds: within };
  });
  const chosen = placeLabels(specs, obstacles, bounds);
  chosen.forEach((k, i) => {
    const { t, box, ctm } = items[i]!;
    if (k < 0) {
      t.style.visibility = 'hidden';
      t.setAttribute('data-hidden-label', '');
    } else if (k > 0) {
      // the shift is measured on screen; translate works in the parent's user units
      const c = specs[i]!.candidates[k]!;
      const sx = ctm?.a || 1, sy = ctm?.d || 1;
      t.style.translate = `${((c.x - box.x) / sx).toFixed(2)}px ${((c.y - box.y) / sy).toFixed(2)}px`;
    }
  });
}
