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

/** The symbolic form, then the numbers substituted, as two LaTeX lines. */
export function equationTex(e: EquationNumbers, on: TermName | null, lobe: 'v·r' | 'n·h' = e.lights[0]?.baseName ?? 'v·r'): { symbolic: string; numbers: string } {
  const base = lobe === 'v·r' ? '\\mathbf{v}\\cdot\\mathbf{r}' : '\\mathbf{n}\\cdot\\mathbf{h}';
  const symbolic = `I = ${term('ambient', on, 'I_a k_a')} + \\sum_{l} I_l\\,\\big(${term('diffuse', on, 'k_d\\,(\\mathbf{n}\\cdot\\mathbf{l})')} + ${term('specular', on, `k_s\\,(${base})^{n}`)}\\big)`;
  const parts: string[] = [];
  if (e.emission !== 0) parts.push(`\\underbrace{${num(e.emission)}}_{\\text{emission}}`);
  parts.push(term('ambient', on, `${num(e.ambientLight)}\\cdot${num(e.ka)}`));
  for (const l of e.lights) {
    const scale = l.lobeScale !== undefined && l.lobeScale !== 1 ? `${num(l.lobeScale)}\\cdot` : '';
    const lobe = l.masked ? `0` : `${scale}${num(l.base)}^{${num(l.shininess)}}`;
    const d = term('diffuse', on, `${num(l.diffuseLight)}\\cdot${num(l.kd)}\\cdot${num(l.nDotL)}`);
    const s = term('specular', on, `${num(l.specularLight)}\\cdot${num(l.ks)}\\cdot${lobe}`);
    const f = l.factor !== 1 ? `${num(l.factor)}\\cdot` : '';
    parts.push(`\\underbrace{${f}\\big(${d} + ${s}\\big)}_{L${l.index}}`);
  }
  return { symbolic, numbers: `I = ${parts.join(' + ')} = ${num(e.total)}` };
}

/**
 * \htmlClass is trusted (it only adds a class, for the term highlight), and KaTeX's strict mode
 * is told so: by default it warns on the console that \htmlClass is not LaTeX, on every
 * typesetting (six warnings per slider move in #/lights).
 */
const KATEX_OPTIONS = {
  output: 'htmlAndMathml' as const,
  throwOnError: false,
  displayMode: true,
  trust: (c: { command: string }) => c.command === '\\htmlClass',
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
      this.render(this.numbersTex, this.numbers, KATEX_OPTIONS);
    }
  }
}
