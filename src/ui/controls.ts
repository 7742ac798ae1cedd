import { colourToHex, formatValue, parseColour, parseNumber } from '../params/url.ts';
import { SHELL_PARAMS, type CommonValues, type NumberParam, type ParamSpec, type ParamValue, type ParamValues, type Schema } from '../params/schema.ts';
import { h, uid } from './dom.ts';

/**
 * Slider positions of a logarithmic slider: 0 is the parameter's min, 1..LOG_STEPS span
 * logMin..sliderMax (sliderMax defaults to max; a value above it pins the slider at its end).
 */
const LOG_STEPS = 1000;

/** The slider's upper end: `sliderMax` where the schema gives one, else the range's max. */
export function sliderTop(p: NumberParam): number {
  return Math.min(p.max, p.sliderMax ?? p.max);
}

export function logSliderToValue(p: NumberParam, pos: number): number {
  if (pos <= 0) return p.min;
  const lo = Math.max(p.logMin ?? p.min, Number.MIN_VALUE);
  const v = lo * Math.pow(sliderTop(p) / lo, (pos - 1) / (LOG_STEPS - 1));
  return Math.min(sliderTop(p), roundSig(v));
}

export function valueToLogSlider(p: NumberParam, v: number): number {
  const lo = Math.max(p.logMin ?? p.min, Number.MIN_VALUE);
  if (v < lo) return 0;
  return Math.min(LOG_STEPS, Math.round(1 + ((LOG_STEPS - 1) * Math.log(v / lo)) / Math.log(sliderTop(p) / lo)));
}

/** Three significant digits: slider values people can read and type back. */
function roundSig(v: number): number {
  return Number(v.toPrecision(3));
}

export interface ControlSet {
  element: HTMLElement;
  /** show these values without firing change events; rows follow `when` and `controls=` */
  show(values: ParamValues & CommonValues): void;
  /** the row of each parameter's control (label and inputs) */
  readonly rows: ReadonlyMap<string, HTMLElement>;
}

export interface ControlOptions {
  /** a control changed (the value is valid: the control coerces it) */
  onChange(name: string, value: ParamValue): void;
  /** text the user typed could not be used as given */
  onInvalid(name: string, given: string, used: ParamValue): void;
  /** the key group: the controls the lesson turns on, first and apart from the rest */
  key?: readonly string[];
}

/**
 * Native controls generated from a schema: a slider and an exact number box for numbers,
 * a checkbox for booleans, a select for enums, a colour well for colours, a text box for
 * vectors. Every input carries name="<param>" and a visible label.
 *
 * The key group comes first; the others follow under "More controls". A row whose parameter
 * has no effect in the current state (`when`) is hidden; with `controls=a,b` only those rows
 * show, in that order, as the key group (a teacher's trimmed panel).
 */
export function buildControls(schema: Schema, o: ControlOptions): ControlSet {
  const form = h('form', { class: 'controls', 'aria-label': 'Parameters' });
  form.addEventListener('submit', (e) => e.preventDefault());
  const keyBox = h('div', { class: 'control-group key-controls', role: 'group', 'aria-label': 'Key controls' });
  const moreRows = h('div', { class: 'control-group' });
  const more = h('details', { class: 'more-controls', open: true }, h('summary', { text: 'More controls' }), moreRows);
  form.append(keyBox, more);
  const updaters: Array<(v: ParamValues) => void> = [];
  const rows = new Map<string, HTMLElement>();
  const specs: ParamSpec[] = [];
  for (const p of schema) {
    if (SHELL_PARAMS.has(p.name)) continue;
    const row = h('div', { class: `control control-${p.type}`, 'data-param': p.name });
    const id = uid(`c-${p.name}`);
    const unit = 'unit' in p && p.unit ? ` (${p.unit})` : '';
    const label = h('label', { for: id, text: `${p.label}${unit}` });
    if (p.help) label.title = p.help;
    row.append(label);
    updaters.push(addInput(row, p, id, o));
    rows.set(p.name, row);
    specs.push(p);
  }
  let placed = '';
  const place = (key: readonly string[], trimmed: boolean): void => {
    const sig = `${trimmed}:${key.join(',')}`;
    if (sig === placed) return; // moving rows would drop the focus of the one being used
    placed = sig;
    keyBox.replaceChildren(...key.flatMap((n) => rows.get(n) ?? []));
    moreRows.replaceChildren(...specs.filter((p) => !key.includes(p.name)).map((p) => rows.get(p.name)!));
    more.hidden = trimmed || moreRows.childElementCount === 0;
    keyBox.hidden = keyBox.childElementCount === 0;
  };
  return {
    element: form,
    rows,
    show(values) {
      const trim = trimmedControls(values);
      place(trim ?? o.key ?? [], trim !== null);
      for (const p of specs) {
        const row = rows.get(p.name)!;
        const used = p.when ? p.when(values) : true;
        row.hidden = !used || (trim !== null && !trim.includes(p.name));
        row.toggleAttribute('data-unused', !used);
      }
      for (const u of updaters) u(values);
    },
  };
}

/** The names of `controls=a,b,c` (null when absent: every control shows). */
function trimmedControls(values: CommonValues): string[] | null {
  return values.controls ? values.controls.split(',') : null;
}

function addInput(row: HTMLElement, p: ParamSpec, id: string, o: ControlOptions): (v: ParamValues) => void {
  switch (p.type) {
    case 'number':
    case 'integer': {
      const log = p.scale === 'log';
      const step = p.step ?? (p.type === 'integer' ? 1 : (p.max - p.min) / 1000);
      const slider = h('input', { id, type: 'range', name: p.name, min: log ? 0 : p.min, max: log ? LOG_STEPS : sliderTop(p), step: log ? 1 : step });
      const box = h('input', { type: 'number', name: p.name, min: p.min, max: p.max, step: 'any', 'aria-label': `${p.label}, exact value`, class: 'exact' });
      slider.addEventListener('input', () => {
        const pos = Number(slider.value);
        let v = log ? logSliderToValue(p, pos) : pos;
        if (p.type === 'integer') v = Math.round(v);
        box.value = String(v);
        o.onChange(p.name, v);
      });
      box.addEventListener('change', () => {
        const x = parseNumber(box.value);
        if (x === undefined || Number.isNaN(x)) {
          o.onInvalid(p.name, box.value, p.default);
          return;
        }
        let v = Math.min(p.max, Math.max(p.min, x));
        if (p.type === 'integer') v = Math.round(v);
        if (v !== x) o.onInvalid(p.name, box.value, v);
        o.onChange(p.name, v);
      });
      row.append(slider, box);
      return (values) => {
        const v = values[p.name] as number;
        slider.value = String(log ? valueToLogSlider(p, v) : v);
        if (document.activeElement !== box) box.value = String(v);
      };
    }
    case 'boolean': {
      const cb = h('input', { id, type: 'checkbox', name: p.name });
      cb.addEventListener('change', () => o.onChange(p.name, cb.checked));
      row.prepend(cb);
      return (values) => {
        cb.checked = values[p.name] === true;
      };
    }
    case 'enum': {
      const sel = h('select', { id, name: p.name });
      for (const opt of p.options) sel.append(h('option', { value: opt, text: opt }));
      sel.addEventListener('change', () => o.onChange(p.name, sel.value));
      row.append(sel);
      return (values) => {
        sel.value = String(values[p.name]);
      };
    }
    case 'colour': {
      const well = h('input', { id, type: 'color', name: p.name });
      well.addEventListener('input', () => {
        const c = parseColour(well.value);
        if (c) o.onChange(p.name, c);
      });
      row.append(well);
      return (values) => {
        well.value = colourToHex(values[p.name] as number[]);
      };
    }
    case 'names':
    case 'text': // edited by its panel (the shader panel's code editor)
      return () => {}; // a shell parameter: never a control
    case 'vector': {
      const box = h('input', { id, type: 'text', name: p.name, inputmode: 'decimal', spellcheck: 'false' });
      box.addEventListener('change', () => {
        const parts = box.value.split(',').map(parseNumber);
        if (parts.length !== p.size || parts.some((x) => x === undefined || Number.isNaN(x))) {
          o.onInvalid(p.name, box.value, p.default);
          return;
        }
        const xs = (parts as number[]).map((x) => Math.min(p.max, Math.max(p.min, x)));
        o.onChange(p.name, xs);
      });
      row.append(box);
      return (values) => {
        if (document.activeElement !== box) box.value = formatValue(p, values[p.name]!);
      };
    }
  }
}
