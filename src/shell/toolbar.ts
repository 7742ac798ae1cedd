import type { ParamValues } from '../params/schema.ts';
import { h, uid } from '../ui/dom.ts';
import type { MountedPanel } from './host.ts';
import type { Step } from './lecture.ts';
import type { PanelMeta } from './panel.ts';

export interface ToolbarOptions {
  meta: PanelMeta;
  mounted: () => MountedPanel | null;
  /** folder of the built lab, for the embed snippets (absent: the folder of this page's address) */
  base?: string;
  /** what the full-screen button and the F key show full screen */
  fullscreenTarget: () => Element;
  /** the theme switch; default: the panel's theme parameter */
  onTheme?: (theme: 'default' | 'projector') => void;
  /** offer "Add to my lecture" (the lab's own page, not an embedded element) */
  lecture?: boolean;
  /** the page binds the F key to full screen (the lab's own page) */
  fullscreenKey?: boolean;
}

export interface Toolbar {
  element: HTMLElement;
  /** follow the values on screen (the theme switch's state) */
  sync(values: ParamValues): void;
  /** show a short status message (role="status") */
  status(text: string): void;
}

/** Toggle full screen of an element; a refusal (an iframe without allowfullscreen) is reported. */
export async function toggleFullscreen(target: Element, report: (m: string) => void): Promise<void> {
  const refused = 'Full screen is not allowed here (an iframe needs allowfullscreen).';
  try {
    const doc = target.ownerDocument;
    if (doc.fullscreenElement) await doc.exitFullscreen();
    // asking anyway would log a permissions-policy error in the console of a sandboxed frame
    else if (doc.fullscreenEnabled === false) report(refused);
    else await target.requestFullscreen();
  } catch {
    report(refused);
  }
}

/**
 * The shell's buttons beside a panel: full screen, projector theme, PNG export of the view,
 * the "embed this" snippets, and "add to my lecture". Native buttons, keyboard operable.
 */
export function buildToolbar(o: ToolbarOptions): Toolbar {
  const element = h('div', { class: 'toolbar', role: 'toolbar', 'aria-label': 'Lab tools' });
  const statusEl = h('p', { class: 'status', role: 'status' });
  const status = (t: string): void => {
    statusEl.textContent = t;
  };

  const full = h('button', { type: 'button', 'data-action': 'fullscreen', title: o.fullscreenKey ? 'Full screen (key F)' : 'Full screen', text: o.fullscreenKey ? 'Full screen (F)' : 'Full screen' });
  full.addEventListener('click', () => void toggleFullscreen(o.fullscreenTarget(), status));

  const theme = h('button', { type: 'button', 'data-action': 'theme', 'aria-pressed': 'false', text: 'Projector theme' });
  theme.addEventListener('click', () => {
    const next = theme.getAttribute('aria-pressed') === 'true' ? 'default' : 'projector';
    if (o.onTheme) o.onTheme(next);
    else o.mounted()?.set({ theme: next });
  });

  const png = h('button', { type: 'button', 'data-action': 'png', text: 'Save view as PNG' });
  png.addEventListener('click', async () => {
    const m = o.mounted();
    if (!m) return;
    const { download, exportName, viewsToPng } = await import('./export.ts'); // loaded when first used
    const blob = await viewsToPng(m.views.values());
    if (!blob) {
      status('There is no drawn view to save.');
      return;
    }
    const name = exportName(o.meta.id, m.query());
    download(blob, name);
    status(`Saved ${name}.`);
  });

  const snippetId = uid('snippet');
  const embed = h('button', { type: 'button', 'data-action': 'embed', 'aria-expanded': 'false', 'aria-controls': snippetId, text: 'Embed this…' });
  const snippetBox = h('div', { class: 'snippet', id: snippetId, hidden: true });
  const showSnippets = async (): Promise<void> => {
    const m = o.mounted();
    if (!m) return;
    const { embedSnippets, folderOf } = await import('./snippet.ts'); // loaded when first used
    const s = embedSnippets(o.base ?? folderOf(location.href), o.meta.id, m.query(), o.meta.title);
    snippetBox.replaceChildren();
    for (const [kind, label, text] of [
      ['element', 'Custom element (loads only this panel)', s.element],
      ['iframe', 'Iframe (the bare panel; full screen allowed)', s.iframe],
    ] as const) {
      const id = uid(`snippet-${kind}`);
      const area = h('textarea', { id, readonly: true, rows: kind === 'element' ? 3 : 2, spellcheck: 'false', 'data-snippet': kind });
      area.value = text;
      const copy = h('button', { type: 'button', text: 'Copy' });
      copy.addEventListener('click', async () => {
        area.select();
        try {
          await navigator.clipboard.writeText(text);
          status('Copied.');
        } catch {
          status('Selected: press Ctrl+C (⌘C) to copy.');
        }
      });
      snippetBox.append(h('label', { for: id, text: label }), area, copy);
    }
  };
  embed.addEventListener('click', async () => {
    const open = snippetBox.hidden;
    if (open) await showSnippets();
    snippetBox.hidden = !open;
    embed.setAttribute('aria-expanded', String(open));
  });

  element.append(full, theme, png, embed);
  const after: HTMLElement[] = [snippetBox];

  if (o.lecture) {
    const formId = uid('add-lecture');
    const add = h('button', { type: 'button', 'data-action': 'add-to-lecture', 'aria-expanded': 'false', 'aria-controls': formId, text: 'Add to my lecture…' });
    const nameId = uid('lecture-name');
    const nameBox = h('input', { id: nameId, type: 'text', size: 40 });
    const confirm = h('button', { type: 'submit', text: 'Add this state' });
    const form = h('form', { class: 'snippet', id: formId, hidden: true }, h('label', { for: nameId, text: 'Name shown in lecture mode' }), nameBox, ' ', confirm);
    add.addEventListener('click', () => {
      const open = form.hidden;
      form.hidden = !open;
      add.setAttribute('aria-expanded', String(open));
      if (open) {
        const m = o.mounted();
        nameBox.value = `${o.meta.title}${m && m.query() ? ': ' + m.query().replace(/&/g, ', ') : ''}`;
        nameBox.focus();
        nameBox.select();
      }
    });
    // the button's click, not the form's submit: a sandboxed frame without allow-forms blocks
    // submission before any submit event (Enter in the box still clicks the submit button)
    confirm.addEventListener('click', async (e) => {
      e.preventDefault();
      const m = o.mounted();
      if (!m) return;
      const { myLecture } = await import('./lecture-query.ts'); // loaded when first used
      const step: Step = { name: nameBox.value.trim() || o.meta.title, panel: o.meta.id, query: withoutShell(m.query()) };
      const steps = myLecture.add(step);
      form.hidden = true;
      add.setAttribute('aria-expanded', 'false');
      status(`Added “${step.name}”: your lecture has ${steps.length} state${steps.length === 1 ? '' : 's'} (see the home page).`);
    });
    element.append(add);
    after.push(form);
  }

  const wrap = h('div', { class: 'toolbar-wrap' }, element, ...after, statusEl);
  return {
    element: wrap,
    sync(values) {
      theme.setAttribute('aria-pressed', String(values.theme === 'projector'));
    },
    status,
  };
}

/** The state without the shell's presentation parameters (lecture mode sets its own theme). */
function withoutShell(query: string): string {
  return query
    .split('&')
    .filter((p) => p !== '' && !/^(embed|theme)(=|$)/.test(p))
    .join('&');
}
