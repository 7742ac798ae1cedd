import { length, type Vec3 } from '../../model/vec.ts';
import { h } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import type { Derivation, ReflectState, Step } from './model.ts';

export const STEP_TITLES: readonly string[] = [
  'P = N cos θ: the projection of L onto N',
  'P = N(N·L), since L and N are unit length',
  '2P = R + L: the parallelogram',
  'R = 2N(N·L) − L',
];

const f = (x: number): string => formatNumber(x, 3);
const vec = (v: Vec3): string => `(${f(v[0])}, ${f(v[1])})`;

/**
 * The four steps of slides 68–72, each with its equation filled in with the current numbers.
 * Steps after the current one are not derived yet and stay hidden, as on the slides.
 */
export class Equations {
  readonly element: HTMLOListElement;
  private items: Array<{ li: HTMLLIElement; live: HTMLElement; warn: HTMLElement }> = [];

  constructor() {
    this.element = h('ol', { class: 'reflect-steps' });
    STEP_TITLES.forEach((t, i) => {
      const live = h('div', { class: 'eq-live', 'data-eq': String(i + 1) });
      const warn = h('div', { class: 'eq-warn' });
      const li = h('li', { 'data-step': String(i + 1) }, h('div', { class: 'eq-title', text: t }), live, warn);
      this.items.push({ li, live, warn });
      this.element.append(li);
    });
  }

  update(s: ReflectState, d: Derivation): void {
    const unit = Math.abs(s.nlen - 1) < 1e-12;
    const nl = f(s.nlen);
    const lines: Array<[string, string]> = [
      [
        `P = N cos θ = ${vec(d.N)} × cos ${f(s.theta)}° = ${vec(d.N)} × ${f(d.cosTheta)} = ${vec(d.pCos)}`,
        unit ? '' : `With |N| = ${nl} this is |N| times the projection of L onto N, which is N̂ cos θ = ${vec(d.trueP)} (the open circle).`,
      ],
      [
        `P = N (N·L) = ${vec(d.N)} × ${f(d.ndotl)} = ${vec(d.P)}, because N·L = |N| |L| cos θ = cos θ for unit N and L.`,
        unit ? '' : `Here N·L = |N| cos θ = ${f(d.ndotl)}, not cos θ = ${f(d.cosTheta)}: P is |N|² = ${f(s.nlen * s.nlen)} times the projection.`,
      ],
      [
        `2P = R + L: 2P = ${vec(d.twoP)}. R and L make the same angle with N and have the same length, so their sum, the parallelogram's diagonal, lies along N.`,
        '',
      ],
      [
        `R = 2P − L = 2N(N·L) − L = ${vec(d.twoP)} − ${vec(d.L)} = ${vec(d.R)}, |R| = ${f(d.rlen)}`,
        unit ? '' : `With |N| = ${nl} this R is ${f(d.rError)}° away from the mirror direction ${vec(d.mirror)} and has length ${f(d.rlen)}, not ${f(length(d.L))}. Normalise N first.`,
      ],
    ];
    this.items.forEach((it, i) => {
      const step = (i + 1) as Step;
      it.li.hidden = step > s.step;
      it.li.classList.toggle('current', step === s.step);
      if (step === s.step) it.li.setAttribute('aria-current', 'step');
      else it.li.removeAttribute('aria-current');
      it.live.textContent = lines[i]![0];
      it.warn.textContent = lines[i]![1];
      it.warn.hidden = lines[i]![1] === '';
    });
  }
}
