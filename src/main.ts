/**
 * Composition root: the page shell, the router and the panel registry. Panels are loaded
 * lazily, one chunk each, when their route opens.
 */
import './style.css';
import { glStats } from './gl/stats.ts';
import { formatRoute, parseRoute } from './params/url.ts';
import { findPanel, loadPanel, PANELS } from './panels/registry.ts';
import { mountPanel, type MountedPanel } from './shell/host.ts';
import { h } from './ui/dom.ts';
import { NoticeArea } from './ui/notices.ts';

const app = document.getElementById('app')!;
const notices = new NoticeArea();
const nav = h('nav', { class: 'site-nav', 'aria-label': 'Panels' }, h('a', { href: '#/', class: 'home-link', text: 'Shading Lab' }));
const main = h('main', { id: 'main' });
app.replaceChildren(nav, notices.element, main);

let current: { id: string; mounted: MountedPanel | null } | null = null;
let navToken = 0;

function showHome(): void {
  current?.mounted?.dispose();
  current = null;
  document.title = 'Shading Lab';
  document.body.classList.remove('embedded');
  const list = h('ul', { class: 'panel-list' });
  for (const p of PANELS) {
    list.append(h('li', {}, h('a', { href: `#/${p.id}`, text: p.title }), h('span', { class: 'panel-line', text: ` — ${p.summary}` })));
  }
  const home = h(
    'section',
    { class: 'home', 'data-panel': '', 'data-ready': '' },
    h('h1', { text: 'Shading Lab' }),
    h('p', { text: 'An interactive companion to the lecture Lighting and Shading I–III: each panel turns one part of the lecture into something to drag, measure and question.' }),
    list,
  );
  main.replaceChildren(home);
}

async function route(): Promise<void> {
  const token = ++navToken;
  const r = parseRoute(location.hash);
  if (r.panel === '') return showHome();
  const meta = findPanel(r.panel);
  if (!meta) {
    notices.show(`There is no panel “${r.panel.slice(0, 40)}”; showing the list of panels instead.`);
    history.replaceState(null, '', '#/');
    return showHome();
  }
  if (current?.id === meta.id && current.mounted) {
    current.mounted.setQuery(r.query);
    return;
  }
  current?.mounted?.dispose();
  current = { id: meta.id, mounted: null };
  main.replaceChildren();
  document.title = `${meta.title} · Shading Lab`;
  const mod = await loadPanel(meta.id);
  if (token !== navToken) return; // the user navigated away meanwhile
  const mounted = mountPanel(main, meta, mod, r.query, {
    notices,
    onQueryChange: (q) => history.replaceState(null, '', formatRoute(meta.id, q)),
  });
  current.mounted = mounted;
  document.body.classList.toggle('embedded', mounted.values().embed === true);
}

window.addEventListener('hashchange', () => void route());
void route();

/** Inspection hooks for tests and for the curious: counts, views, frame readback. */
declare global {
  interface Window {
    __shadingLab: unknown;
  }
}
window.__shadingLab = {
  stats: glStats,
  panel: () => current?.mounted ?? null,
  readView(name: string) {
    const v = current?.mounted?.views.get(name);
    const px = v?.readPixels();
    if (!px) return null;
    let s = '';
    for (let i = 0; i < px.data.length; i += 0x8000) s += String.fromCharCode(...px.data.subarray(i, i + 0x8000));
    return { width: px.width, height: px.height, base64: btoa(s) };
  },
};
