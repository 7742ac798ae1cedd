import { GLView } from '../gl/view.ts';
import { parseQuery, serializeQuery, type Notice } from '../params/url.ts';
import { withCommon, type ParamValue, type ParamValues, type Schema } from '../params/schema.ts';
import { Announcer } from '../ui/announce.ts';
import { buildControls, type ControlSet } from '../ui/controls.ts';
import { h } from '../ui/dom.ts';
import type { NoticeArea } from '../ui/notices.ts';
import { Readout } from '../ui/readout.ts';
import type { PanelHost, PanelInstance, PanelMeta, PanelModule } from './panel.ts';

export interface MountOptions {
  /** the address should follow the state (the page's own panel; not an embedded element) */
  onQueryChange?: (query: string) => void;
  notices: NoticeArea;
  /** after each frame, with the values it shows (the page follows the theme) */
  onFrame?: (values: ParamValues) => void;
  /** the title's heading level: 1 where the panel is the page, 2 (default) inside another page */
  headingLevel?: 1 | 2;
}

export interface MountedPanel {
  readonly root: HTMLElement;
  readonly schema: Schema;
  readonly views: ReadonlyMap<string, GLView>;
  values(): ParamValues;
  /** apply a new query (the address changed, an attribute changed) */
  setQuery(query: string): void;
  /** change parameters as a control would (the toolbar's theme switch); the address follows */
  set(changes: Record<string, ParamValue>): void;
  /** the current state as a query: the values that differ from the defaults */
  query(): string;
  /** the aria-live region of key readouts */
  readonly announcer: Announcer;
  dispose(): void;
}

/**
 * Build a panel's section, its controls from the schema, and run its draw-on-demand loop:
 * data-ready is removed when something changes and set again once the frame is drawn.
 */
export function mountPanel(container: HTMLElement, meta: PanelMeta, mod: PanelModule, query: string, o: MountOptions): MountedPanel {
  const schema = withCommon(mod.schema);
  const parsed = parseQuery(query, schema);
  let values: ParamValues = parsed.values;
  const views = new Map<string, GLView>();
  const readouts: Readout[] = [];

  const root = h('section', { 'data-panel': meta.id, class: 'panel', 'aria-labelledby': `title-${meta.id}` });
  const header = h('header', { class: 'panel-header' }, h(o.headingLevel === 1 ? 'h1' : 'h2', { id: `title-${meta.id}`, text: meta.title }), h('p', { class: 'panel-summary', text: meta.summary }));
  const figures = h('div', { class: 'figures' });
  const side = h('div', { class: 'side' });
  const gammaNote = h('p', { class: 'gamma-note', text: 'Display gamma correction is on: each channel is shown as value^(1/2.2), not as computed.' });
  const controlsBox = h('div', { class: 'panel-controls' });
  const announcer = new Announcer();
  root.append(header, h('div', { class: 'panel-body' }, figures, h('aside', { class: 'panel-side' }, controlsBox, side, gammaNote)), announcer.element);
  container.append(root);

  let pending = new Set<string>(schema.map((p) => p.name));
  let scheduled = false;
  // one update at a time: an update that awaits (shaders loading, a measurement sweep) must
  // not overlap the next, or data-ready could be set while a later state is still drawing
  let running = false;
  let rerun = false;
  let disposed = false;
  let instance: PanelInstance | null = null;
  let announceNext = false;

  // the panel's own sentence, or the first readouts as "label: text"
  const spoken = (): string => {
    const own = instance?.announce?.();
    if (own) return own;
    return readouts.slice(0, 3).map((r) => `${r.element.getAttribute('aria-label') ?? r.name}: ${r.element.textContent ?? ''}`).join('; ');
  };

  const showNotices = (ns: Notice[]): void => {
    for (const n of ns) o.notices.show(n.message);
  };

  const writeQuery = (): void => o.onQueryChange?.(serializeQuery(values, schema));

  const frame = async (): Promise<void> => {
    scheduled = false;
    if (disposed || !instance) return;
    if (running) {
      rerun = true;
      return;
    }
    running = true;
    const changed = pending;
    pending = new Set();
    gammaNote.hidden = values.gamma !== true;
    root.classList.toggle('embedded', values.embed === true);
    root.dataset.theme = String(values.theme ?? 'default');
    try {
      await instance.update(values, changed);
    } catch (e) {
      console.error(e);
      o.notices.show(`Something went wrong while drawing: ${e instanceof Error ? e.message : String(e)}`, 'draw-error');
    }
    running = false;
    if (disposed) return;
    if (rerun) {
      rerun = false;
      if (!scheduled) {
        scheduled = true;
        requestAnimationFrame(() => void frame());
      }
      return;
    }
    if (announceNext) {
      announceNext = false;
      const text = spoken();
      if (text) announcer.say(text);
    }
    o.onFrame?.(values);
    // a view waiting for its context (GLView.resume) is not showing this state yet: the
    // restored event invalidates again
    if (!scheduled && ![...views.values()].some((v) => v.restoring)) root.setAttribute('data-ready', '');
  };

  const invalidate = (names: Iterable<string> = []): void => {
    for (const n of names) pending.add(n);
    root.removeAttribute('data-ready');
    if (!scheduled && !disposed) {
      scheduled = true;
      requestAnimationFrame(() => void frame());
    }
  };

  const apply = (changes: Record<string, ParamValue>, fromControl: boolean): void => {
    const next = { ...values };
    const names: string[] = [];
    for (const [k, v] of Object.entries(changes)) {
      if (!schema.some((p) => p.name === k)) continue;
      next[k] = v;
      names.push(k);
    }
    values = next;
    announceNext = true;
    if (!fromControl) controls.show(values);
    writeQuery();
    invalidate(names);
  };

  const controls: ControlSet = buildControls(schema, {
    onChange: (name, value) => {
      apply({ [name]: value }, true);
      controls.show(values);
    },
    onInvalid: (name, given, used) => {
      const p = schema.find((q) => q.name === name)!;
      o.notices.show(`${p.label}: “${given.slice(0, 40)}” cannot be used; using ${Array.isArray(used) ? used.join(',') : String(used)} instead.`);
    },
  });
  // one landmark per panel: several panels on one course page must be told apart
  controls.element.setAttribute('aria-label', `Parameters of ${meta.title}`);
  controlsBox.append(controls.element);
  controls.show(values);

  const host: PanelHost = {
    root,
    figures,
    side,
    values: () => values,
    set: (changes) => apply(changes, false),
    notify: (message, key) => o.notices.show(message, key === undefined ? undefined : `${meta.id}:${key}`),
    view: (name, label) => {
      const v = new GLView(figures, name, label, {
        notify: (m) => o.notices.show(m, `${meta.id}:view:${name}`),
        invalidate: () => invalidate(['size']),
      });
      views.set(name, v);
      return v;
    },
    readout: (name, label, format) => {
      const r = new Readout(name, label, format);
      readouts.push(r);
      return r;
    },
    invalidate: () => invalidate(['size']),
  };

  instance = mod.mount(host);
  showNotices(parsed.notices);
  if (parsed.notices.length) writeQuery(); // the address now shows what is used
  invalidate();

  return {
    root,
    schema,
    views,
    values: () => values,
    setQuery(q: string) {
      const r = parseQuery(q, schema);
      showNotices(r.notices);
      const changed = schema.filter((p) => JSON.stringify(r.values[p.name]) !== JSON.stringify(values[p.name])).map((p) => p.name);
      if (!changed.length) return;
      values = r.values;
      announceNext = true;
      controls.show(values);
      invalidate(changed);
    },
    set: (changes) => apply(changes, false),
    query: () => serializeQuery(values, schema),
    announcer,
    dispose() {
      if (disposed) return;
      disposed = true;
      announcer.dispose();
      instance?.dispose();
      for (const v of views.values()) v.dispose();
      views.clear();
      root.remove();
    },
  };
}
