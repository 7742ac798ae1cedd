/**
 * Create an element with attributes and children. Text is always set as text, never as HTML.
 * Forms (and so every control in one) and selects get autocomplete="off" unless told otherwise:
 * the lab's state is the address, so the browser has no form state to keep for it, and keeping
 * it costs every history.replaceState a pass over every control (#/lights, 178 of them: 2.4–4
 * against 0.7–1.2 ms a change in Chromium 156 here; the a11y test checks every panel).
 */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number | boolean | undefined> = {},
  ...children: Array<Node | string>
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (tag === 'form' || tag === 'select') e.setAttribute('autocomplete', 'off');
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    if (k === 'class') e.className = String(v);
    else if (k === 'text') e.textContent = String(v);
    else e.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) e.append(c);
  return e;
}

const SVG_NS = 'http://www.w3.org/2000/svg';

export function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number | undefined> = {}, ...children: Array<Node | string>): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined) e.setAttribute(k, String(v));
  for (const c of children) e.append(c);
  return e;
}

let idCounter = 0;
export function uid(prefix: string): string {
  return `${prefix}-${++idCounter}`;
}

/** The markup each parent was last given by replaceIfChanged. */
const lastMarkup = new WeakMap<Element, string>();

/**
 * `parent.replaceChildren(...nodes)` unless the nodes' markup equals what it was given last time:
 * an overlay rebuilt on every change (the lights' gizmos while the shininess moves) then keeps its
 * elements, and their labels keep their placement instead of being decluttered again.
 */
export function replaceIfChanged(parent: Element, ...nodes: Element[]): void {
  const markup = nodes.map((n) => n.outerHTML).join('');
  if (lastMarkup.get(parent) === markup && parent.childElementCount === nodes.length) return;
  lastMarkup.set(parent, markup);
  parent.replaceChildren(...nodes);
}
