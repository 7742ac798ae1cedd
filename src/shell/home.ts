/**
 * The home page (`#/`): the panels, lecture mode and the lecturer's own sequence ("My lecture").
 * Loaded only when the home page opens: a panel's first frame does not wait for it.
 */
import { formatRoute } from '../params/url.ts';
import { h } from '../ui/dom.ts';
import type { PanelMeta } from './panel.ts';
import { withPresentation, type Presentation } from './presentation.ts';

/**
 * Every panel's one line, by folder, bundled with the home page. The query makes these modules
 * the home page's own copies: shared with the panels, each line would be a chunk of its own,
 * one more request before every panel's first frame.
 */
const summaries = import.meta.glob('../panels/*/summary.ts', { eager: true, import: 'summary', query: '?home' }) as Record<string, string>;

export interface HomeOptions {
  panels: readonly PanelMeta[];
  /** the theme and layout chosen on this browser */
  chosen: Presentation;
  /** those as a query, carried by every link */
  pq: string;
  /** how many states the lecture's own sequence has */
  steps: number;
  lectureQuery: typeof import('./lecture-query.ts');
  /** the projector theme button was pressed */
  onTheme(): void;
}

export function buildHome(o: HomeOptions): HTMLElement {
  const list = h('ul', { class: 'panel-list' });
  for (const p of o.panels) {
    list.append(h('li', {}, h('a', { href: formatRoute(p.id, o.pq), text: p.title }), h('span', { class: 'panel-line', text: ` — ${summaries[`../panels/${p.id}/summary.ts`] ?? ''}` })));
  }
  const sequence = h('a', { href: `#/lecture?${withPresentation('step=1', o.chosen)}`, text: `The lecture’s sequence (${o.steps} states in slide order)` });
  const themeButton = h('button', { type: 'button', 'data-action': 'theme', 'aria-pressed': String(o.chosen.theme === 'projector'), text: 'Projector theme' });
  themeButton.addEventListener('click', () => o.onTheme());
  return h(
    'section',
    { class: 'home', 'data-panel': '' },
    h('h1', { text: 'Shading Lab' }),
    h('p', { class: 'home-tools' }, themeButton),
    h('p', { text: 'An interactive companion to the lecture Lighting and Shading I–III: each panel turns one part of the lecture into something to drag, measure and question.' }),
    list,
    h('h2', { text: 'Lecture mode' }),
    h('p', {}, sequence, '. Step with → / ← , Page Down / Page Up or Space (what presentation clickers send); F for full screen.'),
    myLectureSection(o.lectureQuery),
  );
}

/** The lecturer's own sequence on the home page: the states added with "Add to my lecture". */
function myLectureSection({ formatLectureQuery, myLecture }: typeof import('./lecture-query.ts')): HTMLElement {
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
