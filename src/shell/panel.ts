import type { GLView } from '../gl/view.ts';
import type { PanelValues, ParamName, ParamValues, Schema } from '../params/schema.ts';
import type { Notice } from '../params/url.ts';
import type { Readout } from '../ui/readout.ts';

/**
 * What every route knows of a panel without loading it (src/panels/registry.ts). Its one-line
 * summary is in its folder's summary.ts: the home page and the panel itself load it, no other route.
 */
export interface PanelMeta {
  id: string;
  title: string;
  /** position on the home page (lecture order) */
  order: number;
}

/** What the shell gives a panel; V: its values (PanelValues of its schema). */
export interface PanelHost<V = ParamValues> {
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
  values(): V;
  /** change parameters from the panel itself (a drag in a diagram); controls and address follow */
  set(changes: Partial<V>): void;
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

export interface PanelInstance<V = ParamValues> {
  /** show the current state everywhere; `changed` names what changed since the last call */
  update(values: V, changed: ReadonlySet<string>): void | Promise<void>;
  /**
   * Optional: the key readouts in words for screen readers ("n·l = 0.50, 60 degrees from the
   * normal"), spoken (throttled) after a change. Without it the shell reads the first readouts.
   */
  announce?(): string;
  dispose(): void;
}

/**
 * What reconcile returns: the parameters it changed, with their new values, and one notice per
 * value that could not be used (a pure follow-on, as a preset's material, needs none).
 */
export interface Reconciled<V> {
  fixes: Fixes<V>;
  notices: Notice[];
}

/** Some of a panel's values, to be written: a change, or reconcile's fixes. */
export type Fixes<V> = { -readonly [K in keyof V]?: V[K] };

export interface PanelModule<S extends Schema = Schema> {
  schema: S;
  /** one line: what the panel teaches (its menu; the home page lists it too) */
  summary: string;
  /**
   * The key group: the two to four controls the lesson turns on, shown beside the primary
   * figure in every layout (and alone in `compact`).
   */
  key: readonly ParamName<S>[];
  /**
   * Optional: the rules between parameters that the schema's per-parameter checks cannot say
   * (a spot cutoff of 120° is in 0..180 but is neither a cone nor none). Pure and idempotent:
   * of values it returned, it changes nothing. The shell runs it wherever values come in (the
   * address, an embed attribute, a lecture step, a control, the panel's own set) before
   * update and before the address is written, so the address shows what is used and the
   * notice says what was not; a panel never writes parameters back from its update.
   * `changed`: the parameters that just came in (all of them when the panel opens).
   */
  reconcile?(values: PanelValues<S>, changed: ReadonlySet<string>): Reconciled<PanelValues<S>>;
  mount(host: PanelHost<PanelValues<S>>): PanelInstance<PanelValues<S>>;
}
