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
 * Browsers keep only about 16 live WebGL contexts per page. An element mounts its panel when it
 * first comes near the screen. Its views hold GL contexts only while it is on (or near) the
 * screen, and at most `ShadingLabElement.maxLive` elements hold them at once: an element off
 * screen, or the least recently used one beyond that budget, suspends its views (GLView.suspend:
 * the context is released and a picture of the frame stays on screen) and resumes them when it
 * comes back, is touched or changes.
 */
import css from './style.css?inline';
import { findPanel, loadPanel } from './panels/registry.ts';
import { mountPanel, type MountedPanel } from './shell/host.ts';
import { setSiteRoot } from './shell/site.ts';
import { buildToolbar } from './shell/toolbar.ts';
import { h } from './ui/dom.ts';
import { NoticeArea } from './ui/notices.ts';

const BASE = new URL(/* @vite-ignore */ './', import.meta.url).href;
setSiteRoot(BASE); // models and other public files are beside this script, not the course page

/**
 * The lab's own stylesheets that its chunks add to the page's head (a panel's CSS, the plots'):
 * a shadow root sees none of them, so each element mirrors them, and only them (the course
 * page's styles stay out). Built: <link>s under BASE; dev server: Vite's <style>s from /src/.
 */
function ownStyles(): Element[] {
  return [...document.head.querySelectorAll('link[rel="stylesheet"], style[data-vite-dev-id]')].filter((e) =>
    e instanceof HTMLLinkElement ? e.href.startsWith(BASE) : (e.getAttribute('data-vite-dev-id') ?? '').includes('/src/'),
  );
}

/** How far outside the viewport a panel is still kept (and mounted ahead of scrolling). */
const MARGIN = '200px';

/** Elements whose views hold GL contexts now, least recently used first. */
const live: ShadingLabElement[] = [];

export class ShadingLabElement extends HTMLElement {
  static readonly observedAttributes = ['panel', 'params', 'layout', 'controls'];
  /** elements allowed to hold GL contexts at once (the page may need some of the ~16 itself) */
  static maxLive = 12;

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
  private readonly styles: HTMLElement;
  private styleWatch: MutationObserver | null = null;

  constructor() {
    super();
    this.shadow = this.attachShadow({ mode: 'open' });
    this.container = h('div', { class: 'shading-lab-root' });
    this.styles = h('div', { class: 'lab-styles', hidden: true });
    this.shadow.append(h('style', { text: css }), this.styles, this.notices.element, this.container);
    // the reader reaches for a suspended panel: give it its contexts back
    for (const type of ['pointerenter', 'pointerdown', 'focusin', 'wheel'] as const) this.addEventListener(type, () => this.wake(), { passive: true });
  }

  /** the mounted panel, or null before it first came on screen */
  get mounted(): MountedPanel | null {
    return this.current;
  }

  /** the current state as a query (what `params` would reopen) */
  get currentParams(): string {
    return this.current?.query() ?? this.state;
  }

  /** whether its views hold GL contexts now */
  get live(): boolean {
    return live.includes(this);
  }

  /** Copy the lab's stylesheets from the page's head that this shadow root lacks. */
  private mirrorStyles(): void {
    const have = new Set([...this.styles.children].map((e) => (e instanceof HTMLLinkElement ? e.href : e.getAttribute('data-vite-dev-id'))));
    for (const e of ownStyles()) {
      const id = e instanceof HTMLLinkElement ? e.href : e.getAttribute('data-vite-dev-id');
      if (!have.has(id)) this.styles.append(e.cloneNode(true));
    }
  }

  connectedCallback(): void {
    this.mirrorStyles();
    this.styleWatch = new MutationObserver(() => this.mirrorStyles());
    this.styleWatch.observe(document.head, { childList: true });
    this.state = this.getAttribute('params') ?? '';
    if (!this.current) this.style.minHeight = '20rem'; // a placeholder until the first frame
    this.observer = new IntersectionObserver((entries) => this.onIntersect(entries), { rootMargin: MARGIN });
    this.observer.observe(this);
  }

  disconnectedCallback(): void {
    this.styleWatch?.disconnect();
    this.styleWatch = null;
    this.observer?.disconnect();
    this.observer = null;
    this.visible = false;
    this.unmount();
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (old === value || !this.observer) return;
    if (name === 'params' || name === 'layout' || name === 'controls') {
      if (name === 'params') this.state = value ?? '';
      if (this.current) {
        if (this.visible) this.wake();
        this.current.setQuery(this.query());
      }
    } else if (name === 'panel') {
      this.state = this.getAttribute('params') ?? '';
      this.unmount();
      if (this.visible) void this.mount();
    }
  }

  /** The state with the element's `layout` and `controls` attributes (they win over params). */
  private query(): string {
    const extra: string[] = [];
    for (const a of ['layout', 'controls'] as const) {
      const v = this.getAttribute(a);
      if (v !== null) extra.push(`${a}=${encodeURIComponent(v).replace(/%2C/gi, ',')}`);
    }
    if (!extra.length) return this.state;
    const own = this.state.split('&').filter((p) => p !== '' && !/^(layout|controls)(=|$)/.test(p));
    return [...own, ...extra].join('&');
  }

  private onIntersect(entries: IntersectionObserverEntry[]): void {
    const e = entries[entries.length - 1];
    if (!e) return;
    this.visible = e.isIntersecting;
    if (this.visible) {
      if (this.current) this.wake();
      else void this.mount();
    } else this.sleep();
  }

  /** Make room for one more element's contexts: suspend the least recently used. */
  private static makeRoom(): void {
    while (live.length >= ShadingLabElement.maxLive) live[0]!.sleep();
  }

  /** Resume the views (or mark this one the most recently used). */
  private wake(): void {
    if (!this.current) return;
    const i = live.indexOf(this);
    if (i >= 0) {
      live.splice(i, 1);
      live.push(this);
      return;
    }
    ShadingLabElement.makeRoom();
    for (const v of this.current.views.values()) v.resume();
    live.push(this);
  }

  /** Suspend the views: their contexts are released, a picture of each frame stays. */
  private sleep(): void {
    const i = live.indexOf(this);
    if (i < 0) return;
    live.splice(i, 1);
    for (const v of this.current?.views.values() ?? []) v.suspend();
  }

  private async mount(): Promise<void> {
    const token = ++this.token;
    const id = (this.getAttribute('panel') ?? '').trim();
    const meta = findPanel(id);
    if (!meta) {
      this.notices.show(id ? `There is no panel “${id.slice(0, 40)}” (the panel attribute of <shading-lab>).` : '<shading-lab> needs a panel attribute, e.g. panel="lambert".', 'panel');
      this.style.minHeight = '';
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
    ShadingLabElement.makeRoom();
    const toolbar = buildToolbar({ meta, mounted: () => this.current, base: BASE, fullscreenTarget: () => this });
    const m = mountPanel(this.container, meta, mod, this.query(), {
      notices: this.notices,
      autoLayout: () => (this.ownerDocument.fullscreenElement === this ? 'stage' : 'document'),
      onQueryChange: (q) => {
        this.state = q;
        this.dispatchEvent(new CustomEvent('shading-lab-change', { detail: { panel: id, params: q }, bubbles: true, composed: true }));
      },
      onFrame: (values) => {
        toolbar.sync(values);
        if (!settled) {
          settled = true;
          this.style.minHeight = ''; // the panel is drawn: its own height from now on
        }
      },
    });
    m.toolbarSlot.append(toolbar.element);
    this.current = m;
    this.currentId = id;
    live.push(this);
  }

  /** Dispose the panel and its contexts (the element left the page, or shows another panel). */
  private unmount(): void {
    this.token++;
    const i = live.indexOf(this);
    if (i >= 0) live.splice(i, 1);
    if (!this.current) return;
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

  /** which panel is mounted ('' before it first came on screen) */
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
