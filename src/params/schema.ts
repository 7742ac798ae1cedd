/**
 * The parameter schema of CONTRACT.md. A panel declares each parameter once; the schema drives
 * the controls, URL parsing and writing, embed attributes, defaults, the fuzzer and the README.
 */
export type Colour = readonly [number, number, number];
export type ParamValue = number | boolean | string | readonly number[];
export type ParamValues = Record<string, ParamValue>;

interface Common {
  name: string;
  /** the visible label of the control */
  label: string;
  /** one line for the README and the control's title */
  help?: string;
  /**
   * Whether the parameter has an effect in this state (default: always). A control whose
   * parameter has none is hidden, not shown disabled: the icosphere level on a UV sphere.
   */
  when?: (values: ParamValues) => boolean;
}

export interface NumberParam extends Common {
  type: 'number' | 'integer';
  unit?: string;
  min: number;
  max: number;
  default: number;
  /** 'log' sliders need logMin > 0: the smallest positive value on the slider (min may be 0) */
  scale?: 'linear' | 'log';
  logMin?: number;
  /**
   * The slider's upper end when it is below max (default: max). The number box and the address
   * still take min..max: a slider spread over a range the lesson uses (n = 1..1000, slide 66's
   * 1..100 over two thirds of its travel) while the stiff values stay one typed number away.
   */
  sliderMax?: number;
  /** slider resolution for linear sliders (default: range / 1000, 1 for integers) */
  step?: number;
}

export interface BooleanParam extends Common {
  type: 'boolean';
  default: boolean;
}

export interface EnumParam extends Common {
  type: 'enum';
  options: readonly string[];
  default: string;
}

export interface ColourParam extends Common {
  type: 'colour';
  default: Colour;
}

export interface VectorParam extends Common {
  type: 'vector';
  unit?: string;
  size: number;
  min: number;
  max: number;
  default: readonly number[];
}

/** A comma-separated list of parameter names (`controls=theta,kd`); checked against the panel by the shell. */
export interface NamesParam extends Common {
  type: 'names';
  default: string;
}

/**
 * Free text, percent-encoded in the address (a student's GLSL: `code=`). Capped at maxLength
 * characters; the panel that owns it edits it (it has no control of its own).
 */
export interface TextParam extends Common {
  type: 'text';
  default: string;
  maxLength: number;
}

export type ParamSpec = NumberParam | BooleanParam | EnumParam | ColourParam | VectorParam | NamesParam | TextParam;
/**
 * A panel's parameters. Declare it `[...] as const satisfies Schema`: the literal names, enum
 * options and vector sizes then give the panel typed values (ValuesOf).
 */
export type Schema = readonly ParamSpec[];

/** A vector's value: a tuple of its size where the schema says 2 or 3, else a list. */
export type VectorValue<N> = N extends 2 ? readonly [number, number] : N extends 3 ? readonly [number, number, number] : readonly number[];

/** The value type of one parameter: an enum's is the union of its options. */
export type ValueOf<P extends ParamSpec> = P extends { type: 'number' | 'integer' }
  ? number
  : P extends { type: 'boolean' }
    ? boolean
    : P extends { type: 'enum'; options: readonly (infer O extends string)[] }
      ? O
      : P extends { type: 'colour' }
        ? Colour
        : P extends { type: 'vector'; size: infer N }
          ? VectorValue<N>
          : string; // names, text

/**
 * The values of a schema, one typed property per parameter (a spec whose name is a union, as
 * the lights panel's per-light specs, gives each of those names). ValuesOf<Schema> is the
 * untyped record.
 */
export type ValuesOf<S extends Schema> = { readonly [P in S[number] as P['name']]: ValueOf<P> };

/** A parameter name of a schema. */
export type ParamName<S extends Schema> = S[number]['name'];

/** Parameters every panel has. */
export const COMMON_PARAMS = [
  { name: 'gamma', label: 'Display gamma correction (γ = 2.2)', type: 'boolean', default: false, help: 'off: values are written to the framebuffer as computed, as OpenGL does' },
  { name: 'embed', label: 'Embedded (no navigation)', type: 'boolean', default: false, help: 'the bare panel, for an iframe in a course page' },
  { name: 'theme', label: 'Theme', type: 'enum', options: ['default', 'projector'], default: 'default', help: 'projector: high contrast on a light background, thick lines, large readouts, for bright rooms' },
  { name: 'layout', label: 'Layout', type: 'enum', options: ['document', 'stage', 'compact'], default: 'document', help: 'stage: one projected screen, no scrolling, the picture largest (the default in lecture mode, with theme=projector and in full screen); compact: the picture and its key controls only, for course pages' },
  { name: 'controls', label: 'Controls shown', type: 'names', default: '', help: 'comma-separated parameter names: show only these controls, the others keep their values (empty: all)' },
] as const satisfies Schema;

/** A panel's schema followed by the common parameters (withCommon). */
export type WithCommon<S extends Schema> = readonly [...S, ...typeof COMMON_PARAMS];
export type CommonValues = ValuesOf<typeof COMMON_PARAMS>;
/**
 * What a panel's update and host.values() receive: its own parameters and the common ones.
 * PanelValues<Schema>, the shell's view of any panel, is the untyped record with typed common ones.
 */
export type PanelValues<S extends Schema> = ValuesOf<WithCommon<S>>;

/** Common parameters the shell offers in its toolbar, not among the panel's controls. */
export const SHELL_PARAMS: ReadonlySet<string> = new Set(['embed', 'theme', 'layout', 'controls']);

/** A panel's schema followed by the common parameters. */
export function withCommon<S extends Schema>(schema: S): WithCommon<S> {
  return [...schema, ...COMMON_PARAMS];
}

export function findParam(schema: Schema, name: string): ParamSpec | undefined {
  return schema.find((p) => p.name === name);
}

/** Human-readable range, e.g. "−180..180 °" or "phong | blinn". */
export function describeRange(p: ParamSpec): string {
  switch (p.type) {
    case 'number':
    case 'integer':
      return `${p.min}..${p.max}${p.unit ? ' ' + p.unit : ''}${p.scale === 'log' ? ' (log)' : ''}${p.sliderMax !== undefined ? `, slider to ${p.sliderMax}` : ''}`;
    case 'boolean':
      return '0 | 1';
    case 'enum':
      return p.options.join(' | ');
    case 'colour':
      return 'r,g,b in 0..1 or #rrggbb';
    case 'vector':
      return `${p.size} numbers in ${p.min}..${p.max}${p.unit ? ' ' + p.unit : ''}, comma-separated`;
    case 'names':
      return 'parameter names, comma-separated';
    case 'text':
      return `text, percent-encoded, at most ${p.maxLength} characters`;
  }
}

/** Sanity check of a schema (used by unit tests): defaults inside ranges, unique names. */
export function validateSchema(schema: Schema): string[] {
  const errors: string[] = [];
  const seen = new Set<string>();
  for (const p of schema) {
    if (seen.has(p.name)) errors.push(`duplicate parameter ${p.name}`);
    seen.add(p.name);
    if (!/^[a-z][a-z0-9_]*$/.test(p.name)) errors.push(`bad name ${p.name}`);
    if (p.type === 'number' || p.type === 'integer') {
      if (!(p.min <= p.default && p.default <= p.max)) errors.push(`${p.name}: default outside range`);
      if (p.scale === 'log' && !(p.logMin !== undefined && p.logMin > 0 && p.logMin < p.max)) errors.push(`${p.name}: log slider needs 0 < logMin < max`);
      if (p.sliderMax !== undefined && !(p.sliderMax > (p.scale === 'log' ? (p.logMin ?? p.min) : p.min) && p.sliderMax <= p.max)) errors.push(`${p.name}: sliderMax outside the range`);
      if (p.type === 'integer' && !Number.isInteger(p.default)) errors.push(`${p.name}: integer default`);
    }
    if (p.type === 'enum' && !p.options.includes(p.default)) errors.push(`${p.name}: default not an option`);
    if (p.type === 'vector' && p.default.length !== p.size) errors.push(`${p.name}: default has wrong size`);
  }
  return errors;
}
