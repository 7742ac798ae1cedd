import { h, uid } from '../ui/dom.ts';
import type { PanelMeta } from './panel.ts';

/** Text for an HTML attribute value in double quotes. */
export function escapeAttr(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

/** The query without the shell-only `embed` parameter. */
export function withoutEmbed(query: string): string {
  return query
    .split('&')
    .filter((p) => p !== '' && !/^embed(=|$)/.test(p))
    .join('&');
}

/**
 * The two ways to put the current state into a course page (CONTRACT.md, Embedding): the
 * custom element and the bare panel in an iframe. `base` is the folder of the built lab
 * (where index.html and shading-lab.js are), ending in '/'.
 */
export function embedSnippets(base: string, panel: string, query: string, title: string): { element: string; iframe: string } {
  const q = withoutEmbed(query);
  const element = `<script type="module" src="${escapeAttr(base)}shading-lab.js"></script>\n<shading-lab panel="${escapeAttr(panel)}"${q ? ` params="${escapeAttr(q)}"` : ''}></shading-lab>`;
  const src = `${base}index.html#/${panel}?${q ? q + '&' : ''}embed=1`;
  const iframe = `<iframe src="${escapeAttr(src)}" title="${escapeAttr(title)} · Shading Lab" width="960" height="720" style="border:0" allow="fullscreen" allowfullscreen></iframe>`;
  return { element, iframe };
}

/** The folder of a URL ("http://host/a/b/index.html#/x" → "http://host/a/b/"). */
export function folderOf(href: string): string {
  const u = new URL(href);
  u.hash = '';
  u.search = '';
  return u.href.replace(/[^/]*$/, '');
}

/**
 * The toolbar's "Embed this…" box: the custom element's and the iframe's snippets of panel
 * `meta` at `query`, each with a Copy button whose outcome `status` reports. Here, not in the
 * toolbar, so that it loads with the snippets on the first click.
 */
export function fillSnippets(box: HTMLElement, base: string, meta: PanelMeta, query: string, status: (t: string) => void): void {
  const s = embedSnippets(base, meta.id, query, meta.title);
  box.replaceChildren();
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
    box.append(h('label', { for: id, text: label }), area, copy);
  }
  box.append(h('p', { class: 'note', text: 'A course platform that sandboxes iframes (sandbox="allow-scripts" without allow-same-origin) blocks this site’s scripts: host the one-file build, shading-lab.html (npm run build:single), and point the iframe at it.' }));
}
