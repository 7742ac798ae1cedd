import type { UniformValue } from '../../gl/program.ts';
import type { NumberParam, ParamSpec, ParamValue, ParamValues, Schema, VectorParam } from '../../params/schema.ts';
import { h } from '../../ui/dom.ts';
import { lightPrefix } from './schema.ts';
import type { LightsState } from './model.ts';

/** A token of the listing: text, or a number bound to a parameter (component `index`). */
type Tok = string | { param: string; index?: number; fixed?: number };

/** Shortest readable text of a number in the listing. */
export function codeNumber(x: number): string {
  const t = Number(x.toFixed(3));
  return String(Object.is(t, -0) ? 0 : t);
}

/**
 * The equivalent OpenGL 1.x calls of slide 80 with the current numbers. Every number that is a
 * parameter can be dragged sideways (or focused and changed with the arrow keys): the signature
 * of Nate Robins' lightmaterial and lightposition tutors.
 */
export class CodeListing {
  readonly element: HTMLElement;
  private pre: HTMLElement;
  private uniformsPre: HTMLElement;
  private shape = '';
  private numbers: Array<{ el: HTMLElement; param: string; index?: number }> = [];

  constructor(
    private readonly schema: Schema,
    private readonly set: (changes: Record<string, ParamValue>) => void,
    private readonly values: () => ParamValues,
  ) {
    this.pre = h('pre', { class: 'gl-code', 'data-code': 'opengl' });
    this.uniformsPre = h('pre', { class: 'gl-code', 'data-code': 'uniforms' });
    this.element = h(
      'figure',
      { class: 'code-figure' },
      h('figcaption', { text: 'The same scene in OpenGL 1.x calls (slide 80), whose specular is always Blinn-Phong’s. Drag a highlighted number sideways, or focus it and use ↑/↓ (Shift: fine steps).' }),
      this.pre,
      h('details', {}, h('summary', { text: 'GLSL uniform values the lab sets (this frame)' }), this.uniformsPre),
    );
  }

  private spec(param: string): ParamSpec | undefined {
    return this.schema.find((p) => p.name === param);
  }

  private lines(s: LightsState, values: ParamValues): Tok[][] {
    const L: Tok[][] = [];
    const vec = (param: string, n: number, extra?: string): Tok[] => {
      const out: Tok[] = ['{ '];
      for (let i = 0; i < n; i++) {
        out.push({ param, index: i });
        if (i < n - 1) out.push(', ');
      }
      if (extra) out.push(`, ${extra}`);
      out.push(' }');
      return out;
    };
    const lightLines = (): void => {
      for (const l of s.lights) {
        const p = lightPrefix(l.index);
        const gl = `GL_LIGHT${l.index}`;
        if (l.type === 'ambient') {
          L.push([`// light ${l.index}: ambient: no position or direction, only an ambient part`]);
          L.push([`GLfloat amb${l.index}[] = `, ...vec(`${p}color`, 3, '1'), ';']);
          L.push([`glLightfv(${gl}, GL_AMBIENT,  amb${l.index});`]);
          L.push([`glLightfv(${gl}, GL_DIFFUSE,  black);`]);
          L.push([`glLightfv(${gl}, GL_SPECULAR, black);`]);
        } else {
          L.push([`// light ${l.index}: ${l.type}${l.type === 'directional' ? ' (w = 0: a direction toward the light)' : ' (w = 1: a position)'}`]);
          L.push([`GLfloat col${l.index}[] = `, ...vec(`${p}color`, 3, '1'), ';']);
          L.push([`glLightfv(${gl}, GL_AMBIENT,  scaled(col${l.index}, `, { param: `${p}ambient` }, '));']);
          L.push([`glLightfv(${gl}, GL_DIFFUSE,  scaled(col${l.index}, `, { param: `${p}diffuse` }, '));']);
          L.push([`glLightfv(${gl}, GL_SPECULAR, scaled(col${l.index}, `, { param: `${p}specular` }, '));']);
          L.push([`GLfloat pos${l.index}[] = `, ...vec(`${p}pos`, 3, l.type === 'directional' ? '0' : '1'), ';']);
          L.push([`glLightfv(${gl}, GL_POSITION, pos${l.index});`]);
          if (l.type !== 'directional') {
            L.push(['// attenuation, slide 77: 1 / (a r² + b r + c) with a = QUADRATIC (k_q), b = LINEAR (k_l), c = CONSTANT (k_c)']);
            L.push([`glLightf(${gl}, GL_CONSTANT_ATTENUATION, `, { param: `${p}kc` }, ');']);
            L.push([`glLightf(${gl}, GL_LINEAR_ATTENUATION, `, { param: `${p}kl` }, ');']);
            L.push([`glLightf(${gl}, GL_QUADRATIC_ATTENUATION, `, { param: `${p}kq` }, ');']);
          }
          if (l.type === 'spot') {
            L.push([`GLfloat dir${l.index}[] = `, ...vec(`${p}dir`, 3), ';']);
            L.push([`glLightfv(${gl}, GL_SPOT_DIRECTION, dir${l.index});`]);
            L.push([`glLightf(${gl}, GL_SPOT_CUTOFF, `, { param: `${p}cutoff` }, ');   // 180: no cone']);
            L.push([`glLightf(${gl}, GL_SPOT_EXPONENT, `, { param: `${p}exponent` }, ');']);
          }
        }
        L.push([`glEnable(${gl});`]);
      }
    };
    L.push(['// scaled(c, s) stands for { s·c[0], s·c[1], s·c[2], 1 }: a light’s parts are its colour × a weight']);
    L.push(['GLfloat black[] = { 0, 0, 0, 1 };']);
    L.push(['glEnable(GL_LIGHTING);']);
    L.push(['glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);   // the lab’s ambient light comes from its lights']);
    L.push(['glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);   // v per point, not (0,0,1)']);
    L.push(['glMatrixMode(GL_MODELVIEW);']);
    L.push(['glLoadIdentity();']);
    if (s.space === 'camera') {
      L.push(['// camera space: the lights are set before the camera, so they move with it (slide 47)']);
      lightLines();
    }
    L.push(['gluLookAt(', { param: 'eye', index: 0 }, ', ', { param: 'eye', index: 1 }, ', ', { param: 'eye', index: 2 }, ',  0, 0, 0,  0, 1, 0);']);
    if (s.space === 'world') {
      L.push(['// world space: the lights are set after the camera, so they stay with the scene (slide 47)']);
      lightLines();
    }
    const custom = values.preset === 'custom';
    L.push([custom ? '// material' : `// material: ${String(values.preset)} (McReynolds & Blythe, table 7); drag a number to make it custom`]);
    L.push(['glMaterialfv(GL_FRONT, GL_AMBIENT,  (GLfloat[])', ...vec('ka', 3, '1'), ');']);
    L.push(['glMaterialfv(GL_FRONT, GL_DIFFUSE,  (GLfloat[])', ...vec('kd', 3, '1'), ');']);
    L.push(['glMaterialfv(GL_FRONT, GL_SPECULAR, (GLfloat[])', ...vec('ks', 3, '1'), ');']);
    L.push(['glMaterialfv(GL_FRONT, GL_EMISSION, (GLfloat[])', ...vec('emission', 3, '1'), ');']);
    L.push(['glMaterialf(GL_FRONT, GL_SHININESS, ', { param: 'shininess' }, ');']);
    if (s.specular === 'phong') {
      // OpenGL 1.x's fixed pipeline only has Blinn-Phong's (n·h)^n: the calls above cannot give
      // the picture of model=phong. Say so, and show the GLSL line that computes it (the lab's
      // shaders/chunks/phong.glsl).
      L.push(['// model = phong: fixed-function OpenGL cannot do this. Its specular is always']);
      L.push(['// Blinn-Phong, (n·h)^n with h = normalize(l + v). Phong’s (r·v)^n needs a shader:']);
      L.push(['//   GLSL:  float spec = pow(max(dot(reflect(-l, n), v), 0.0), shininess);']);
    }
    L.push(['glutSolidSphere(1.0, 64, 32);']);
    return L;
  }

  update(s: LightsState, values: ParamValues, uniforms: ReadonlyArray<[string, UniformValue]>): void {
    const lines = this.lines(s, values);
    const shape = JSON.stringify(lines.map((l) => l.map((t) => (typeof t === 'string' ? t : `#${t.param}.${t.index ?? ''}`))));
    if (shape !== this.shape) {
      this.shape = shape;
      this.build(lines);
    }
    for (const n of this.numbers) {
      const v = values[n.param];
      const x = n.index === undefined ? (v as number) : (v as readonly number[])[n.index]!;
      n.el.textContent = codeNumber(x);
      n.el.setAttribute('aria-valuenow', String(x));
    }
    this.uniformsPre.textContent = uniforms.map(([k, v]) => `${k} = ${typeof v === 'number' || typeof v === 'boolean' ? String(v) : `(${Array.from(v as ArrayLike<number>, (x) => codeNumber(x)).join(', ')})`}`).join('\n');
  }

  private build(lines: Tok[][]): void {
    const focused = (document.activeElement as HTMLElement | null)?.dataset?.bind;
    this.pre.replaceChildren();
    this.numbers = [];
    for (const line of lines) {
      const row = h('span', { class: line.length === 1 && typeof line[0] === 'string' && line[0].startsWith('//') ? 'code-line comment' : 'code-line' });
      for (const t of line) {
        if (typeof t === 'string') row.append(t);
        else row.append(this.number(t.param, t.index));
      }
      this.pre.append(row, '\n');
    }
    if (focused) (this.pre.querySelector(`[data-bind="${focused}"]`) as HTMLElement | null)?.focus();
  }

  private number(param: string, index?: number): HTMLElement {
    const spec = this.spec(param);
    const bind = `${param}.${index ?? ''}`;
    const { min, max, step } = rangeOf(spec);
    const label = `${spec?.label ?? param}${index === undefined ? '' : ` ${'xyzrgb'[spec?.type === 'colour' ? index + 3 : index]}`}`;
    const el = h('span', { class: 'code-num', tabindex: 0, role: 'spinbutton', 'data-bind': bind, 'data-param': param, 'aria-label': label, 'aria-valuemin': min, 'aria-valuemax': max });
    this.numbers.push({ el, param, index });
    const current = (): number => {
      const v = this.values()[param];
      return index === undefined ? (v as number) : (v as readonly number[])[index]!;
    };
    const write = (x: number): void => {
      let y = Math.min(max, Math.max(min, x));
      if (spec?.type === 'integer') y = Math.round(y);
      y = Number(y.toFixed(4));
      if (index === undefined) this.set({ [param]: y });
      else {
        const arr = [...(this.values()[param] as readonly number[])];
        arr[index] = y;
        this.set({ [param]: arr });
      }
    };
    let drag: { x: number; start: number } | null = null;
    el.addEventListener('pointerdown', (e) => {
      drag = { x: e.clientX, start: current() };
      el.setPointerCapture(e.pointerId);
      el.focus();
      e.preventDefault();
    });
    el.addEventListener('pointermove', (e) => {
      if (!drag) return;
      const dx = e.clientX - drag.x;
      write(drag.start + dx * step * (e.shiftKey ? 0.1 : 1));
    });
    const end = (): void => {
      drag = null;
    };
    el.addEventListener('pointerup', end);
    el.addEventListener('pointercancel', end);
    el.addEventListener('keydown', (e) => {
      const k = e.shiftKey ? 0.1 : 1;
      if (e.key === 'ArrowUp' || e.key === 'ArrowRight') write(current() + step * 10 * k);
      else if (e.key === 'ArrowDown' || e.key === 'ArrowLeft') write(current() - step * 10 * k);
      else if (e.key === 'PageUp') write(current() + step * 100);
      else if (e.key === 'PageDown') write(current() - step * 100);
      else return;
      e.preventDefault();
    });
    return el;
  }
}

/** Range and drag step (per pixel) of a bound number. */
function rangeOf(p: ParamSpec | undefined): { min: number; max: number; step: number } {
  if (!p) return { min: -Infinity, max: Infinity, step: 0.01 };
  if (p.type === 'colour') return { min: 0, max: 1, step: 0.005 };
  if (p.type === 'number' || p.type === 'integer') {
    const q = p as NumberParam;
    return { min: q.min, max: q.max, step: (q.max - q.min) / 400 };
  }
  if (p.type === 'vector') {
    const q = p as VectorParam;
    return { min: q.min, max: q.max, step: (q.max - q.min) / 800 };
  }
  return { min: 0, max: 1, step: 0.01 };
}
