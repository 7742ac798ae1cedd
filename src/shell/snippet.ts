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
