import { declutter } from './declutter.ts';

/** The two text sizes of every figure, in CSS px: the shell sets them per layout. */
export interface TextSizes {
  tick: number;
  label: number;
}

export const DEFAULT_SIZES: TextSizes = { tick: 12, label: 14 };

/** Sent to each SVG figure when the shell changes --tick-text / --label-text. */
export const TEXT_SCALE_EVENT = 'shading-lab:text-scale';

/** A number per element: a text rebuilt identically is still new (it lost the declutter's work). */
const ids = new WeakMap<Element, number>();
let nextId = 0;
function idOf(e: Element): number {
  let id = ids.get(e);
  if (id === undefined) ids.set(e, (id = ++nextId));
  return id;
}

function px(value: string, fallback: number): number {
  const m = /^\s*([\d.]+)px\s*$/.exec(value);
  const v = m ? Number(m[1]) : NaN;
  return v > 0 && v < 500 ? v : fallback;
}

/** --tick-text and --label-text as inherited by `el` (defaults when unset or detached). */
export function textSizes(el: Element): TextSizes {
  if (!el.isConnected) return DEFAULT_SIZES;
  const cs = getComputedStyle(el);
  return { tick: px(cs.getPropertyValue('--tick-text'), DEFAULT_SIZES.tick), label: px(cs.getPropertyValue('--label-text'), DEFAULT_SIZES.label) };
}

/**
 * Keeps a figure's text at the page's text scale and free of overlaps: every <text> gets the
 * tick size (data-text="tick") or the label size (anything else), converted to the SVG's user
 * units, then the labels are decluttered. Runs after each update (call refresh) and whenever
 * the SVG's rendered size changes; skips the work when neither the text nor the size changed.
 */
export class FigureText {
  private queued = false;
  private signature = '';
  private observer: ResizeObserver | null = null;
  /** the last rendered content-box size seen, CSS px */
  size: { width: number; height: number } | null = null;
  /** the text scale, kept until it can have changed (TEXT_SCALE_EVENT, a new size: run(true)) */
  private sizes: TextSizes | null = null;
  /** the observer last saw it with no box (a collapsed figure): nothing to measure or place */
  private hidden = false;

  constructor(
    readonly root: SVGSVGElement,
    /** called first on a size change (a Plot rebuilds itself to the new size) */
    private readonly onResize?: (width: number, height: number) => void,
  ) {
    if (typeof ResizeObserver === 'undefined') return;
    this.observer = new ResizeObserver((entries) => {
      const box = entries[entries.length - 1]?.contentBoxSize?.[0];
      const width = box?.inlineSize ?? root.getBoundingClientRect().width;
      const height = box?.blockSize ?? root.getBoundingClientRect().height;
      if (!(width > 0 && height > 0)) {
        this.hidden = true; // detached or display: none: keep the last layout
        return;
      }
      const old = this.size, reappeared = this.hidden;
      this.hidden = false;
      if (!reappeared && old && Math.abs(old.width - width) < 0.5 && Math.abs(old.height - height) < 0.5) return;
      this.size = { width, height };
      this.onResize?.(width, height);
      this.run(true);
    });
    this.observer.observe(root);
    // the shell changed the text scale (a new layout) without resizing this figure
    root.addEventListener(TEXT_SCALE_EVENT, () => {
      if (this.size) this.onResize?.(this.size.width, this.size.height);
      this.run(true);
    });
  }

  /** After an update: fit and declutter once the caller's synchronous drawing is done. */
  refresh(): void {
    if (this.queued) return;
    this.queued = true;
    queueMicrotask(() => {
      this.queued = false;
      this.run(false);
    });
  }

  /**
   * Sizes first (they change the boxes), then the placement. The text scale and the figure's
   * size are the ones last seen (the shell's event, the resize observer): reading them here,
   * after the caller's drawing, would make the browser lay out and style the page at once, once
   * per figure (7.6 ms of a #/phong change: `node tests/tools/input-latency.mjs --profile phong --dist`
   * a `vite build --minify false`).
   */
  run(force: boolean): void {
    if (force) this.sizes = null;
    const sizes = this.textSizes();
    const scale = this.scale();
    const texts = [...this.root.querySelectorAll('text')];
    for (const t of texts) {
      const cssPx = t.getAttribute('data-text') === 'tick' ? sizes.tick : sizes.label;
      const want = `${+(cssPx / scale).toFixed(3)}px`;
      // a text declutter set smaller to fit keeps that while its own size stands
      const fitted = t.getAttribute('data-fitted');
      if (fitted !== null && fitted !== want) t.removeAttribute('data-fitted');
      if (fitted !== want && t.style.fontSize !== want) t.style.fontSize = want;
    }
    // hidden, every box is empty: placed when the observer sees it again (run(true))
    if (!this.root.isConnected || this.hidden) return;
    const sig = `${scale}|${sizes.tick}|${sizes.label}|` + texts.map((t) => `${idOf(t)}:${t.textContent}@${t.getAttribute('x')},${t.getAttribute('y')},${t.getAttribute('visibility')},${t.getAttribute('transform')},${t.getAttribute('text-anchor')},${t.parentElement?.getAttribute('visibility')}`).join(';') + this.obstacleSignature();
    if (!force && sig === this.signature) return;
    this.signature = sig;
    declutter(this.root);
  }

  /** The page's text sizes (CSS px) this figure uses: the ones last read (run(true) reads them again). */
  textSizes(): TextSizes {
    if (!this.sizes && this.root.isConnected) this.sizes = textSizes(this.root);
    return this.sizes ?? DEFAULT_SIZES;
  }

  /** The tick or label size in the figure's user units, as run() sets it. */
  userSize(tick: boolean): number {
    const sizes = this.textSizes();
    return (tick ? sizes.tick : sizes.label) / this.scale();
  }

  /**
   * CSS px per user unit: from the size the observer saw, or measured before it has seen one. A
   * figure with no box then (collapsed from the start) is hidden until the observer reports a
   * size: it never reports the empty box it started with.
   */
  private scale(): number {
    const vb = this.root.viewBox?.baseVal;
    if (!vb || !(vb.width > 0) || !(vb.height > 0)) return 1;
    let box = this.size;
    if (!box && this.root.isConnected && !this.hidden) {
      const r = this.root.getBoundingClientRect();
      if (r.width > 0 && r.height > 0) box = r;
      else this.hidden = true;
    }
    const s = box ? Math.min(box.width / vb.width, box.height / vb.height) : NaN; // preserveAspectRatio meet
    return s > 0 ? s : 1;
  }

  private obstacleSignature(): string {
    return [...this.root.querySelectorAll('[data-obstacle]')].map((o) => `${o.getAttribute('cx')},${o.getAttribute('cy')},${o.getAttribute('visibility')}`).join(';');
  }

  dispose(): void {
    this.observer?.disconnect();
    this.observer = null;
  }
}
