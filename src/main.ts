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
import { builtInSteps, formatLectureQuery, keyBelongsToControl, myLecture, parseLectureQuery, stepOfKey, type Step } from './shell/lecture.ts';
import { LECTURE_STATES } from './shell/lecture-states.ts';
import type { PanelMeta } from './shell/panel.ts';
import { folderOf } from './shell/snippet.ts';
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
interface Lecture {
  steps: Step[];
  step: number;
  theme: string;
  custom: boolean;
}

let current: Current | null = null;
let lecture: Lecture | null = null;
let navToken = 0;

function setPageTheme(theme: string | null): void {
  if (theme && theme !== 'default') document.documentElement.dataset.theme = theme;
  else delete document.documentElement.dataset.theme;
}

function closePanel(): void {
  current?.mounted?.dispose();
  current = null;
}

function showHome(): void {
  closePanel();
  lecture = null;
  lectureBar.hidden = true;
  setPageTheme(null);
  document.title = 'Shading Lab';
  document.body.classList.remove('embedded');
  const list = h('ul', { class: 'panel-list' });
  for (const p of PANELS) {
    list.append(h('li', {}, h('a', { href: `#/${p.id}`, text: p.title }), h('span', { class: 'panel-line', text: ` — ${p.summary}` })));
  }
  const steps = builtInSteps(LECTURE_STATES, (id) => !!findPanel(id));
  const home = h(
    'section',
    { class: 'home', 'data-panel': '', 'data-ready': '' },
    h('h1', { text: 'Shading Lab' }),
    h('p', { text: 'An interactive companion to the lecture Lighting and Shading I–III: each panel turns one part of the lecture into something to drag, measure and question.' }),
    list,
    h('h2', { text: 'Lecture mode' }),
    h(
      'p',
      {},
      h('a', { href: '#/lecture?step=1', text: `The lecture’s sequence (${steps.length} states in slide order)` }),
      '. Step with → / ← , Page Down / Page Up or Space (what presentation clickers send); F for full screen.',
    ),
    myLectureSection(),
  );
  main.replaceChildren(home);
}

/** The lecturer's own sequence on the home page: the states added with "Add to my lecture". */
function myLectureSection(): HTMLElement {
  const box = h('section', { class: 'my-lecture', 'aria-labelledby': 'my-lecture-title' });
  const render = (): void => {
    const steps = myLecture.load();
    box.replaceChildren(h('h2', { id: 'my-lecture-title', text: 'My lecture' }));
    if (!steps.length) {
      box.append(h('p', { text: 'Open any panel, set it up, and press “Add to my lecture…”: the states you add appear here, in order, and can be shared as one link.' }));
      return;
    }
    const ol = h('ol');
    steps.forEach((s, i) => {
      const remove = h('button', { type: 'button', 'aria-label': `Remove “${s.name}”`, text: 'Remove' });
      remove.addEventListener('click', () => {
        const next = myLecture.load();
        next.splice(i, 1);
        myLecture.save(next);
        render();
      });
      ol.append(h('li', {}, h('a', { href: formatRoute(s.panel, s.query), text: s.name }), ' ', remove));
    });
    const route = `#/lecture?${formatLectureQuery({ steps, step: 0, theme: 'default', custom: true })}`;
    const link = new URL(route, location.href).href;
    const linkBox = h('input', { id: 'my-lecture-link', type: 'text', readonly: true, size: 60, value: link });
    const clear = h('button', { type: 'button', text: 'Clear my lecture' });
    clear.addEventListener('click', () => {
      myLecture.save([]);
      render();
    });
    box.append(ol, h('p', {}, h('a', { href: route, 'data-my-lecture': '', text: 'Present my lecture' }), ' ', clear), h('label', { for: 'my-lecture-link', text: 'Share it as one link: ' }), linkBox);
  };
  render();
  return box;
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
    base: folderOf(location.href),
    fullscreenTarget: () => document.documentElement,
    lecture: true,
    fullscreenKey: true,
    onTheme: (t) => {
      if (lecture) {
        lecture.theme = t;
        writeLectureAddress();
      }
      current?.mounted?.set({ theme: t });
    },
  });
  const mounted = mountPanel(main, meta, mod, query, {
    notices,
    headingLevel: lecture ? 2 : 1, // in lecture mode the state's name is the page's heading
    onQueryChange: (q) => {
      if (!lecture) history.replaceState(null, '', formatRoute(meta.id, q));
    },
    onFrame: (values) => {
      toolbar.sync(values);
      setPageTheme(String(values.theme));
      document.body.classList.toggle('embedded', values.embed === true);
    },
  });
  mounted.root.querySelector('.panel-header')?.after(toolbar.element);
  current.mounted = mounted;
  current.toolbar = toolbar;
  document.body.classList.toggle('embedded', mounted.values().embed === true);
  return mounted;
}

function writeLectureAddress(): void {
  if (!lecture) return;
  history.replaceState(null, '', `#/lecture?${formatLectureQuery(lecture)}`);
}

// the lecture bar's parts persist, so that screen readers hear the title change (aria-live)
const lecturePrev = h('button', { type: 'button', 'data-action': 'previous', 'aria-label': 'Previous state', text: '← Previous' });
const lectureNext = h('button', { type: 'button', 'data-action': 'next', 'aria-label': 'Next state', text: 'Next →' });
const lectureTitle = h('h1', { class: 'lecture-title', 'data-lecture-title': '', 'aria-live': 'polite' });
const lectureCount = h('span', { class: 'lecture-count', 'data-lecture-count': '' });
const lectureLeave = h('a', { text: 'Leave lecture mode' });
lecturePrev.addEventListener('click', () => void goStep(-1));
lectureNext.addEventListener('click', () => void goStep(1));
lectureBar.append(lecturePrev, lectureTitle, lectureCount, lectureNext, lectureLeave, h('p', { class: 'lecture-help', text: '→, ↓, Page Down or Space: next · ←, ↑, Page Up: previous · F: full screen' }));

function renderLectureBar(): void {
  const l = lecture!;
  const s = l.steps[l.step]!;
  lecturePrev.disabled = l.step === 0;
  lectureNext.disabled = l.step === l.steps.length - 1;
  lectureTitle.textContent = s.name;
  lectureCount.textContent = `${l.step + 1} / ${l.steps.length}`;
  lectureLeave.href = formatRoute(s.panel, s.query);
  lectureBar.hidden = false;
}

async function showLectureStep(token: number): Promise<void> {
  const l = lecture!;
  const s = l.steps[l.step]!;
  renderLectureBar();
  document.title = `${s.name} · Shading Lab`;
  const meta = findPanel(s.panel)!;
  await showPanel(meta, `${s.query}${l.theme !== 'default' ? `${s.query ? '&' : ''}theme=${l.theme}` : ''}`, token);
}

async function goStep(delta: number): Promise<void> {
  if (!lecture) return;
  const next = Math.max(0, Math.min(lecture.steps.length - 1, lecture.step + delta));
  if (next === lecture.step) return;
  lecture.step = next;
  writeLectureAddress();
  await showLectureStep(++navToken);
}

async function showLecture(query: string, token: number): Promise<void> {
  const r = parseLectureQuery(query);
  for (const m of r.problems) notices.show(m);
  const custom = r.steps.length > 0;
  let steps = custom ? r.steps : builtInSteps(LECTURE_STATES, (id) => !!findPanel(id));
  const missing = steps.filter((s) => !findPanel(s.panel));
  for (const s of missing) notices.show(`Lecture step “${s.name.slice(0, 40)}” needs the panel “${s.panel.slice(0, 40)}”, which this lab does not have; it was left out.`);
  steps = steps.filter((s) => findPanel(s.panel));
  if (!steps.length) {
    notices.show('This lecture has no states to show; showing the list of panels instead.');
    history.replaceState(null, '', '#/');
    return showHome();
  }
  let step = r.step;
  if (step >= steps.length) {
    notices.show(`step = ${step + 1} is beyond the last state; using ${steps.length} instead.`);
    step = steps.length - 1;
  }
  lecture = { steps, step, theme: r.theme, custom };
  if (r.problems.length || missing.length || step !== r.step) writeLectureAddress();
  await showLectureStep(token);
}

async function route(): Promise<void> {
  const token = ++navToken;
  const r = parseRoute(location.hash);
  if (r.panel === '') return showHome();
  if (r.panel === 'lecture') return showLecture(r.query, token);
  const meta = findPanel(r.panel);
  if (!meta) {
    notices.show(`There is no panel “${r.panel.slice(0, 40)}”; showing the list of panels instead.`);
    history.replaceState(null, '', '#/');
    return showHome();
  }
  lecture = null;
  lectureBar.hidden = true;
  document.title = `${meta.title} · Shading Lab`;
  await showPanel(meta, r.query, token);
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
    void goStep(d);
  }
});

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
