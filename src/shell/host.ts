import { GLView } from '../gl/view.ts';
import { serializeQuery } from '../params/url.ts';
import type { PanelValues, ParamValue, Schema } from '../params/schema.ts';
import { splitQuery } from '../params/url.ts';
import { Announcer } from '../ui/announce.ts';
import { buildControls, type ControlSet } from '../ui/controls.ts';
import { h } from '../ui/dom.ts';
import type { NoticeArea } from '../ui/notices.ts';
import { Readout } from '../ui/readout.ts';
import { applyLayout, markPrimary, type Layout } from './layout.ts';
import type { FigureOptions, PanelHost, PanelInstance, PanelMeta, PanelModule } from './panel.ts';
import { panelState } from './values.ts';

export interface MountOptions {
  /** the address should follow the state (the page's own panel; not an embedded element) */
  onQueryChange?: (query: string) => void;
  notices: NoticeArea;
  /** after each frame, with the values it shows (the page follows the theme) */
  onFrame?: (values: PanelValues<Schema>) => void;
  /** the title's heading level: 1 where the panel is the page, 2 (default) inside another page */
  headingLevel?: 1 | 2;
  /**
   * The layout when the address names none: the page's answer (stage in lecture mode, with
   * theme=projector and in full screen). Default: document.
   */
  autoLayout?: (values: PanelValues<Schema>) => Layout;
}

export interface MountedPanel {
  readonly root: HTMLElement;
  readonly schema: Schema;
  readonly views: ReadonlyMap<string, GLView>;
  values(): PanelValues<Schema>;
  /** apply a new query (the address changed, an attribute changed) */
  setQuery(query: string): void;
  /** change parameters as a control would (the toolbar's theme switch); the address follows */
  set(changes: Record<string, ParamValue>): void;
  /** the current state as a query: the values that differ from the defaults */
  query(): string;
  /** the aria-live region of key readouts */
  readonly announcer: Announcer;
  /** where the page puts its toolbar (in the stage layout's menu drawer) */
  readonly toolbarSlot: HTMLElement;
  /** the layout in use now */
  layout(): Layout;
  dispose(): void;
}

/**
 * Build a panel's section, its controls from the schema, and run its draw-on-demand loop:
 * data-ready is removed when something changes and set again once the frame is drawn.
 */
export function mountPanel(container: HTMLElement, meta: PanelMeta, mod: PanelModule, query: string, o: MountOptions): MountedPanel {
  /** a notice of this panel; with a key it replaces the last of that key */
  const notify = (message: string | null, key?: string): void => o.notices.show(message, key === undefined ? undefined : `${meta.id}:${key}`, root);
  const views = new Map<string, GLView>();
  const readouts: Readout[] = [];

  const root = h('section', { 'data-panel': meta.id, class: 'panel', 'aria-labelledby': `title-${meta.id}` });
  const drawerId = `drawer-${meta.id}-${Math.random().toString(36).slice(2, 8)}`;
  // the menu holds what a projected screen has no room for: the description and the tools
  const menuButton = h('button', { type: 'button', class: 'menu-button', 'data-action': 'menu', 'aria-expanded': 'false', 'aria-controls': drawerId, text: 'Menu' });
  const header = h('header', { class: 'panel-header' }, h(o.headingLevel === 1 ? 'h1' : 'h2', { id: `title-${meta.id}`, text: meta.title }), menuButton);
  const toolbarSlot = h('div', { class: 'toolbar-slot' });
  const drawer = h('div', { class: 'panel-drawer', id: drawerId }, h('p', { class: 'panel-summary', text: mod.summary }), toolbarSlot);
  menuButton.addEventListener('click', () => {
    const open = !root.classList.contains('drawer-open');
    root.classList.toggle('drawer-open', open);
    menuButton.setAttribute('aria-expanded', String(open));
  });
  const primarySlot = h('div', { class: 'primary-slot' });
  // on a stage the other figures scroll in their own column: a region the keyboard can reach
  const figures = h('div', { class: 'figures', tabindex: 0, role: 'region', 'aria-label': `Other figures of ${meta.title}` });
  const side = h('div', { class: 'side' });
  const gammaNote = h('p', { class: 'gamma-note', text: 'Display gamma correction is on: each channel is shown as value^(1/2.2), not as computed.' });
  const controlsBox = h('div', { class: 'panel-controls' });
  const announcer = new Announcer();
  const body = h('div', { class: 'panel-body' }, primarySlot, h('aside', { class: 'panel-side' }, controlsBox, side, gammaNote), figures);
  root.append(header, drawer, body, announcer.element);
  container.append(root);

  // the layout the address asked for, or the page's own choice (autoLayout)
  const givesLayout = (q: string): boolean => splitQuery(q).some(([k]) => k === 'layout');
  let layoutGiven = givesLayout(query);
  let layout: Layout = 'document';
  const currentLayout = (): Layout => (layoutGiven ? state.values().layout : (o.autoLayout?.(state.values()) ?? 'document'));
  // The box the layout was computed for: a stage fits the body's width and height, the other
  // layouts its width. When the body changes size after a frame (the window, or the page's own
  // layout arriving with the panel's first frame: html[data-layout]), that frame's figures have
  // the old size: lay out again, draw again, and data-ready waits for it. A GL view says so
  // itself (GLView's own observer); an SVG-only panel (#/raster) was ready at the old size.
  let laidOutFor = '';
  const boxKey = (): string => (layout === 'stage' ? `${body.clientWidth}x${body.clientHeight}` : `${body.clientWidth}`);
  const relayout = (): void => {
    layout = currentLayout();
    applyLayout(root, layout);
    laidOutFor = boxKey();
  };
  const resizeObserver = new ResizeObserver(() => {
    const drawnFor = laidOutFor;
    relayout(); // also when the box is the same: what the last update added may need the room
    if (laidOutFor !== drawnFor) invalidate(['layout']);
  });
  resizeObserver.observe(body);
  const onFullscreen = (): void => invalidate(['layout']);
  document.addEventListener('fullscreenchange', onFullscreen);

  let pending = new Set<string>();
  let scheduled = false;
  // one update at a time: an update that awaits (shaders loading, a measurement sweep) must
  // not overlap the next, or data-ready could be set while a later state is still drawing
  let running = false;
  let rerun = false;
  /** an update has started since the last animation frame (see invalidate) */
  let updatedThisFrame = false;
  let disposed = false;
  let instance: PanelInstance | null = null;
  let announceNext = false;

  // the panel's own sentence, or the first readouts as "label: text"
  const spoken = (): string => {
    const own = instance?.announce?.();
    if (own) return own;
    return readouts.slice(0, 3).map((r) => `${r.element.getAttribute('aria-label') ?? r.name}: ${r.element.textContent ?? ''}`).join('; ');
  };


  /** the state as a query; an explicit layout=document stays (without it the page may choose stage) */
  const stateQuery = (): string => {
    const q = serializeQuery(state.values(), schema);
    return layoutGiven && state.values().layout === 'document' ? `${q}${q ? '&' : ''}layout=document` : q;
  };
  const writeQuery = (): void => o.onQueryChange?.(stateQuery());

  const frame = async (): Promise<void> => {
    scheduled = false;
    if (disposed || !instance) return;
    if (running) {
      rerun = true;
      return;
    }
    running = true;
    if (!updatedThisFrame) {
      updatedThisFrame = true;
      requestAnimationFrame(() => (updatedThisFrame = false));
    }
    const changed = pending;
    pending = new Set();
    const values = state.values();
    gammaNote.hidden = !values.gamma;
    root.classList.toggle('embedded', values.embed);
    root.dataset.theme = values.theme;
    if (currentLayout() !== layout || changed.has('layout')) relayout();
    // the box this frame is drawn for: the last layout's (relayout() and the observer keep it
    // current; reading it here would force a layout after the input handler's DOM changes)
    laidOutFor ||= boxKey();
    try {
      await instance.update(values, changed);
    } catch (e) {
      console.error(e);
      o.notices.show(`Something went wrong while drawing: ${e instanceof Error ? e.message : String(e)}`, 'draw-error', root);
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
    o.onFrame?.(state.values());
    // a view waiting for its context (GLView.resume) is not showing this state yet: the
    // restored event invalidates again
    if (!scheduled && ![...views.values()].some((v) => v.restoring)) root.setAttribute('data-ready', '');
  };

  /**
   * `now`: an input's change (a control, the panel's own set, the shell's). It is drawn at once,
   * at the end of the task that made it, unless an update already ran since the last animation
   * frame (or is still running): then it waits for the next frame, as every other change does,
   * so there is at most one update a frame. A pointer dragging a slider sends its changes at the
   * start of a frame, so their updates run in that frame either way; a key press, a click or a
   * script's change no longer waits up to a frame (16.7 ms at 60 Hz) before any work begins.
   * Other changes (the layout, a restored context, the first frame) wait for the next frame:
   * their sizes come from the layout that frame makes.
   */
  const invalidate = (names: Iterable<string> = [], now = false): void => {
    for (const n of names) pending.add(n);
    root.removeAttribute('data-ready');
    if (!scheduled && !disposed) {
      scheduled = true;
      if (now && !updatedThisFrame && !running) queueMicrotask(() => void frame());
      else requestAnimationFrame(() => void frame());
    }
  };

  /** a control, the panel's own set, the shell's (the theme switch, a lecture glide) */
  const apply = (changes: { readonly [name: string]: ParamValue | undefined }): void => {
    const r = state.change(changes);
    if (r.changed.has('layout')) layoutGiven = true;
    announceNext = true;
    controls.show(state.values());
    writeQuery();
    invalidate(r.changed, true);
  };

  const state = panelState(mod, query, notify);
  const { schema, opened } = state;
  const controls: ControlSet = buildControls(schema, {
    key: mod.key, // names of the panel's own parameters: PanelModule<S> checks them
    onChange: (name, value) => apply({ [name]: value }),
    onInvalid: (name, given, used) => {
      const p = schema.find((q) => q.name === name)!;
      o.notices.show(`${p.label}: “${given.slice(0, 40)}” cannot be used; using ${Array.isArray(used) ? used.join(',') : String(used)} instead.`, undefined, root);
    },
  });
  // one landmark per panel: several panels on one course page must be told apart
  controls.element.setAttribute('aria-label', `Parameters of ${meta.title}`);
  controlsBox.append(controls.element);
  controls.show(state.values());

  const summaries = new WeakMap<HTMLElement, HTMLElement>();
  const declare = (element: HTMLElement, f: FigureOptions = {}): void => {
    const parent = f.primary ? primarySlot : figures;
    if (f.before && f.before.parentElement === parent) parent.insertBefore(element, f.before);
    else if (element.parentElement !== parent) parent.append(element);
    if (f.primary) markPrimary(element);
  };

  const host: PanelHost<PanelValues<Schema>> = {
    root,
    figures,
    side,
    values: state.values,
    set: apply,
    notify,
    figure: (element, f) => {
      declare(element, f);
      return element;
    },
    view: (name, label, f = {}) => {
      const v = new GLView(f.parent ?? (f.primary ? primarySlot : figures), name, label, {
        notify: (m) => o.notices.show(m, `${meta.id}:view:${name}`, root),
        invalidate: () => invalidate(['size']),
      });
      if (!f.parent) declare(v.element, f);
      else if (f.primary) markPrimary(v.canvas);
      views.set(name, v);
      return v;
    },
    collapse: (figure, summary) => {
      let line = summaries.get(figure);
      if (summary === null) {
        figure.hidden = false;
        line?.remove();
        return;
      }
      if (!line) {
        line = h('p', { class: 'figure-summary', 'data-collapsed': figure.querySelector('[data-plot]')?.getAttribute('data-plot') ?? '' });
        summaries.set(figure, line);
      }
      line.textContent = summary;
      if (line.nextSibling !== figure) figure.before(line);
      figure.hidden = true;
    },
    setPrimary: (element, f = {}) => {
      // the figure that holds `element` (itself, or a part of it) takes the primary place
      let figure: HTMLElement = element;
      while (figure.parentElement && figure.parentElement !== primarySlot && figure.parentElement !== figures) figure = figure.parentElement;
      const place = f.before && f.before.parentElement === figures ? f.before : figures.firstChild;
      for (const old of [...primarySlot.children]) if (old !== figure) figures.insertBefore(old, place);
      if (figure.parentElement !== primarySlot) primarySlot.append(figure);
      for (const m of root.querySelectorAll('[data-primary]')) m.removeAttribute('data-primary');
      markPrimary(element);
      relayout();
      invalidate(['size']);
    },
    readout: (name, label, format) => {
      const r = new Readout(name, label, format);
      readouts.push(r);
      return r;
    },
    invalidate: () => invalidate(['size']),
  };

  instance = mod.mount(host);
  relayout();
  if (opened.fixed || opened.notices!.length) writeQuery(); // the address now shows what is used
  invalidate(opened.changed); // every parameter: the first frame draws everything

  return {
    root,
    schema,
    views,
    values: state.values,
    setQuery(q: string) {
      o.notices.dropOwner(root, true); // the last address's notices go with it
      const r = state.read(q);
      const wasGiven = layoutGiven;
      layoutGiven = givesLayout(q);
      if (r.fixed) writeQuery(); // the address shows what is used
      if (!r.changed.size) {
        if (wasGiven !== layoutGiven) invalidate(['layout']);
        return;
      }
      announceNext = true;
      controls.show(state.values());
      invalidate(r.changed);
    },
    set: apply,
    query: stateQuery,
    announcer,
    toolbarSlot,
    layout: () => layout,
    dispose() {
      if (disposed) return;
      disposed = true;
      resizeObserver.disconnect();
      document.removeEventListener('fullscreenchange', onFullscreen);
      o.notices.dropOwner(root); // a notice belongs to the panel (and address) that raised it
      announcer.dispose();
      instance?.dispose();
      for (const v of views.values()) v.dispose();
      views.clear();
      root.remove();
    },
  };
}
