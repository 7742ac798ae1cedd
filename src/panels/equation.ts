/**
 * Slide 73's whole lighting model with the current numbers in, term by term:
 *
 *   I = I_a·k_a + Σ_lights I_l · (k_d (n·l) + k_s (v·r)^n)
 *
 * typeset with KaTeX, which is fetched when a panel that shows it opens (src/panels/katex-render.ts):
 * the panel draws its views meanwhile, and awaits typeset() after them, so that data-ready still
 * means the equation is typeset.
 * The slide writes k_s·I_ambient for the first term; the ambient reflectance k_a is meant, and
 * the caption says so. One colour channel (a scalar), as the slide writes it.
 */
import './equation.css';
import { h } from '../ui/dom.ts';

export type TermName = 'ambient' | 'diffuse' | 'specular';

/** One light's part of the sum, in one channel. */
export interface LightTerm {
  /** the light's number, as the panel names it (L0, L1, …) */
  index: number;
  /** attenuation × spot factor: 1 for a directional light */
  factor: number;
  /** the light's diffuse and specular intensities I_l (OpenGL lets them differ) */
  diffuseLight: number;
  specularLight: number;
  kd: number;
  ks: number;
  /** max(0, n·l) */
  nDotL: number;
  /** the lobe's base, max(0, v·r) or max(0, n·h), and its name */
  base: number;
  baseName: 'v·r' | 'n·h';
  shininess: number;
  /** a scale on the lobe (the energy normalisation of #/phong), 1 when none */
  lobeScale?: number;
  /** the specular term is masked to 0: the light is below the surface (n·l ≤ 0), or the viewer is */
  masked: boolean;
  /** the term's values, as the model computes them (the specular one masked by n·l > 0, …) */
  diffuse: number;
  specular: number;
}

export interface EquationNumbers {
  /** the ambient light reaching the point (all lights' ambient parts, attenuated) and k_a */
  ambientLight: number;
  ka: number;
  ambient: number;
  emission: number;
  lights: readonly LightTerm[];
  total: number;
}

/** Three significant digits, as plain LaTeX (no exponent notation below 10⁻⁶: it shows 0). */
function num(x: number): string {
  if (!Number.isFinite(x)) return '0';
  if (Math.abs(x) < 5e-7) return '0';
  const s = String(Number(x.toPrecision(3)));
  return s.includes('e') ? `${Number(x.toExponential(2)).toExponential(2).replace(/e([+-]\d+)/, (_m, e: string) => `\\times10^{${Number(e)}}`)}` : s;
}

/** A term wrapped for highlighting: a class per term, `eq-on` when its view is shown. */
function term(name: TermName, on: TermName | null, tex: string): string {
  return `\\htmlClass{eq-term eq-${name}${on === name ? ' eq-on' : ''}}{${tex}}`;
}

/**
 * A number of the numbers line, as a slot: a plain decimal (its sign outside) is wrapped in
 * \htmlData{n=k}{…}, so that a later state with the same shape (the LaTeX with every slot's
 * digits replaced by a stand-in: shapeOf) changes only the slots' text on the page (LiveEquation), not the typesetting.
 * Any other form (0 from a tiny value, a power of ten) is part of the shape.
 */
function slotter(): (x: number) => string {
  let k = 0;
  return (x) => {
    const s = num(x);
    const m = /^(-?)(\d+(?:\.\d+)?)$/.exec(s);
    return m ? `${m[1]}\\htmlData{n=${k++}}{${m[2]}}` : s;
  };
}

const SLOT = /\\htmlData\{n=(\d+)\}\{([\d.]+)\}/g;

/** A slot's stand-in in a line's shape: digits no number of the line has (9…9 around k). */
const sentinel = (k: number): string => `9${String(k).padStart(4, '0')}9`;

/**
 * The numbers line's shape, each slot's digits replaced by its stand-in (two states with the same
 * shape differ only in their slots' digits; the shape is what a new one is typeset from), and
 * the slots' digits in order.
 */
function shapeOf(tex: string): { shape: string; values: string[] } {
  const values: string[] = [];
  const shape = tex.replace(SLOT, (_m, k: string, v: string) => {
    values[Number(k)] = v;
    return `\\htmlData{n=${k}}{${sentinel(Number(k))}}`;
  });
  return { shape, values };
}

/** The symbolic form, then the numbers substituted, as two LaTeX lines. */
export function equationTex(e: EquationNumbers, on: TermName | null, lobe: 'v·r' | 'n·h' = e.lights[0]?.baseName ?? 'v·r'): { symbolic: string; numbers: string } {
  const base = lobe === 'v·r' ? '\\mathbf{v}\\cdot\\mathbf{r}' : '\\mathbf{n}\\cdot\\mathbf{h}';
  const symbolic = `I = ${term('ambient', on, 'I_a k_a')} + \\sum_{l} I_l\\,\\big(${term('diffuse', on, 'k_d\\,(\\mathbf{n}\\cdot\\mathbf{l})')} + ${term('specular', on, `k_s\\,(${base})^{n}`)}\\big)`;
  const n = slotter(); // in the order the numbers are written
  const parts: string[] = [];
  if (e.emission !== 0) parts.push(`\\underbrace{${n(e.emission)}}_{\\text{emission}}`);
  parts.push(term('ambient', on, `${n(e.ambientLight)}\\cdot${n(e.ka)}`));
  for (const l of e.lights) {
    const f = l.factor !== 1 ? `${n(l.factor)}\\cdot` : '';
    const d = term('diffuse', on, `${n(l.diffuseLight)}\\cdot${n(l.kd)}\\cdot${n(l.nDotL)}`);
    const light = `${n(l.specularLight)}\\cdot${n(l.ks)}\\cdot`;
    const scale = !l.masked && l.lobeScale !== undefined && l.lobeScale !== 1 ? `${n(l.lobeScale)}\\cdot` : '';
    const lobe = l.masked ? `0` : `${scale}${n(l.base)}^{${n(l.shininess)}}`;
    const s = term('specular', on, `${light}${lobe}`);
    parts.push(`\\underbrace{${f}\\big(${d} + ${s}\\big)}_{L${l.index}}`);
  }
  return { symbolic, numbers: `I = ${parts.join(' + ')} = ${n(e.total)}` };
}

/**
 * \htmlClass and \htmlData are trusted (they only add a class, for the term highlight, and a
 * slot's number), and KaTeX's strict mode is told so: by default it warns on the console that
 * they are not LaTeX, on every typesetting (six warnings per slider move in #/lights).
 */
const KATEX_OPTIONS = {
  output: 'htmlAndMathml' as const,
  throwOnError: false,
  displayMode: true,
  trust: (c: { command: string }) => c.command === '\\htmlClass' || c.command === '\\htmlData',
  strict: (code: string) => (code === 'htmlExtension' ? 'ignore' : 'warn'),
};

type Render = typeof import('./katex-render.ts').render;
let katexModule: Promise<Render> | null = null;
/** KaTeX's chunk, requested once for the whole page. */
const loadKatex = (): Promise<Render> => (katexModule ??= import('./katex-render.ts').then((m) => m.render));

/**
 * The equation's figure. update() re-typesets only when the LaTeX changes (the numbers or the
 * highlighted term), not on every frame. Until KaTeX has arrived the lines are empty and the
 * figure is aria-busy; typeset() resolves once the latest LaTeX is on the page.
 */
export class LiveEquation {
  readonly element: HTMLElement;
  // a line wider than its column scrolls sideways: focusable, so the keyboard can scroll it too
  private symbolic = h('div', { class: 'eq-line', 'data-equation': 'symbolic', tabindex: 0, role: 'region', 'aria-label': 'The equation' });
  private numbers = h('div', { class: 'eq-line', 'data-equation': 'numbers', tabindex: 0, role: 'region', 'aria-label': 'The equation, its numbers filled in' });
  private symbolicTex = '';
  private numbersTex = '';
  /** the LaTeX on the page now, per line ('' before KaTeX has typeset it) */
  private shown = { symbolic: '', numbers: '' };
  /** the numbers line's shape on the page, and each slot's text nodes there (null: typeset whole) */
  private shownShape = '';
  private slots: Slot[] | null = null;
  private render: Render | null = null;
  private readonly loaded: Promise<void>;

  constructor(caption: string) {
    this.element = h('figure', { class: 'equation-figure', 'data-equation-figure': '', 'aria-busy': 'true' }, this.symbolic, this.numbers, h('figcaption', { text: caption }));
    this.loaded = loadKatex().then(
      (render) => {
        this.render = render;
        this.element.removeAttribute('aria-busy');
        this.flush();
      },
      (e: unknown) => {
        // offline before the chunk was cached: say so in the figure, the rest of the panel works
        this.element.removeAttribute('aria-busy');
        this.symbolic.textContent = `The equation could not be typeset: KaTeX did not load (${e instanceof Error ? e.message : String(e)}).`;
      },
    );
  }

  /** e = null: nothing to substitute (the probe is off the sphere): the symbolic form only */
  update(e: EquationNumbers | null, on: TermName | null, lobe: 'v·r' | 'n·h'): void {
    const tex = e ? equationTex(e, on, lobe) : { symbolic: equationTex({ ambientLight: 0, ka: 0, ambient: 0, emission: 0, lights: [], total: 0 }, on, lobe).symbolic, numbers: '\\text{the probe is off the sphere: no numbers to put in}' };
    this.symbolicTex = tex.symbolic;
    this.numbersTex = tex.numbers;
    this.element.dataset.highlight = on ?? 'none';
    this.flush();
  }

  /** Resolves once KaTeX has loaded (or failed to) and the latest LaTeX is typeset. */
  typeset(): Promise<void> {
    return this.loaded;
  }

  // each line is typeset only when its own LaTeX changed: a slider moves the numbers, and the
  // symbolic line changes only with the highlighted term or the lobe's form
  private flush(): void {
    if (!this.render) return;
    if (this.symbolicTex !== this.shown.symbolic) {
      this.shown.symbolic = this.symbolicTex;
      this.render(this.symbolicTex, this.symbolic, KATEX_OPTIONS);
    }
    if (this.numbersTex !== this.shown.numbers) {
      this.shown.numbers = this.numbersTex;
      const { shape, values } = shapeOf(this.numbersTex);
      if (shape !== this.shownShape) {
        // a new shape: typeset once with stand-ins, then find each slot's text in the HTML and
        // the MathML. Typesetting costs 2–3 ms of script and a relayout of the whole line; a
        // slider that moves the numbers only writes their text.
        this.shownShape = shape;
        this.render(shape, this.numbers, KATEX_OPTIONS);
        this.slots = findSlots(this.numbers, values.length);
      }
      if (!this.slots) this.render(this.numbersTex, this.numbers, KATEX_OPTIONS);
      else {
        this.slots.forEach((slot, k) => {
          const v = values[k]!;
          for (const t of slot) if (t.data !== v) t.data = v;
        });
        const note = this.numbers.querySelector('annotation');
        if (note) note.textContent = this.numbersTex;
      }
    }
  }
}

/** A slot's text nodes: the one in KaTeX's HTML and the one in its MathML. */
type Slot = [Text, Text];

/**
 * Each slot's two text nodes in a line typeset with sentinel() stand-ins, or null when any slot's
 * stand-in is not exactly one text node in the HTML and one in the MathML (then the caller
 * typesets the real line, as before slots).
 */
function findSlots(root: HTMLElement, count: number): Slot[] | null {
  const found = new Map<string, Text[]>();
  const walk = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  for (let t = walk.nextNode() as Text | null; t; t = walk.nextNode() as Text | null) {
    if (t.parentElement?.closest('annotation')) continue;
    const list = found.get(t.data);
    if (list) list.push(t);
    else found.set(t.data, [t]);
  }
  const slots: Slot[] = [];
  for (let k = 0; k < count; k++) {
    const nodes = found.get(sentinel(k));
    const html = nodes?.filter((t) => t.parentElement?.closest('.katex-html'));
    const mathml = nodes?.filter((t) => t.parentElement?.closest('.katex-mathml'));
    if (nodes?.length !== 2 || html?.length !== 1 || mathml?.length !== 1) return null;
    slots.push([html[0]!, mathml[0]!]);
  }
  return slots;
}
