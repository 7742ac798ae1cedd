import { rgbOfHsv, type Hsv, type Rgb } from '../../model/colour.ts';
import { FigureText } from '../../plot/figure-text.ts';
import { svg } from '../../ui/dom.ts';

/** Set one style property through the CSSOM (a style attribute is refused by a strict CSP). */
function styled<E extends SVGElement>(e: E, property: 'mixBlendMode' | 'isolation', value: string): E {
  e.style[property] = value;
  return e;
}

const f2 = (x: number): string => x.toFixed(2);
const css = (c: readonly number[]): string => `rgb(${c.map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255)).join(', ')})`;
const label = (x: number, y: number, text: string, extra: Record<string, string | number> = {}): SVGTextElement =>
  svg('text', { x: f2(x), y: f2(y), 'font-size': 15, 'font-weight': 600, fill: '#222', stroke: '#fff', 'stroke-width': 3, 'paint-order': 'stroke', ...extra }, text);

const CORNERS: ReadonlyArray<readonly [Rgb, string]> = [
  [[0, 0, 0], 'black'], [[1, 0, 0], 'red'], [[0, 1, 0], 'green'], [[0, 0, 1], 'blue'],
  [[0, 1, 1], 'cyan'], [[1, 0, 1], 'magenta'], [[1, 1, 0], 'yellow'], [[1, 1, 1], 'white'],
];

/**
 * Slide 23: the RGB cube in an oblique view, black at the origin, red to the right, green into
 * the page, blue up; the grey diagonal from black to white; the current colour with the path
 * r along red, g along green, b along blue that reaches it. CMY (slide 24) is the same point
 * measured from the white corner: c = 1 − r, and so on.
 */
export class CubeDiagram {
  readonly element: SVGSVGElement;
  private point: SVGCircleElement;
  private path: SVGPolylineElement[];
  private text: SVGTextElement;
  private figureText: FigureText;
  private static readonly O = [105, 325] as const;
  private static readonly S = 185;

  static project(c: Rgb): [number, number] {
    const [ox, oy] = CubeDiagram.O, s = CubeDiagram.S;
    // screen directions of the r, g, b axes (y down): red right, green back and up-right, blue up
    return [ox + s * (c[0] * 1 + c[1] * 0.45), oy + s * (c[0] * 0.12 - c[1] * 0.42 - c[2] * 0.95)];
  }

  constructor() {
    this.element = svg('svg', { 'data-plot': 'cube', class: 'plot colour-cube', viewBox: '0 0 460 390', width: 460, height: 390, role: 'img', 'aria-label': 'The RGB colour cube with the current colour marked' });
    const P = CubeDiagram.project;
    const edges = svg('g', { stroke: '#8a8f99', 'stroke-width': 1.5, fill: 'none' });
    for (const [a] of CORNERS) for (const [b] of CORNERS) {
      const diff = a.reduce((n, v, i) => n + Math.abs(v - b[i]!), 0);
      if (diff === 1 && a.join() < b.join()) {
        const [x1, y1] = P(a), [x2, y2] = P(b);
        const hidden = a.join() === '0,0,0' || b.join() === '0,0,0'; // the three edges at black are behind
        edges.append(svg('line', { x1: f2(x1), y1: f2(y1), x2: f2(x2), y2: f2(y2), 'stroke-dasharray': hidden ? '5 4' : undefined }));
      }
    }
    const [kx, ky] = P([0, 0, 0]), [wx, wy] = P([1, 1, 1]);
    const grey = svg('line', { x1: f2(kx), y1: f2(ky), x2: f2(wx), y2: f2(wy), stroke: '#555', 'stroke-width': 2, 'stroke-dasharray': '2 4' });
    const corners = svg('g');
    for (const [c, name] of CORNERS) {
      const [x, y] = P(c);
      corners.append(svg('circle', { cx: f2(x), cy: f2(y), r: 9, fill: css(c), stroke: '#333', 'stroke-width': 1.5 }));
      const right = c[0] === 1;
      corners.append(label(x + (right ? 13 : -13), y + (c[2] === 1 ? -10 : 20), name, { 'text-anchor': right ? 'start' : 'end' }));
    }
    this.path = ['#c0392b', '#1b7f3b', '#0b5cad'].map((stroke) => svg('polyline', { fill: 'none', stroke, 'stroke-width': 4, 'stroke-linecap': 'round' }));
    this.point = svg('circle', { r: 12, stroke: '#111', 'stroke-width': 3 });
    this.text = label(0, 0, '');
    this.element.append(svg('title', {}, 'The RGB colour cube'), edges, grey, ...this.path, corners, this.point, this.text);
    // the page's text scale (the stage's label size, whatever the cube's own scale) and no overlaps
    this.figureText = new FigureText(this.element);
  }

  update(rgb: Rgb): void {
    const P = CubeDiagram.project;
    const steps: Rgb[] = [[0, 0, 0], [rgb[0], 0, 0], [rgb[0], rgb[1], 0], rgb];
    this.path.forEach((p, i) => p.setAttribute('points', [P(steps[i]!), P(steps[i + 1]!)].map((q) => q.map(f2).join(',')).join(' ')));
    const [x, y] = P(rgb);
    this.point.setAttribute('cx', f2(x));
    this.point.setAttribute('cy', f2(y));
    this.point.setAttribute('fill', css(rgb));
    this.text.setAttribute('x', f2(x + 16));
    this.text.setAttribute('y', f2(y - 14));
    // the point it labels: where the corners' labels or the cube's edge leave no room to its
    // upper right, the label takes another side of the point (src/plot/declutter.ts)
    this.text.setAttribute('data-anchor', `${f2(x)} ${f2(y)}`);
    this.text.textContent = `(${rgb.map((v) => v.toFixed(2)).join(', ')})`;
    this.figureText.refresh();
  }
}

/**
 * Slide 24: additive mixing of light (three discs of r, g, b on black, adding) beside
 * subtractive mixing of ink (discs of c, m, y on white paper, multiplying what passes). The
 * centres show the same colour: c, m, y = 1 − r, g, b.
 */
export class MixingDiagram {
  readonly element: SVGSVGElement;
  private add: SVGCircleElement[];
  private sub: SVGCircleElement[];
  private captions: SVGTextElement[];
  private figureText: FigureText;

  constructor() {
    this.element = svg('svg', { 'data-plot': 'mixing', class: 'plot colour-mixing', viewBox: '0 0 460 272', role: 'img', 'aria-label': 'Additive mixing of light beside subtractive mixing of ink' });
    const discs = (cx: number, blend: string): SVGCircleElement[] => [[-30, -18], [30, -18], [0, 34]].map(([dx, dy]) => styled(svg('circle', { cx: cx + dx!, cy: 112 + dy!, r: 52 }), 'mixBlendMode', blend));
    this.add = discs(115, 'screen');
    this.sub = discs(345, 'multiply');
    // each caption fits under its own square (210 wide), set smaller in a narrow stage column
    // (272 tall: room below the squares for a stage-sized line when the figure is small)
    this.captions = [label(115, 258, '', { 'text-anchor': 'middle', 'data-fit-width': 206 }), label(345, 258, '', { 'text-anchor': 'middle', 'data-fit-width': 206 })];
    this.element.append(
      svg('title', {}, 'Additive (light) and subtractive (ink) mixing'),
      styled(svg('g', {}, svg('rect', { x: 10, y: 10, width: 210, height: 205, fill: '#000' }), ...this.add), 'isolation', 'isolate'),
      styled(svg('g', {}, svg('rect', { x: 240, y: 10, width: 210, height: 205, fill: '#fff', stroke: '#c9ccd2' }), ...this.sub), 'isolation', 'isolate'),
      ...this.captions,
    );
    // the page's text scale (a hall-sized label on the stage, however small the figure)
    this.figureText = new FigureText(this.element);
  }

  update(rgb: Rgb, cmy: readonly [number, number, number]): void {
    const add: Rgb[] = [[rgb[0], 0, 0], [0, rgb[1], 0], [0, 0, rgb[2]]];
    // an ink of amount c absorbs c of the red: it passes (1 − c, 1, 1)
    const ink: Rgb[] = [[1 - cmy[0], 1, 1], [1, 1 - cmy[1], 1], [1, 1, 1 - cmy[2]]];
    this.add.forEach((d, i) => d.setAttribute('fill', css(add[i]!)));
    this.sub.forEach((d, i) => d.setAttribute('fill', css(ink[i]!)));
    this.captions[0]!.textContent = 'light adds';
    this.captions[1]!.textContent = 'ink subtracts';
    this.figureText.refresh();
  }
}

/**
 * Slide 25: the hexcone. Seen down its grey diagonal the RGB cube is a hexagon, red, yellow,
 * green, cyan, blue, magenta at 0°, 60°, …; hue is the angle, saturation the distance from the
 * centre as a fraction of the way to the edge, value the size of the hexagon the colour sits on.
 */
export class HexconeDiagram {
  readonly element: SVGSVGElement;
  private level: SVGPolygonElement;
  private point: SVGCircleElement;
  private ray: SVGLineElement;
  private text: SVGTextElement;
  private figureText: FigureText;
  private static readonly C = [150, 140] as const;
  private static readonly R = 110;

  /** The hexcone position of a colour: v · s · (the hexagon's edge point at hue h). */
  static position(hsv: Hsv, scale = 1): [number, number] {
    const k = Math.floor(hsv.h / 60) % 6, f = hsv.h / 60 - Math.floor(hsv.h / 60);
    const corner = (i: number): [number, number] => [Math.cos((i * Math.PI) / 3), -Math.sin((i * Math.PI) / 3)];
    const a = corner(k), b = corner(k + 1);
    const r = HexconeDiagram.R * hsv.s * hsv.v * scale;
    return [HexconeDiagram.C[0] + r * (a[0] + f * (b[0] - a[0])), HexconeDiagram.C[1] + r * (a[1] + f * (b[1] - a[1]))];
  }

  constructor() {
    this.element = svg('svg', { 'data-plot': 'hexcone', class: 'plot colour-hexcone', viewBox: '0 0 300 290', role: 'img', 'aria-label': 'The HSV hexcone seen from above' });
    const [cx, cy] = HexconeDiagram.C;
    const outer = svg('g');
    for (let i = 0; i < 6; i++) {
      const h = i * 60;
      const [x, y] = HexconeDiagram.position({ h, s: 1, v: 1 });
      const [x2, y2] = HexconeDiagram.position({ h: h + 60, s: 1, v: 1 });
      // each sextant from grey to its two pure corners, in the two corners' colours
      outer.append(svg('polygon', { points: `${cx},${cy} ${f2(x)},${f2(y)} ${f2(x2)},${f2(y2)}`, fill: css(rgbOfHsv({ h: h + 30, s: 0.5, v: 1 })), stroke: '#fff', 'stroke-width': 1 }));
      outer.append(svg('circle', { cx: f2(x), cy: f2(y), r: 7, fill: css(rgbOfHsv({ h, s: 1, v: 1 })), stroke: '#333' }));
      // drawn outside its corner; declutter may move it to another side of the corner
      outer.append(label(cx + (x - cx) * 1.2, cy + (y - cy) * 1.2 + 5, `${h}°`, { 'text-anchor': 'middle', 'font-size': 13, 'data-text': 'tick', 'data-anchor': `${f2(x)} ${f2(y)}` }));
    }
    this.level = svg('polygon', { fill: 'none', stroke: '#111', 'stroke-width': 1.5, 'stroke-dasharray': '4 3' });
    this.ray = svg('line', { x1: cx, y1: cy, stroke: '#111', 'stroke-width': 2 });
    this.point = svg('circle', { r: 10, stroke: '#111', 'stroke-width': 3 });
    this.text = label(10, 282, '', { 'font-size': 14 });
    this.element.append(svg('title', {}, 'HSV hexcone'), outer, this.level, this.ray, this.point, this.text);
    this.figureText = new FigureText(this.element);
  }

  update(rgb: Rgb, hsv: Hsv): void {
    const corners = [0, 1, 2, 3, 4, 5].map((i) => HexconeDiagram.position({ h: i * 60, s: 1, v: hsv.v }));
    this.level.setAttribute('points', corners.map((q) => q.map(f2).join(',')).join(' '));
    const [x, y] = HexconeDiagram.position(hsv);
    this.ray.setAttribute('x2', f2(x));
    this.ray.setAttribute('y2', f2(y));
    this.point.setAttribute('cx', f2(x));
    this.point.setAttribute('cy', f2(y));
    this.point.setAttribute('fill', css(rgb));
    this.text.textContent = `h ${hsv.h.toFixed(1)}°, s ${hsv.s.toFixed(2)}, v ${hsv.v.toFixed(2)}`; // (the caption says what is dashed: a label wider than its figure is cut on a narrow stage)
    this.figureText.refresh();
  }
}

/**
 * Slide 26, YIQ: equal amounts of red, green and blue, and the grey of their luminance Y: green is
 * much lighter than red, and red than blue. Then the current colour and its Y.
 */
export class LuminanceSwatches {
  readonly element: SVGSVGElement;
  private current: SVGRectElement;
  private currentGrey: SVGRectElement;
  private currentText: SVGTextElement;
  private figureText: FigureText;

  constructor(yOf: (c: Rgb) => number) {
    this.element = svg('svg', { 'data-plot': 'luminance', class: 'plot colour-luminance', viewBox: '0 0 460 150', role: 'img', 'aria-label': 'Red, green, blue and the current colour above the grey of their Y' });
    const cells: Array<[Rgb, string]> = [[[1, 0, 0], 'red'], [[0, 1, 0], 'green'], [[0, 0, 1], 'blue']];
    cells.forEach(([c, name], i) => {
      const x = 10 + i * 112, y = yOf(c);
      this.element.append(
        svg('rect', { x, y: 10, width: 100, height: 50, fill: css(c) }),
        svg('rect', { x, y: 62, width: 100, height: 50, fill: css([y, y, y]), stroke: '#c9ccd2' }),
        label(x + 50, 134, `Y = ${y.toFixed(2)}`, { 'text-anchor': 'middle', 'font-size': 14, 'data-text': 'tick', 'data-fit-width': 108, 'data-place': '', 'aria-label': `${name}: Y = ${y.toFixed(2)}` }),
      );
    });
    this.current = svg('rect', { x: 346, y: 10, width: 100, height: 50, stroke: '#c9ccd2' });
    this.currentGrey = svg('rect', { x: 346, y: 62, width: 100, height: 50, stroke: '#c9ccd2' });
    this.currentText = label(396, 134, '', { 'text-anchor': 'middle', 'font-size': 14, 'data-text': 'tick', 'data-fit-width': 108, 'data-place': '' });
    this.element.append(this.current, this.currentGrey, this.currentText);
    // each cell's Y under its own cell, at the page's tick size or smaller to fit the cell
    this.figureText = new FigureText(this.element);
  }

  update(rgb: Rgb, y: number): void {
    this.current.setAttribute('fill', css(rgb));
    this.currentGrey.setAttribute('fill', css([y, y, y]));
    this.currentText.textContent = `Y = ${y.toFixed(2)}`;
    this.figureText.refresh();
  }
}
