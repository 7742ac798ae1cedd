import { h } from './dom.ts';

/** The reader asked the system for less motion (prefers-reduced-motion: reduce). */
export function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}

/**
 * An animation with its own Play/Pause button (every animation has a pause). It runs
 * requestAnimationFrame only while playing, so nothing is drawn while nothing moves, and it
 * does not start by itself when the reader prefers reduced motion.
 *
 *   const spin = new Animation('rotation', (dt) => { angle += 30 * dt; host.invalidate(); });
 *   host.side.append(spin.button);
 *   spin.autoplay();
 */
export class Animation {
  readonly button: HTMLButtonElement;
  private raf = 0;
  private last = 0;

  /**
   * tick(dt in seconds); return false to stop (the end of a one-off animation). The button says
   * "Play <label>" / "Pause <label>", or `texts` where given.
   */
  constructor(
    label: string,
    private readonly tick: (dt: number) => boolean | void,
    private readonly texts: { play: string; pause: string } = { play: `Play ${label}`, pause: `Pause ${label}` },
  ) {
    this.button = h('button', { type: 'button', class: 'play', 'aria-pressed': 'false', 'data-animation': label, text: texts.play });
    this.button.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
  }

  get playing(): boolean {
    return this.raf !== 0;
  }

  /** play unless the reader prefers reduced motion */
  autoplay(): void {
    if (!prefersReducedMotion()) this.play();
  }

  play(): void {
    if (this.playing) return;
    this.last = performance.now();
    const step = (t: number): void => {
      const dt = Math.min(0.1, (t - this.last) / 1000); // 0.1 s: a background tab does not jump
      this.last = t;
      if (this.tick(dt) === false) {
        this.raf = 0;
        this.show();
        return;
      }
      this.raf = requestAnimationFrame(step);
    };
    this.raf = requestAnimationFrame(step);
    this.show();
  }

  pause(): void {
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.show();
  }

  private show(): void {
    this.button.setAttribute('aria-pressed', String(this.playing));
    this.button.textContent = this.playing ? this.texts.pause : this.texts.play;
  }

  dispose(): void {
    this.pause();
  }
}
