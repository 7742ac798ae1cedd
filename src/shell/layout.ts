/**
 * The shell's three layouts (CONTRACT.md, "Layout and trimming"). Panels declare their figures
 * (one primary) and their key controls; this module sizes them, so that a panel is
 * projector-ready by construction and never styles its own page.
 *
 * - document: the page scrolls; the primary figure and the key controls come first.
 * - stage: one screen, no scrolling; the primary figure as large as its box allows (whole,
 *   never cropped), the key controls beside it (below it on a portrait screen), the other
 *   figures in what is left (a column that scrolls on its own).
 * - compact: the primary figure and the key controls only, for a course page's column.
 *
 * The sizes are set as CSS custom properties and inline sizes on the figures; views follow
 * their box (GLView's ResizeObserver), plots re-lay out to theirs.
 */
import { TEXT_SCALE_EVENT } from '../plot/figure-text.ts';

export type Layout = 'document' | 'stage' | 'compact';

/**
 * Figure text for a hall: on a stage, tick labels of 0.86 % and labels of 1.08 % of the
 * screen's width (16.5 and 20.7 px at 1920), never under 14 and 16 px; elsewhere the plots'
 * own 12 / 14 px. Plain px, so that a figure can read them (a custom property is not computed).
 */
export function textScale(layout: Layout, viewportWidth: number): { tick: number; label: number } | null {
  if (layout !== 'stage') return null;
  const r = (x: number): number => Math.round(x * 10) / 10;
  return { tick: r(Math.max(14, 0.0086 * viewportWidth)), label: r(Math.max(16, 0.0108 * viewportWidth)) };
}

function applyTextScale(root: HTMLElement, layout: Layout): void {
  const t = textScale(layout, window.innerWidth);
  const set = root.dataset.textScale ?? ''; // what the shell set last ('' : nothing of its own)
  const want = t ? `${t.tick}/${t.label}` : '';
  if (set === want) return;
  if (t) {
    root.style.setProperty('--tick-text', `${t.tick}px`);
    root.style.setProperty('--label-text', `${t.label}px`);
    root.dataset.textScale = want;
  } else {
    // back to the figures' own sizes, or to what the page around the panel sets
    root.style.removeProperty('--tick-text');
    root.style.removeProperty('--label-text');
    delete root.dataset.textScale;
  }
  for (const svg of root.querySelectorAll('svg')) svg.dispatchEvent(new Event(TEXT_SCALE_EVENT));
}

/** Gaps and the least width of the controls' column, in CSS px. */
const GAP = 12;
const SIDE_MIN = 300;
const SIDE_MAX = 440;
/** a third column for the other figures only when it can show them at a useful size */
const FIGURES_MIN = 260;

/**
 * Mark the primary figure of `figure` with data-primary (CONTRACT.md: exactly one per panel).
 * A row of views compared side by side (an element with data-views="N", e.g. flat | Gouraud |
 * Phong) is marked as a whole: it is the figure that carries the lesson.
 */
export function markPrimary(figure: HTMLElement | SVGElement): void {
  const target = figure.matches('canvas[data-view], [data-plot], [data-views]') ? figure : (figure.querySelector('[data-views], canvas[data-view], [data-plot], svg') ?? figure);
  target.setAttribute('data-primary', '');
}

/** Views in a compared row, and the gap between them (CSS px). */
const ROW_GAP = 8;
function rowCount(mark: Element): number {
  return mark instanceof HTMLElement && mark.dataset.views ? Math.max(1, Number(mark.dataset.views) || 1) : 0;
}

/** The aspect (width / height) the primary figure wants: 1 for a view, the viewBox for SVG. */
function aspectOf(mark: Element): number {
  const n = rowCount(mark);
  if (n) return n + 0.02 * (n - 1); // n square views and their gaps (a little wider than n)
  if (mark instanceof HTMLCanvasElement) return 1;
  if (mark instanceof SVGSVGElement) {
    const natural = mark.dataset.aspect ? Number(mark.dataset.aspect) : NaN;
    if (natural > 0) return natural;
    const vb = mark.viewBox?.baseVal;
    if (vb && vb.width > 0 && vb.height > 0) return vb.width / vb.height;
  }
  return 4 / 3;
}

export interface Box {
  width: number;
  height: number;
}

export interface StageSizes {
  /** the primary figure's drawn size (excluding its caption) */
  primary: Box;
  /** grid columns and areas of .panel-body */
  columns: string;
  rows: string;
  areas: string;
  /** the size views get in the figures column */
  secondaryView: number;
}

/**
 * The stage's arithmetic, pure so that it can be tested: the largest primary figure of aspect
 * `aspect` in a body of `body` (caption `caption` px tall below it) that leaves the controls
 * their column (landscape) or their rows (portrait).
 */
export function stageSizes(body: Box, aspect: number, caption: number, maxShare = 0.72): StageSizes {
  const W = Math.max(1, body.width), H = Math.max(1, body.height);
  if (W >= H * 1.05) {
    const maxW = Math.max(120, Math.min(W * maxShare, W - SIDE_MIN - 2 * GAP));
    let h = Math.max(60, H - caption);
    let w = h * aspect;
    if (w > maxW) {
      w = maxW;
      h = w / aspect;
    }
    w = Math.floor(w);
    h = Math.floor(h);
    const rest = W - w - 2 * GAP;
    const side = Math.min(SIDE_MAX, Math.max(SIDE_MIN, rest - FIGURES_MIN - GAP));
    const three = rest - side - GAP >= FIGURES_MIN;
    const figW = three ? rest - side - GAP : side;
    return {
      primary: { width: w, height: h },
      columns: three ? `${w}px ${side}px minmax(0, 1fr)` : `${w}px minmax(0, 1fr)`,
      rows: three ? 'minmax(0, 1fr)' : 'minmax(0, auto) minmax(0, 1fr)',
      areas: three ? '"primary side figures"' : '"primary side" "primary figures"',
      secondaryView: Math.floor(Math.max(120, Math.min(figW - 16, H * 0.6, 560))),
    };
  }
  // portrait (a phone): the picture on top, the key controls below it
  let w = W;
  let h = w / aspect;
  const maxH = Math.max(120, (H - caption) * 0.55);
  if (h > maxH) {
    h = maxH;
    w = h * aspect;
  }
  w = Math.floor(w);
  h = Math.floor(h);
  return {
    primary: { width: w, height: h },
    columns: 'minmax(0, 1fr)',
    rows: 'auto minmax(0, 1fr) minmax(0, auto)',
    areas: '"primary" "side" "figures"',
    secondaryView: Math.floor(Math.max(120, Math.min(W - 16, 360))),
  };
}

/** Compact: the primary figure beside its key controls in a course page's column (or above them when narrow). */
export function compactSizes(width: number, aspect: number): { primary: Box; beside: boolean } {
  const W = Math.max(1, width);
  const beside = W >= 560;
  const maxW = beside ? Math.min(W * 0.58, 440) : Math.min(W, 420);
  let w = maxW;
  let h = w / aspect;
  const maxH = 420;
  if (h > maxH) {
    h = maxH;
    w = h * aspect;
  }
  return { primary: { width: Math.floor(w), height: Math.floor(h) }, beside };
}

/** Size one figure: a view through --view-size, an SVG through its own width and height. */
function sizeFigure(slot: HTMLElement, mark: Element | null, box: Box | null): void {
  if (!mark) return;
  const n = rowCount(mark);
  if (n) {
    // each view of the row gets the same square; the row's captions sit below it
    if (box) slot.style.setProperty('--view-size', `${Math.floor(Math.min((box.width - ROW_GAP * (n - 1)) / n, box.height))}px`);
    else slot.style.removeProperty('--view-size');
  } else if (mark instanceof HTMLCanvasElement) {
    if (box) slot.style.setProperty('--view-size', `${Math.floor(Math.min(box.width, box.height))}px`);
    else slot.style.removeProperty('--view-size');
  } else if (mark instanceof SVGSVGElement) {
    mark.style.width = box ? `${box.width}px` : '';
    mark.style.height = box ? `${box.height}px` : '';
    mark.style.maxWidth = box ? 'none' : '';
  }
}

/** The height of the primary figure's caption(s) and other content around the drawn figure. */
function extraHeight(slot: HTMLElement, mark: Element | null): number {
  if (!mark) return 0;
  const slotH = slot.getBoundingClientRect().height;
  const markH = mark.getBoundingClientRect().height;
  return Math.max(0, Math.ceil(slotH - markH));
}

/**
 * Lay out a mounted panel's section for `layout`. Called when the layout changes and when the
 * panel's box changes size (ResizeObserver); cheap when nothing changed.
 */
export function applyLayout(root: HTMLElement, layout: Layout): void {
  root.dataset.layout = layout;
  applyTextScale(root, layout);
  const body = root.querySelector<HTMLElement>(':scope > .panel-body');
  const slot = body?.querySelector<HTMLElement>(':scope > .primary-slot');
  const figures = body?.querySelector<HTMLElement>(':scope > .figures');
  if (!body || !slot || !figures) return;
  const mark = slot.querySelector('[data-primary]');
  if (mark instanceof HTMLElement && rowCount(mark)) {
    mark.style.width = '';
    mark.classList.remove('wrapped');
  }
  if (layout === 'document') {
    for (const p of ['grid-template-columns', 'grid-template-rows', 'grid-template-areas']) body.style.removeProperty(p);
    sizeFigure(slot, mark, null);
    figures.style.removeProperty('--view-size');
    return;
  }
  const aspect = mark ? aspectOf(mark) : 1;
  if (layout === 'compact') {
    for (const p of ['grid-template-rows', 'grid-template-areas']) body.style.removeProperty(p);
    const c = compactSizes(body.clientWidth, aspect);
    body.style.gridTemplateColumns = c.beside ? `${c.primary.width}px minmax(0, 1fr)` : 'minmax(0, 1fr)';
    body.classList.toggle('stacked', !c.beside);
    sizeFigure(slot, mark, c.primary);
    return;
  }
  // stage: measure what the caption takes at the current width, size, and measure once more
  // (a wider figure wraps its caption onto fewer lines)
  const box = { width: body.clientWidth, height: body.clientHeight };
  const n = rowCount(mark!);
  if (n && mark instanceof HTMLElement) {
    stageRow(body, slot, figures, mark, n, box);
    return;
  }
  let extra = extraHeight(slot, mark);
  for (let pass = 0; pass < 2; pass++) {
    const s = stageSizes(box, aspect, extra);
    setGrid(body, s);
    sizeFigure(slot, mark, s.primary);
    figures.style.setProperty('--view-size', `${s.secondaryView}px`);
    const next = extraHeight(slot, mark);
    if (Math.abs(next - extra) <= 2) break;
    extra = next;
  }
}

function setGrid(body: HTMLElement, s: StageSizes): void {
  body.style.gridTemplateColumns = s.columns;
  body.style.gridTemplateRows = s.rows;
  body.style.gridTemplateAreas = s.areas;
}

/**
 * The best grid for a row of n compared views: c columns and ceil(n / c) rows, the one whose
 * squares are largest (five spheres in one row are small; three over two fill a 16:9 screen).
 */
export function bestRowGrid(n: number, fit: (aspect: number, rows: number) => Box): { columns: number; rows: number; side: number } {
  let best = { columns: n, rows: 1, side: 0 };
  for (let c = n; c >= 1; c--) {
    const r = Math.ceil(n / c);
    const b = fit((c + (c - 1) * (ROW_GAP / 400)) / r, r);
    const side = Math.floor(Math.min((b.width - ROW_GAP * (c - 1)) / c, (b.height - ROW_GAP * (r - 1)) / r));
    if (side > best.side) best = { columns: c, rows: r, side };
  }
  return best;
}

function stageRow(body: HTMLElement, slot: HTMLElement, figures: HTMLElement, row: HTMLElement, n: number, box: Box): void {
  const views = [...row.querySelectorAll<HTMLElement>(':scope > .view')];
  // The views' captions are measured at the widths they have now, which the last layout set:
  // lay out, measure again, until the grid stands (at most three passes). One pass left the
  // grid to whatever came before: a step reached from another step got another grid than the
  // same address opened directly.
  let last = '';
  for (let pass = 0; pass < 3; pass++) {
    // what each view adds below its square (its caption, a button), and what the slot adds around the row
    const below = Math.max(0, ...views.map((v) => v.getBoundingClientRect().height - (v.querySelector('canvas')?.getBoundingClientRect().height ?? 0)));
    const around = Math.max(0, slot.getBoundingClientRect().height - row.getBoundingClientRect().height);
    // 0.8: a compared row may take more of the width than one figure (the controls need ~300 px)
    const grid = bestRowGrid(n, (aspect, rows) => stageSizes(box, aspect, around + rows * below, 0.8).primary);
    const key = `${grid.columns}x${grid.rows}`;
    if (key === last) break;
    last = key;
    const s = stageSizes(box, (grid.columns + (grid.columns - 1) * (ROW_GAP / 400)) / grid.rows, around + grid.rows * below, 0.8);
    setGrid(body, s);
    slot.style.setProperty('--view-size', `${grid.side}px`);
    row.style.width = `${grid.columns * grid.side + (grid.columns - 1) * ROW_GAP}px`;
    row.classList.toggle('wrapped', grid.rows > 1);
    figures.style.setProperty('--view-size', `${s.secondaryView}px`);
  }
}
