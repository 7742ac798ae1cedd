import { h, svg } from '../../ui/dom.ts';
import { FigureText } from '../../plot/figure-text.ts';
import { formatNumber } from '../../ui/format.ts';
import { falseColourInto } from './metrics.ts';

/**
 * The error image of one point in false colour, with its scale: black is no error, yellow the
 * point's largest interior error. Pixels outside the interior (background, silhouette) are grey.
 */
export class ErrorImage {
  readonly element: HTMLElement;
  private canvas: HTMLCanvasElement;
  private scaleTop: SVGTextElement;
  private caption: HTMLElement;
  private text: FigureText;
  private ctx: CanvasRenderingContext2D | null = null;
  private pixels: ImageData | null = null;

  constructor() {
    this.canvas = h('canvas', { 'data-plot': 'error-image', role: 'img', 'aria-label': 'Error image of the selected point in false colour', class: 'error-image' });
    const gradId = `ramp-${Math.random().toString(36).slice(2, 8)}`;
    const grad = svg('linearGradient', { id: gradId, x1: 0, y1: 1, x2: 0, y2: 0 });
    for (let k = 0; k <= 8; k++) {
      const c = new Uint8ClampedArray(3);
      falseColourInto(k / 8, c, 0);
      const [r, g, b] = c;
      grad.append(svg('stop', { offset: k / 8, 'stop-color': `rgb(${r},${g},${b})` }));
    }
    this.scaleTop = svg('text', { x: 26, y: 14, 'data-text': 'tick' }, '');
    const scale = svg(
      'svg',
      { 'data-plot': 'error-scale', class: 'plot', viewBox: '0 0 90 260', width: 90, height: 260, role: 'img', 'aria-label': 'Colour scale of the error image' },
      svg('defs', {}, grad),
      svg('rect', { x: 4, y: 8, width: 18, height: 240, fill: `url(#${gradId})`, stroke: '#555' }),
      this.scaleTop,
      svg('text', { x: 26, y: 252, 'data-text': 'tick' }, '0'),
    );
    this.text = new FigureText(scale);
    this.caption = h('figcaption');
    this.element = h('figure', { class: 'plot-figure error-figure' }, h('div', { class: 'error-row' }, this.canvas, scale), this.caption);
  }

  /** `top` is the error drawn yellow (the 99th percentile: a few rim pixels would otherwise darken the rest). */
  show(image: Float32Array, size: number, top: number, maxerr: number, label: string): void {
    const c = this.canvas;
    // setting a canvas's size, even to the one it has, clears and reallocates it
    if (c.width !== size || c.height !== size) {
      c.width = size;
      c.height = size;
    }
    const ctx = (this.ctx ??= c.getContext('2d'));
    if (!ctx) return;
    // every pixel is written below: the last picture's buffer is reused
    const out = this.pixels?.width === size ? this.pixels : (this.pixels = ctx.createImageData(size, size));
    if (!(top > 0)) top = 1;
    const data = out.data;
    for (let y = 0; y < size; y++) {
      for (let x = 0; x < size; x++) {
        const e = image[(size - 1 - y) * size + x]!; // GL rows are bottom to top
        const k = (y * size + x) * 4;
        if (Number.isNaN(e)) data[k] = data[k + 1] = data[k + 2] = 96;
        else falseColourInto(e / top, data, k);
        data[k + 3] = 255;
      }
    }
    ctx.putImageData(out, 0, 0);
    this.scaleTop.textContent = `≥ ${formatNumber(top)}`;
    this.text.refresh();
    this.caption.textContent = `${label}: |mesh − exact sphere|, largest of r, g, b; yellow from the 99th percentile ${formatNumber(top)} (${formatNumber(top * 255, 3)}/255) up to the largest, ${formatNumber(maxerr)}. Grey: outside the interior (background, or covered by only one of the two: the silhouette).`;
  }
}
