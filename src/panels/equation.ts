/**
 * Slide 73's whole lighting model with the current numbers in, term by term:
 *
 *   I = I_a·k_a + Σ_lights I_l · (k_d (n·l) + k_s (v·r)^n)
 *
 * typeset with KaTeX (imported only by the panels that show it, so only their chunks carry it).
 * The slide writes k_s·I_ambient for the first term; the ambient reflectance k_a is meant, and
 * the caption says so. One colour channel (a scalar), as the slide writes it.
 */
import katex from 'katex';
import 'katex/dist/katex.min.css';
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

/**
 * The equation's figure. update() re-typesets only when the LaTeX changes (the numbers or the
 * highlighted term), not on every frame.
 */
export class LiveEquation {
  readonly element: HTMLElement;
  private symbolic = h('div', { class: 'eq-line', 'data-equation': 'symbolic' });
  private numbers = h('div', { class: 'eq-line', 'data-equation': 'numbers' });
  private symbolicTex = '';
  private numbersTex = '';

  constructor(caption: string) {
    this.element = h('figure', { class: 'equation-figure', 'data-equation-figure': '' }, this.symbolic, this.numbers, h('figcaption', { text: caption }));
  }

  /** e = null: nothing to substitute (the probe is off the sphere): the symbolic form only */
  update(e: EquationNumbers | null, on: TermName | null, lobe: 'v·r' | 'n·h'): void {
    const tex = e ? equationTex(e, on, lobe) : { symbolic: equationTex({ ambientLight: 0, ka: 0, ambient: 0, emission: 0, lights: [], total: 0 }, on, lobe).symbolic, numbers: '\\text{the probe is off the sphere: no numbers to put in}' };
    // each line is typeset only when its own LaTeX changed: a slider moves the numbers, and the
    // symbolic line changes only with the highlighted term or the lobe's form
    if (tex.symbolic !== this.symbolicTex) {
      this.symbolicTex = tex.symbolic;
      katex.render(tex.symbolic, this.symbolic, KATEX_OPTIONS);
    }
    if (tex.numbers !== this.numbersTex) {
      this.numbersTex = tex.numbers;
      katex.render(tex.numbers, this.numbers, KATEX_OPTIONS);
    }
    this.element.dataset.highlight = on ?? 'none';
  }
}
