/**
 * Composition root: the page shell, the router and the panel registry. Panels are loaded
 * lazily, one chunk each, when their route opens. `#/lecture` is lecture mode: a sequence of
 * named states stepped with the keys a presentation clicker sends.
 */
import './style.css';
import { glStats } from './gl/stats.ts';
import { formatRoute, parseRoute } from './params/url.ts';
import { findPanel, loadPanel, PANELS } from './panels/registry.ts';
import { mountPanel, type MountedPanel } from './shell/host.ts';
import { keyBelongsToControl, stepOfKey } from './shell/lecture.ts';
import type { Layout } from './shell/layout.ts';
import type { LectureMode } from './shell/lecture-mode.ts';
import type { PanelMeta } from './shell/panel.ts';
import { loadPresentation, notePresentation, presentationQuery, savePresentation, withPresentation } from './shell/presentation.ts';
import { buildToolbar, toggleFullscreen, type Toolbar } from './shell/toolbar.ts';
import { h } from './ui/dom.ts';
import { NoticeArea } from './ui/notices.ts';

const app = document.getElementById('app')!;
const notices = new NoticeArea();
const skip = h('a', { href: '#main', class: 'skip-link', text: 'Skip to the panel' });
skip.addEventListener('click', (e) => {
  e.preventDefault(); // the hash is the route: move focus instead
  main.focus();
});
const nav = h(
  'nav',
  { class: 'site-nav', 'aria-label': 'Site' },
  h('a', { href: '#/', class: 'home-link', text: 'Shading Lab' }),
  h('a', { href: '#/lecture?step=1', text: 'Lecture mode' }),
);
const lectureBar = h('div', { class: 'lecture-bar', role: 'region', 'aria-label': 'Lecture mode', hidden: true });
const main = h('main', { id: 'main', tabindex: -1 });
app.replaceChildren(skip, nav, lectureBar, notices.element, main);

interface Current {
  id: string;
  mounted: MountedPanel | null;
  toolbar: Toolbar | null;
}
let current: Current | null = null;
/** lecture mode while it is on (loaded the first time #/lecture opens), else null */
let lecture: LectureMode | null = null;
let lectureMode: LectureMode | null = null;
let navToken = 0;

function setPageTheme(theme: string | null): void {
  if (theme && theme !== 'default') document.documentElement.dataset.theme = theme;
  else delete document.documentElement.dataset.theme;
}

/** The page follows the panel's layout (stage: the page itself never scrolls). */
function setPageLayout(layout: Layout | null): void {
  if (layout && layout !== 'document') document.documentElement.dataset.layout = layout;
  else delete document.documentElement.dataset.layout;
  // in lecture mode the state's name is the heading, and the lecture bar the navigation
  document.documentElement.toggleAttribute('data-lecture', !!lecture && layout !== null);
}

/** Where no layout is asked for: stage in lecture mode, with the projector theme and in full screen. */
function autoLayout(values: { theme?: unknown }): Layout {
  return lecture || values.theme === 'projector' || document.fullscreenElement ? 'stage' : 'document';
}

/** The theme switch and the layout chooser remember the choice for every later page. */
function choosePresentation(change: { theme?: 'default' | 'projector'; layout?: Layout | null }): void {
  savePresentation({ ...loadPresentation(), ...change });
}

/** The toolbar's layout chooser (in the stage's menu): automatic, or one of the three. */
function layoutPicker(mounted: () => MountedPanel | null): HTMLElement {
  const sel = h('select', { name: 'layout-choice', 'aria-label': 'Layout' });
  for (const [v, t] of [['', 'Layout: automatic'], ['document', 'Layout: document (scrolls)'], ['stage', 'Layout: stage (one screen)'], ['compact', 'Layout: compact']] as const) sel.append(h('option', { value: v, text: t }));
  sel.value = loadPresentation().layout ?? '';
  sel.addEventListener('change', () => {
    const choice = (sel.value || null) as Layout | null;
    choosePresentation({ layout: choice });
    const m = mounted();
    if (!m) return;
    const q = m.query().split('&').filter((p) => p !== '' && !p.startsWith('layout=')).join('&');
    const next = choice ? `${q}${q ? '&' : ''}layout=${choice}` : q;
    if (lecture) m.setQuery(next);
    else location.hash = formatRoute(current?.id ?? '', next);
  });
  return h('label', { class: 'layout-picker' }, sel);
}

function closePanel(): void {
  current?.mounted?.dispose();
  current = null;
}

/**
 * The home page: the panels, lecture mode and the lecturer's own sequence (src/shell/home.ts).
 */
async function showHome(token: number, homeQuery = ''): Promise<void> {
  closePanel();
  lecture?.hide();
  lecture = null;
  const chosen = notePresentation(homeQuery);
  setPageTheme(chosen.theme);
  setPageLayout(null);
  document.title = 'Shading Lab';
  document.body.classList.remove('embedded');
  // every link carries the chosen theme and layout, and so does the home page's own address
  const pq = presentationQuery(chosen);
  if (pq && homeQuery !== pq) history.replaceState(null, '', formatRoute('', pq));
  main.replaceChildren(); // the closed panel's markup goes at once
  // the home page's own code, the lecture's address format and its built-in sequence load on
  // demand (no panel needs them); data-ready follows
  const [home, query, states] = await Promise.all([import('./shell/home.ts'), import('./shell/lecture-query.ts'), import('./shell/lecture-states.ts')]);
  if (token !== navToken) return; // the user navigated away meanwhile
  const page = home.buildHome({
    panels: PANELS,
    chosen,
    pq,
    steps: query.builtInSteps(states.LECTURE_STATES, (id) => !!findPanel(id)).length,
    lectureQuery: query,
    onTheme: () => {
      const theme = chosen.theme === 'projector' ? 'default' : 'projector';
      choosePresentation({ theme });
      location.hash = formatRoute('', presentationQuery());
    },
  });
  main.replaceChildren(page);
  page.setAttribute('data-ready', '');
}

/** Mount a panel (or re-use the mounted one) with this query. */
async function showPanel(meta: PanelMeta, query: string, token: number): Promise<MountedPanel | null> {
  if (current?.id === meta.id && current.mounted) {
    current.mounted.setQuery(query);
    return current.mounted;
  }
  closePanel();
  current = { id: meta.id, mounted: null, toolbar: null };
  main.replaceChildren();
  const mod = await loadPanel(meta.id);
  if (token !== navToken) return null; // the user navigated away meanwhile
  const toolbar = buildToolbar({
    meta,
    mounted: () => current?.mounted ?? null,
    fullscreenTarget: () => document.documentElement,
    lecture: true,
    fullscreenKey: true,
    onTheme: (t) => {
      choosePresentation({ theme: t });
      lecture?.setTheme(t);
      current?.mounted?.set({ theme: t });
    },
  });
  const mounted = mountPanel(main, meta, mod, query, {
    notices,
    headingLevel: lecture ? 2 : 1, // in lecture mode the state's name is the page's heading
    autoLayout,
    onQueryChange: (q) => {
      if (!lecture) setAddress(formatRoute(meta.id, q));
    },
    onFrame: (values) => {
      toolbar.sync(values);
      setPageTheme(values.theme);
      setPageLayout(mounted.layout());
      document.body.classList.toggle('embedded', values.embed);
    },
  });
  mounted.toolbarSlot.append(toolbar.element);
  (toolbar.element.querySelector('[role=toolbar]') ?? toolbar.element).append(layoutPicker(() => current?.mounted ?? null));
  setPageLayout(mounted.layout());
  current.mounted = mounted;
  current.toolbar = toolbar;
  document.body.classList.toggle('embedded', mounted.values().embed);
  return mounted;
}

async function showLecture(query: string, token: number): Promise<void> {
  const { LectureMode } = await import('./shell/lecture-mode.ts'); // loaded the first time lecture mode opens
  if (token !== navToken) return;
  lectureMode ??= new LectureMode({
    bar: lectureBar,
    notices,
    // a lecture step keeps the chosen theme and layout unless the step names its own
    showPanel: (meta, query, token) => showPanel(meta, withPresentation(query), token),
    showHome,
    newToken: () => ++navToken,
    isCurrent: (t) => t === navToken,
    mounted: () => current?.mounted ?? null,
    findPanel,
  });
  lecture = lectureMode;
  await lecture.open(query, token);
}

/**
 * The address bar follows the state (CONTRACT.md), but each history.replaceState is a
 * same-document navigation that cost the browser's own main thread 13–15 ms here, on the two
 * cores that also draw the frame (RenderFrameHostImpl::DidCommitSameDocumentNavigation, a trace
 * of 20 #/accuracy changes). So the address is written once the changes have rested ADDRESS_MS,
 * and in a burst (a drag, a script, the mach panel's turn) at most ADDRESS_MAX_MS after its
 * first change not yet written: a drag's 30–60 changes a second cost one navigation. A
 * control's change event (a drag let go, a key, a typed number) writes it at once; a new route
 * drops it.
 */
const ADDRESS_MS = 200, ADDRESS_MAX_MS = 1000;
/** the address not yet written ('' : none), and the timers of the changes' rest and of the burst */
let addressUrl = '', addressTimer = 0, addressMost = 0;
function setAddress(url: string): void {
  addressUrl = url;
  clearTimeout(addressTimer);
  addressTimer = window.setTimeout(writeAddress, ADDRESS_MS);
  addressMost ||= window.setTimeout(writeAddress, ADDRESS_MAX_MS);
}
function writeAddress(): void {
  clearTimeout(addressMost);
  addressMost = 0;
  if (addressUrl) history.replaceState(null, '', addressUrl);
  addressUrl = '';
}
window.addEventListener('change', writeAddress);

async function route(): Promise<void> {
  const token = ++navToken;
  // a rewrite still waiting belongs to the state before this navigation
  addressUrl = '';
  notices.dropOwner(null); // the last address's own notices (the panel's go with the panel)
  const r = parseRoute(location.hash);
  if (r.panel === '') return showHome(token, r.query);
  if (r.panel === 'lecture') {
    notePresentation(r.query);
    return showLecture(r.query, token);
  }
  const meta = findPanel(r.panel);
  if (!meta) {
    notices.show(`There is no panel “${r.panel.slice(0, 40)}”; showing the list of panels instead.`);
    history.replaceState(null, '', '#/');
    return showHome(token);
  }
  lecture?.hide();
  lecture = null;
  document.title = `${meta.title} · Shading Lab`;
  // the theme and layout chosen earlier stay, in the address too, unless it names its own
  notePresentation(r.query);
  const query = withPresentation(r.query);
  if (query !== r.query) history.replaceState(null, '', formatRoute(meta.id, query));
  await showPanel(meta, query, token);
}

document.addEventListener('keydown', (e) => {
  if (e.defaultPrevented || keyBelongsToControl(e.target, e.key)) return;
  if ((e.key === 'f' || e.key === 'F') && !e.altKey && !e.ctrlKey && !e.metaKey) {
    e.preventDefault();
    void toggleFullscreen(document.documentElement, (m) => current?.toolbar?.status(m));
    return;
  }
  const d = lecture ? stepOfKey(e) : 0;
  if (d !== 0) {
    e.preventDefault();
    void lecture?.go(d);
  }
});

window.addEventListener('hashchange', () => void route());
// the offline cache (src/shell/offline.ts), a few seconds after the first panel is shown: its
// module is not needed to show anything, so it is not fetched before then either. A new version
// of the lab takes over as the page loads (the browser checks sw.js then): listen from the start,
// the first install takes control quietly (no controller yet), a later one is a new version
try {
  // (its words come with the offline module: text on every route's first download otherwise)
  if (navigator.serviceWorker?.controller) navigator.serviceWorker.addEventListener('controllerchange', () => void import('./shell/offline.ts').then((m) => notices.show(m.UPDATED, 'updated')));
} catch {
  /* a sandboxed frame may not even ask: no offline cache there */
}
void route().then(() => setTimeout(() => void import('./shell/offline.ts').then((m) => m.keepOffline()), 3000));

/** Inspection hooks for tests and for the curious: counts, views, frame readback. */
declare global {
  interface Window {
    __shadingLab: unknown;
  }
}
window.__shadingLab = {
  stats: glStats,
  panel: () => current?.mounted ?? null,
  lecture: () => (lecture ? { step: lecture.step, steps: lecture.steps.map((s) => ({ ...s })) } : null),
  readView(name: string) {
    const v = current?.mounted?.views.get(name);
    const px = v?.readPixels();
    if (!px) return null;
    let s = '';
    for (let i = 0; i < px.data.length; i += 0x8000) s += String.fromCharCode(...px.data.subarray(i, i + 0x8000));
    return { width: px.width, height: px.height, base64: btoa(s) };
  },
};
