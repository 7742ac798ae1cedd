import { GLView } from '../gl/view.ts';
import { parseQuery, serializeQuery, type Notice } from '../params/url.ts';
import { SHELL_PARAMS, withCommon, type ParamValue, type ParamValues, type Schema } from '../params/schema.ts';
import { splitQuery } from '../params/url.ts';
import { Announcer } from '../ui/announce.ts';
import { buildControls, type ControlSet } from '../ui/controls.ts';
import { h } from '../ui/dom.ts';
import type { NoticeArea } from '../ui/notices.ts';
import { Readout } from '../ui/readout.ts';
import { applyLayout, markPrimary, type Layout } from './layout.ts';
import type { FigureOptions, PanelHost, PanelInstance, PanelMeta, PanelModule } from './panel.ts';

export interface MountOptions {
  /** the address should follow the state (the page's own panel; not an embedded element) */
  onQueryChange?: (query: string) => void;
  notices: NoticeArea;
  /** after each frame, with the values it shows (the page follows the theme) */
  onFrame?: (values: ParamValues) => void;
  /** the title's heading level: 1 where the panel is the page, 2 (default) inside another page */
  headingLevel?: 1 | 2;
  /**
   * The layout when the address names none: the page's answer (stage in lecture mode, with
   * theme=projector and in full screen). Default: document.
   */
  autoLayout?: (values: ParamValues) => Layout;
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
  const schema = withCommon(mod.schema);
  const parsed = parseQuery(query, schema);
  parsed.notices.push(...checkControlNames(parsed.values, schema));
  let values: ParamValues = parsed.values;
  const views = new Map<string, GLView>();
  const readouts: Readout[] = [];

  const root = h('section', { 'data-panel': meta.id, class: 'panel', 'aria-labelledby': `title-${meta.id}` });
  const drawerId = `drawer-${meta.id}-${Math.random().toString(36).slice(2, 8)}`;
  // the menu holds what a projected screen has no room for: the description and the tools
  const menuButton = h('button', { type: 'button', class: 'menu-button', 'data-action': 'menu', 'aria-expanded': 'false', 'aria-controls': drawerId, text: 'Menu' });
  const header = h('header', { class: 'panel-header' }, h(o.headingLevel === 1 ? 'h1' : 'h2', { id: `title-${meta.id}`, text: meta.title }), menuButton);
  const toolbarSlot = h('div', { class: 'toolbar-slot' });
  const drawer = h('div', { class: 'panel-drawer', id: drawerId }, h('p', { class: 'panel-summary', text: meta.summary }), toolbarSlot);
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
  const currentLayout = (): Layout => (layoutGiven ? (values.layout as Layout) : (o.autoLayout?.(values) ?? 'document'));
  const relayout = (): void => {
    layout = currentLayout();
    applyLayout(root, layout);
  };
  const resizeObserver = new ResizeObserver(() => relayout());
  resizeObserver.observe(body);
  const onFullscreen = (): void => invalidate(['layout']);
  document.addEventListener('fullscreenchange', onFullscreen);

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
    for (const n of ns) o.notices.show(n.message, undefined, root);
  };

  /** the state as a query; an explicit layout=document stays (without it the page may choose stage) */
  const stateQuery = (): string => {
    const q = serializeQuery(values, schema);
    return layoutGiven && values.layout === 'document' ? `${q}${q ? '&' : ''}layout=document` : q;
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
    const changed = pending;
    pending = new Set();
    gammaNote.hidden = values.gamma !== true;
    root.classList.toggle('embedded', values.embed === true);
    root.dataset.theme = String(values.theme ?? 'default');
    if (currentLayout() !== layout || changed.has('layout')) relayout();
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
      if (k === 'layout') layoutGiven = true;
    }
    values = next;
    announceNext = true;
    if (!fromControl) controls.show(values);
    writeQuery();
    invalidate(names);
  };

  const key = checkedKey(mod.key, schema, meta.id);
  const controls: ControlSet = buildControls(schema, {
    key,
    onChange: (name, value) => {
      apply({ [name]: value }, true);
      controls.show(values);
    },
    onInvalid: (name, given, used) => {
      const p = schema.find((q) => q.name === name)!;
      o.notices.show(`${p.label}: “${given.slice(0, 40)}” cannot be used; using ${Array.isArray(used) ? used.join(',') : String(used)} instead.`, undefined, root);
    },
  });
  // one landmark per panel: several panels on one course page must be told apart
  controls.element.setAttribute('aria-label', `Parameters of ${meta.title}`);
  controlsBox.append(controls.element);
  controls.show(values);

  const summaries = new WeakMap<HTMLElement, HTMLElement>();
  const declare = (element: HTMLElement, f: FigureOptions = {}): void => {
    const parent = f.primary ? primarySlot : figures;
    if (f.before && f.before.parentElement === parent) parent.insertBefore(element, f.before);
    else if (element.parentElement !== parent) parent.append(element);
    if (f.primary) markPrimary(element);
  };

  const host: PanelHost = {
    root,
    figures,
    side,
    values: () => values,
    set: (changes) => apply(changes, false),
    notify: (message, key) => o.notices.show(message, key === undefined ? undefined : `${meta.id}:${key}`, root),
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
      o.notices.dropOwner(root, true); // the last address's notices go with it
      showNotices(r.notices);
      const wasGiven = layoutGiven;
      layoutGiven = givesLayout(q);
      showNotices(checkControlNames(r.values, schema));
      const changed = schema.filter((p) => JSON.stringify(r.values[p.name]) !== JSON.stringify(values[p.name])).map((p) => p.name);
      if (!changed.length) {
        if (wasGiven !== layoutGiven) invalidate(['layout']);
        return;
      }
      values = r.values;
      announceNext = true;
      controls.show(values);
      invalidate(changed);
    },
    set: (changes) => apply(changes, false),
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

/** The panel's key group, without names its schema lacks (a slip in a panel is a console warning). */
function checkedKey(key: readonly string[] | undefined, schema: Schema, id: string): string[] {
  const known = (key ?? []).filter((n) => schema.some((p) => p.name === n));
  if (import.meta.env?.DEV && known.length !== (key ?? []).length) console.warn(`panel ${id}: key controls ${(key ?? []).join(',')} name a parameter it does not have`);
  return known;
}

/**
 * `controls=a,b` may name only the panel's own controls: unknown names are dropped (in place)
 * with a notice that says which, and what is shown instead.
 */
function checkControlNames(values: ParamValues, schema: Schema): Notice[] {
  const given = typeof values.controls === 'string' && values.controls ? values.controls.split(',') : [];
  const own = (n: string): boolean => schema.some((p) => p.name === n && !SHELL_PARAMS.has(n));
  const bad = given.filter((n) => !own(n));
  if (!bad.length) return [];
  const kept = given.filter(own);
  values.controls = kept.join(',');
  const used = kept.length ? kept.join(',') : 'every control';
  return [{ param: 'controls', given: given.join(','), used, message: `controls names ${bad.map((b) => `“${b.slice(0, 40)}”`).join(', ')}, which ${bad.length === 1 ? 'is not a control' : 'are not controls'} of this panel; showing ${used} instead.` }];
}
