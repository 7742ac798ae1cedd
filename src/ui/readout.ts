import { h } from './dom.ts';
import { formatNumber } from './format.ts';

/**
 * `<output data-readout="name" data-value="…">text</output>`: data-value is String(x) of the
 * double (never NaN: a NaN is a bug and is reported as such), the text is for people.
 */
export class Readout {
  readonly element: HTMLOutputElement;
  private valueEl: HTMLElement;

  constructor(
    readonly name: string,
    label: string,
    private readonly format: (x: number) => string = (x) => formatNumber(x),
  ) {
    this.element = h('output', { 'data-readout': name, 'aria-label': label });
    this.valueEl = this.element;
  }

  /** Show a value. Non-finite values are replaced by 0 in data-value and reported. */
  set(x: number): void {
    if (!Number.isFinite(x)) {
      console.error(`readout ${this.name}: non-finite value ${x}`);
      x = 0;
    }
    this.element.dataset.value = String(x);
    this.valueEl.textContent = this.format(x);
  }
}

/** A labelled list of readouts. */
export function readoutList(readouts: Array<[string, Readout]>): HTMLElement {
  const dl = h('dl', { class: 'readouts' });
  for (const [label, r] of readouts) dl.append(h('dt', { text: label }), h('dd', {}, r.element));
  return dl;
}
