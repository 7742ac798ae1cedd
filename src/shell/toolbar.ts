import type { CommonValues } from '../params/schema.ts';
import { h, uid } from '../ui/dom.ts';
import type { MountedPanel } from './host.ts';
import type { PngKind } from './export.ts';
import type { PanelMeta } from './panel.ts';
import exportCss from './export.css?inline';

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
  sync(values: CommonValues): void;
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
  let openedWith: string | null = null; // the panel's address when it was opened: a question's default "before"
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

  const png = buildPngMenu(o, status);
  const snippetId = uid('snippet');
  const embed = h('button', { type: 'button', 'data-action': 'embed', 'aria-expanded': 'false', 'aria-controls': snippetId, text: 'Embed this…' });
  const snippetBox = h('div', { class: 'snippet', id: snippetId, hidden: true });
  const showSnippets = async (): Promise<void> => {
    const m = o.mounted();
    if (!m) return;
    const { fillSnippets, folderOf } = await import('./snippet.ts'); // loaded when first used
    fillSnippets(snippetBox, o.base ?? folderOf(location.href), o.meta, m.query(), status);
  };
  embed.addEventListener('click', async () => {
    const open = snippetBox.hidden;
    if (open) await showSnippets();
    snippetBox.hidden = !open;
    embed.setAttribute('aria-expanded', String(open));
  });

  element.append(full, theme, png.opener, embed);
  const after: HTMLElement[] = [png.menu, snippetBox];

  if (o.lecture) {
    // the form (its fields, the question, the checks) loads when first opened: every panel's
    // first frame has the button only
    const formId = uid('add-lecture');
    const add = h('button', { type: 'button', 'data-action': 'add-to-lecture', 'aria-expanded': 'false', 'aria-controls': formId, text: 'Add to my lecture…' });
    const form = h('form', { class: 'snippet', id: formId, hidden: true }) as HTMLFormElement;
    let filled: Promise<{ opened(): void }> | null = null;
    add.addEventListener('click', async () => {
      const open = form.hidden;
      if (open) {
        filled ??= import('./lecture-form.ts').then((m) => m.fillLectureForm(form, { meta: o.meta, mounted: o.mounted, openedWith: () => openedWith, status, close: () => add.setAttribute('aria-expanded', 'false') }));
        (await filled).opened();
      }
      form.hidden = !open;
      add.setAttribute('aria-expanded', String(open));
      if (open) {
        const box = form.querySelector<HTMLInputElement>('input[type=text]');
        box?.focus();
        box?.select();
      }
    });
    element.append(add);
    after.push(form);
  }

  const wrap = h('div', { class: 'toolbar-wrap' }, element, ...after, statusEl);
  adoptStyles(wrap);
  return {
    element: wrap,
    sync(values) {
      const m = o.mounted();
      if (openedWith === null && m) openedWith = m.query();
      theme.setAttribute('aria-pressed', String(values.theme === 'projector'));
    },
    status,
  };
}

/** Slide sizes for "View alone at this size", in the order of the select; the first is the default. */
export const SLIDE_SIZES: readonly (readonly [number, number])[] = [
  [1920, 1080],
  [1280, 720],
  [3840, 2160],
  [1080, 1080],
];

/**
 * "Save as PNG…": the `data-action="png"` button opens a small group of native buttons:
 * the figures as laid out (views and SVG plots, one picture), the view as drawn (its on-screen
 * pixels), and the primary view rendered alone at a slide size. Escape closes it.
 */
function buildPngMenu(o: ToolbarOptions, status: (t: string) => void): { opener: HTMLButtonElement; menu: HTMLElement } {
  const menuId = uid('png-menu');
  const opener = h('button', { type: 'button', 'data-action': 'png', 'aria-expanded': 'false', 'aria-controls': menuId, text: 'Save as PNG…' }) as HTMLButtonElement;
  const figures = h('button', { type: 'button', 'data-export': 'figures', text: 'Figures as laid out' }) as HTMLButtonElement;
  const asDrawn = h('button', { type: 'button', 'data-export': 'view', text: 'View as drawn' }) as HTMLButtonElement;
  const sizeId = uid('png-size');
  const size = h('select', { id: sizeId, 'data-export-size': '' }) as HTMLSelectElement;
  for (const [w, hh] of SLIDE_SIZES) size.append(h('option', { value: `${w}x${hh}`, text: `${w} × ${hh}` }));
  const atSize = h('button', { type: 'button', 'data-export': 'size', text: 'View alone at this size' }) as HTMLButtonElement;
  const menu = h('div', { class: 'png-menu', id: menuId, role: 'group', 'aria-label': 'Save as PNG', hidden: true }, figures, asDrawn, h('span', { class: 'png-size' }, h('label', { for: sizeId, text: 'Size' }), size, atSize));
  const buttons = [figures, asDrawn, atSize];

  const show = (open: boolean): void => {
    menu.hidden = !open;
    opener.setAttribute('aria-expanded', String(open));
  };
  opener.addEventListener('click', () => {
    if (menu.hidden) void menuStyles(menu);
    show(!!menu.hidden);
    if (!menu.hidden) figures.focus();
  });
  menu.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape') return;
    e.preventDefault();
    show(false);
    opener.focus();
  });

  /** one export at a time; the buttons say so while it runs (export.ts: loaded when first used) */
  const run = async (kind: PngKind): Promise<void> => {
    const m = o.mounted();
    if (!m || buttons.some((b) => b.disabled)) return;
    for (const b of buttons) b.disabled = true;
    try {
      const ex = await import('./export.ts');
      status(await ex.savePng(kind, m, o.meta.id, size.value, SLIDE_SIZES[0]!));
    } catch (e) {
      status(`The PNG could not be made: ${e instanceof Error ? e.message : String(e)}`);
    } finally {
      for (const b of buttons) b.disabled = false;
    }
  };
  for (const b of buttons) b.addEventListener('click', () => void run(b.dataset.export as PngKind));
  return { opener, menu };
}

/** Add a constructed stylesheet to a document or shadow root (false: this browser has none). */
function adopt(root: Document | ShadowRoot, css: string): boolean {
  try {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(css);
    root.adoptedStyleSheets = [...root.adoptedStyleSheets, sheet];
    return true;
  } catch {
    return false; // a browser without constructed stylesheets: the menu works unstyled
  }
}

/** The touch rules' stylesheet, once per document or shadow root. */
const adopted = new WeakSet<Document | ShadowRoot>();
function adoptStyles(el: HTMLElement, tries = 10): void {
  requestAnimationFrame(() => {
    const root = el.getRootNode();
    if (!(root instanceof Document || root instanceof ShadowRoot)) {
      if (tries > 0) adoptStyles(el, tries - 1); // not on the page yet
      return;
    }
    if (adopted.has(root)) return;
    adopted.add(root);
    adopt(root, exportCss);
  });
}

/** The PNG menu's stylesheet, loaded when a menu first opens, once per document or shadow root. */
const menuStyled = new WeakSet<Document | ShadowRoot>();
async function menuStyles(menu: HTMLElement): Promise<void> {
  const root = menu.getRootNode();
  if (!(root instanceof Document || root instanceof ShadowRoot) || menuStyled.has(root)) return;
  menuStyled.add(root);
  const css = await import('./png-menu.css?inline').then((m) => m.default as string, () => null);
  if (css === null || !adopt(root, css)) menuStyled.delete(root); // try again on the next opening
}
