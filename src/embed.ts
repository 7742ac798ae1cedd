/**
 * The <shading-lab> custom element of CONTRACT.md:
 *
 *   <script type="module" src=".../shading-lab.js"></script>
 *   <shading-lab panel="lambert" params="theta=60"></shading-lab>
 *
 * It loads only its panel's chunk and shaders, lives in its own shadow root (the course page's
 * styles and ids do not leak in or out), sizes to its container (set --view-size on the element
 * for the canvas size), and follows changes of its `panel` and `params` attributes.
 *
 * Browsers keep only about 16 live WebGL contexts per page. An element mounts its panel only
 * while it is on (or near) the screen and releases it, GL contexts included, when it leaves;
 * the element keeps its height meanwhile so the page does not jump, and the state (with the
 * reader's own changes) is restored when it comes back.
 */
import css from './style.css?inline';
import type { ParamValues } from './params/schema.ts';
import { findPanel, loadPanel } from './panels/registry.ts';
import { mountPanel, type MountedPanel } from './shell/host.ts';
import { buildToolbar } from './shell/toolbar.ts';
import { h } from './ui/dom.ts';
import { NoticeArea } from './ui/notices.ts';

const BASE = new URL(/* @vite-ignore */ './', import.meta.url).href;

/** How far outside the viewport a panel is still kept (and mounted ahead of scrolling). */
const MARGIN = '200px';

export class ShadingLabElement extends HTMLElement {
  static readonly observedAttributes = ['panel', 'params'];

  private readonly shadow: ShadowRoot;
  private readonly container: HTMLElement;
  private readonly notices = new NoticeArea();
  private current: MountedPanel | null = null;
  private currentId = '';
  /** the state: the params attribute, then the reader's own changes */
  private state = '';
  private visible = false;
  private token = 0;
  private observer: IntersectionObserver | null = null;

  constructor() {
    super();
    this.shadow = this.attachShadow({ mode: 'open' });
    this.container = h('div', { class: 'shading-lab-root' });
    this.shadow.append(h('style', { text: css }), this.notices.element, this.container);
  }

  /** the mounted panel, or null while the element is off screen */
  get mounted(): MountedPanel | null {
    return this.current;
  }

  /** the current state as a query (what `params` would reopen) */
  get currentParams(): string {
    return this.current?.query() ?? this.state;
  }

  connectedCallback(): void {
    this.state = this.getAttribute('params') ?? '';
    if (!this.style.minHeight && !this.current) this.style.minHeight = '20rem'; // a placeholder until the first mount
    this.observer = new IntersectionObserver((entries) => this.onIntersect(entries), { rootMargin: MARGIN });
    this.observer.observe(this);
  }

  disconnectedCallback(): void {
    this.observer?.disconnect();
    this.observer = null;
    this.visible = false;
    this.release();
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (old === value || !this.observer) return;
    if (name === 'params') {
      this.state = value ?? '';
      if (this.current) this.current.setQuery(this.state);
    } else if (name === 'panel') {
      this.state = this.getAttribute('params') ?? '';
      this.release();
      if (this.visible) void this.mount();
    }
  }

  private onIntersect(entries: IntersectionObserverEntry[]): void {
    const e = entries[entries.length - 1];
    if (!e) return;
    this.visible = e.isIntersecting;
    if (this.visible && !this.current) void this.mount();
    else if (!this.visible) this.release();
  }

  private async mount(): Promise<void> {
    const token = ++this.token;
    const id = (this.getAttribute('panel') ?? '').trim();
    const meta = findPanel(id);
    if (!meta) {
      this.notices.show(id ? `There is no panel “${id.slice(0, 40)}” (the panel attribute of <shading-lab>).` : '<shading-lab> needs a panel attribute, e.g. panel="lambert".', 'panel');
      return;
    }
    this.notices.show(null, 'panel');
    let mod;
    try {
      mod = await loadPanel(id);
    } catch (err) {
      this.notices.show(`The panel “${id}” could not be loaded: ${err instanceof Error ? err.message : String(err)}`, 'panel');
      return;
    }
    if (token !== this.token || !this.visible || this.current) return; // scrolled away or replaced meanwhile
    let settled = false;
    const toolbar = buildToolbar({ meta, mounted: () => this.current, base: BASE, fullscreenTarget: () => this });
    const m = mountPanel(this.container, meta, mod, this.state, {
      notices: this.notices,
      onQueryChange: (q) => {
        this.state = q;
        this.dispatchEvent(new CustomEvent('shading-lab-change', { detail: { panel: id, params: q }, bubbles: true, composed: true }));
      },
      onFrame: (values: ParamValues) => {
        toolbar.sync(values);
        if (!settled) {
          settled = true;
          this.style.minHeight = ''; // the panel is drawn: its own height from now on
        }
      },
    });
    m.root.querySelector('.panel-header')?.after(toolbar.element);
    this.current = m;
    this.currentId = id;
  }

  /** Dispose the panel (its GL contexts are lost on purpose) and keep the element's height. */
  private release(): void {
    this.token++;
    if (!this.current) return;
    const height = this.getBoundingClientRect().height;
    if (height > 0) this.style.minHeight = `${height}px`;
    this.state = this.current.query();
    this.current.dispose();
    this.current = null;
    this.currentId = '';
  }

  /** Test and inspection hook, as window.__shadingLab.readView on the lab's page. */
  readView(name: string): { width: number; height: number; base64: string } | null {
    const px = this.current?.views.get(name)?.readPixels();
    if (!px) return null;
    let s = '';
    for (let i = 0; i < px.data.length; i += 0x8000) s += String.fromCharCode(...px.data.subarray(i, i + 0x8000));
    return { width: px.width, height: px.height, base64: btoa(s) };
  }

  /** which panel is mounted now ('' while off screen) */
  get mountedPanel(): string {
    return this.currentId;
  }
}

if (!customElements.get('shading-lab')) customElements.define('shading-lab', ShadingLabElement);

declare global {
  interface HTMLElementTagNameMap {
    'shading-lab': ShadingLabElement;
  }
}
