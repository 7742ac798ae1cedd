import { h } from './dom.ts';

/**
 * The role="alert" notice area: what the user must see (a parameter replaced, no WebGL2, a
 * shader that failed, a lost context), in words a student understands. Text only.
 */
export class NoticeArea {
  readonly element: HTMLElement;
  private keyed = new Map<string, HTMLElement>();
  /** who raised each notice: a panel's notices go when the panel goes (dropOwner) */
  private owners = new WeakMap<HTMLElement, object>();

  constructor() {
    this.element = h('div', { class: 'notices', role: 'alert', 'aria-live': 'assertive' });
  }

  /**
   * Add a notice. With a key, a later notice of the same key replaces it; null removes it.
   * `owner` (a mounted panel) ties the notice to it: dropOwner(owner) removes them together.
   */
  show(message: string | null, key?: string, owner?: object): void {
    if (key !== undefined) {
      const old = this.keyed.get(key);
      if (message === null) {
        old?.remove();
        this.keyed.delete(key);
        return;
      }
      if (old) {
        old.textContent = message;
        return;
      }
    }
    if (message === null) return;
    const item = h('p', { class: 'notice', text: message });
    const close = h('button', { type: 'button', class: 'notice-close', 'aria-label': 'Dismiss notice', text: '×' });
    close.addEventListener('click', () => {
      item.remove();
      if (key !== undefined) this.keyed.delete(key);
    });
    item.append(close);
    if (owner) this.owners.set(item, owner);
    if (key !== undefined) this.keyed.set(key, item);
    this.element.append(item);
    while (this.element.childElementCount > 8) this.element.firstElementChild?.remove();
  }

  /**
   * Remove the notices `owner` raised (null: those no panel raised, e.g. the router's);
   * `keepKeyed` keeps the standing ones (a view that cannot draw says so until it can).
   */
  dropOwner(owner: object | null, keepKeyed = false): void {
    const keyedItems = new Set(this.keyed.values());
    for (const item of [...this.element.children] as HTMLElement[]) {
      if ((this.owners.get(item) ?? null) !== owner) continue;
      if (keepKeyed && keyedItems.has(item)) continue;
      item.remove();
      for (const [k, v] of this.keyed) if (v === item) this.keyed.delete(k);
    }
  }

  clear(): void {
    this.element.replaceChildren();
    this.keyed.clear();
  }
}
