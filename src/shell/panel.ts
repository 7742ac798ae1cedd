import type { GLView } from '../gl/view.ts';
import type { ParamValue, ParamValues, Schema } from '../params/schema.ts';
import type { Readout } from '../ui/readout.ts';

/** What the home page knows of a panel without loading it. */
export interface PanelMeta {
  id: string;
  title: string;
  /** one line for the home page */
  summary: string;
  /** position on the home page (lecture order) */
  order: number;
}

/** What the shell gives a panel. */
export interface PanelHost {
  /** `<section data-panel="id">` */
  readonly root: HTMLElement;
  /**
   * Where views, diagrams and plots go. Add them with figure() (or view()), in priority order:
   * the shell lays them out (document, stage, compact); a panel never styles its own page.
   */
  readonly figures: HTMLElement;
  /** beside the controls: readouts and explanations */
  readonly side: HTMLElement;
  /** the current (valid) parameter values */
  values(): ParamValues;
  /** change parameters from the panel itself (a drag in a diagram); controls and address follow */
  set(changes: Record<string, ParamValue>): void;
  /** a message for the role="alert" notice area; with a key it replaces the last of that key */
  notify(message: string | null, key?: string): void;
  /**
   * Declare a figure, in priority order. `primary`: the one figure that carries the lesson
   * (exactly one per panel); `mark` is the element that gets data-primary (default: the
   * figure's first canvas[data-view], [data-plot] or svg, else the figure itself). Returns it.
   */
  figure<E extends HTMLElement>(element: E, o?: FigureOptions): E;
  /** a WebGL2 view owned by the panel (a figure, as figure() declares it); disposed with it */
  view(name: string, label: string, o?: FigureOptions & { parent?: HTMLElement }): GLView;
  /**
   * A figure that shows nothing at the current values (a falloff curve flat at 1) collapses to
   * this one-line summary until it does; null shows the figure again.
   */
  collapse(figure: HTMLElement, summary: string | null): void;
  /**
   * Make another figure the primary one at run time, for a panel whose lesson changes with a
   * parameter (one view, or a row of views compared side by side; the mesh, or the stimulus).
   * The figure that holds `element` (the element itself, or a figure it is part of) takes the
   * primary place, and `element` is marked data-primary as figure() marks it; the figure that
   * was there goes back among the others, before `o.before` (default: first). The layout follows.
   */
  setPrimary(element: HTMLElement, o?: { before?: Element | null }): void;
  readout(name: string, label: string, format?: (x: number) => string): Readout;
  /** redraw with the current values (a size change, a restored context) */
  invalidate(): void;
}

export interface FigureOptions {
  primary?: boolean;
  /** where the figure goes inside `figures` (default: appended); the priority follows the order */
  before?: Element | null;
}

export interface PanelInstance {
  /** show the current state everywhere; `changed` names what changed since the last call */
  update(values: ParamValues, changed: ReadonlySet<string>): void | Promise<void>;
  /**
   * Optional: the key readouts in words for screen readers ("n·l = 0.50, 60 degrees from the
   * normal"), spoken (throttled) after a change. Without it the shell reads the first readouts.
   */
  announce?(): string;
  dispose(): void;
}

export interface PanelModule {
  schema: Schema;
  /**
   * The key group: the two to four controls the lesson turns on, shown beside the primary
   * figure in every layout (and alone in `compact`).
   */
  key: readonly string[];
  mount(host: PanelHost): PanelInstance;
}
