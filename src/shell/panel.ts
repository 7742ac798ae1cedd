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
  /** where views, diagrams and plots go */
  readonly figures: HTMLElement;
  /** beside the controls: readouts and explanations */
  readonly side: HTMLElement;
  /** the current (valid) parameter values */
  values(): ParamValues;
  /** change parameters from the panel itself (a drag in a diagram); controls and address follow */
  set(changes: Record<string, ParamValue>): void;
  /** a message for the role="alert" notice area; with a key it replaces the last of that key */
  notify(message: string | null, key?: string): void;
  /** a WebGL2 view owned by the panel; disposed with it */
  view(name: string, label: string): GLView;
  readout(name: string, label: string, format?: (x: number) => string): Readout;
  /** redraw with the current values (a size change, a restored context) */
  invalidate(): void;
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
  mount(host: PanelHost): PanelInstance;
}
