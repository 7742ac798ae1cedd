import { h } from './dom.ts';

/**
 * The role="alert" notice area: what the user must see (a parameter replaced, no WebGL2, a
 * shader that failed, a lost context), in words a student understands. Text only.
 */
export class NoticeArea {
  readonly element: HTMLElement;
  private keyed = new Map<string, HTMLElement>();

  constructor() {
    this.element = h('div', { class: 'notices', role: 'alert', 'aria-live': 'assertive' });
  }

  /** Add a notice. With a key, a later notice of the same key replaces it; null removes it. */
  show(message: string | null, key?: string): void {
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
    if (key !== undefined) this.keyed.set(key, item);
    this.element.append(item);
    while (this.element.childElementCount > 8) this.element.firstElementChild?.remove();
  }

  clear(): void {
    this.element.replaceChildren();
    this.keyed.clear();
  }
}
