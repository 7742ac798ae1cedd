import { h } from './dom.ts';

/** Shortest gap between two announcements: a dragged slider must not flood a screen reader. */
export const ANNOUNCE_INTERVAL_MS = 1000;

/**
 * A visually hidden aria-live="polite" region. say() is throttled: at most one announcement per
 * interval, and the last text of a burst is always spoken (trailing edge).
 */
export class Announcer {
  readonly element: HTMLElement;
  private last = -Infinity;
  private pending: string | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly interval = ANNOUNCE_INTERVAL_MS) {
    this.element = h('div', { class: 'sr-only', 'aria-live': 'polite', 'aria-atomic': 'true', 'data-announce': '' });
  }

  say(text: string): void {
    this.pending = text;
    if (this.timer !== null) return;
    const wait = this.last + this.interval - performance.now();
    if (wait <= 0) this.flush();
    else this.timer = setTimeout(() => this.flush(), wait);
  }

  private flush(): void {
    this.timer = null;
    if (this.pending === null) return;
    if (this.element.textContent !== this.pending) this.element.textContent = this.pending;
    this.pending = null;
    this.last = performance.now();
  }

  dispose(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    this.pending = null;
  }
}
