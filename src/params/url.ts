import { findParam, type Colour, type ParamSpec, type ParamValue, type ParamValues, type Schema, type ValuesOf } from './schema.ts';

/**
 * A value that could not be used as given. The shell shows it in the role="alert" notice area;
 * `message` names the parameter, what was given and what was used instead.
 */
export interface Notice {
  param: string;
  given: string;
  used: string;
  message: string;
}

export interface ParseResult<V = ParamValues> {
  values: V;
  notices: Notice[];
}

/** Longest value text quoted back in a notice (the rest is elided). */
const QUOTE_MAX = 40;

function quote(s: string): string {
  const t = s.length > QUOTE_MAX ? s.slice(0, QUOTE_MAX) + '…' : s;
  return `“${t}”`;
}

/**
 * Parse a plain decimal or exponent-notation number ("30", "-1.5", "1e4"). Anything else,
 * including "Infinity", "NaN", "0x10" and the empty string, is not a number here.
 * Overflowing literals ("1e999") parse to ±Infinity so that they clamp to the range end.
 */
export function parseNumber(s: string): number | undefined {
  const t = s.trim();
  if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) return undefined;
  return Number(t);
}

/**
 * Format a value for a URL or an attribute: the shortest text that reads back the same. A
 * colour or vector is its numbers, comma-separated: String of an array joins them with ','.
 */
export function formatValue(p: ParamSpec, v: ParamValue): string {
  return p.type === 'boolean' ? (v ? '1' : '0') : String(v);
}

function clampNum(p: { min: number; max: number }, x: number): number {
  return Math.min(p.max, Math.max(p.min, x));
}

/**
 * Coerce one raw text to a valid value of p. Returns the value and, when the text could not be
 * used as given, a notice.
 */
export function coerce(p: ParamSpec, raw: string): { value: ParamValue; notice?: Notice } {
  const fail = (value: ParamValue, why: string): { value: ParamValue; notice: Notice } => {
    const used = formatValue(p, value);
    return { value, notice: { param: p.name, given: raw, used, message: `${p.name} = ${quote(raw)} ${why}; using ${used} instead.` } };
  };
  switch (p.type) {
    case 'number':
    case 'integer': {
      const x = parseNumber(raw);
      if (x === undefined || Number.isNaN(x)) return fail(p.default, 'is not a number');
      let y = clampNum(p, x);
      if (p.type === 'integer') y = clampNum(p, Math.round(y));
      if (y !== x) {
        const why = x < p.min || x > p.max ? `is outside ${p.min}..${p.max}` : 'is not a whole number';
        return fail(y, why);
      }
      return { value: y };
    }
    case 'boolean': {
      const t = raw.trim().toLowerCase();
      if (t === '1' || t === 'true') return { value: true };
      if (t === '0' || t === 'false') return { value: false };
      return fail(p.default, 'is not 0 or 1');
    }
    case 'enum': {
      const t = raw.trim();
      if (p.options.includes(t)) return { value: t };
      const ci = p.options.find((o) => o.toLowerCase() === t.toLowerCase());
      if (ci !== undefined) return { value: ci };
      return fail(p.default, `is not one of ${p.options.join(', ')}`);
    }
    case 'colour': {
      const c = parseColour(raw);
      if (!c) return fail(p.default, 'is not a colour (r,g,b in 0..1 or #rrggbb)');
      const clamped = c.map((x) => Math.min(1, Math.max(0, x))) as unknown as Colour;
      if (clamped.some((x, i) => x !== c[i])) return fail(clamped, 'has channels outside 0..1');
      return { value: clamped };
    }
    case 'vector': {
      const parts = raw.split(',').map(parseNumber);
      if (parts.length !== p.size || parts.some((x) => x === undefined || Number.isNaN(x))) {
        return fail(p.default, `is not ${p.size} comma-separated numbers`);
      }
      const xs = parts as number[];
      const clamped = xs.map((x) => clampNum(p, x));
      if (clamped.some((x, i) => x !== xs[i])) return fail(clamped, `has components outside ${p.min}..${p.max}`);
      return { value: clamped };
    }
    case 'names': {
      // names only; whether each is a control of the panel is the shell's check (it knows the panel)
      const names = raw.split(',').map((t) => t.trim()).filter((t) => t !== '');
      if (names.some((t) => !/^[a-z][a-z0-9_]*$/.test(t))) return fail(p.default, 'is not a comma-separated list of parameter names');
      return { value: names.join(',') };
    }
    case 'text': {
      // any text is usable; only its length is capped (the address is no place for a novel)
      if (raw.length > p.maxLength) {
        const message = `${p.name} is ${raw.length} characters long, more than ${p.maxLength}; using its first ${p.maxLength}.`;
        return { value: raw.slice(0, p.maxLength), notice: { param: p.name, given: quote(raw), used: `first ${p.maxLength} characters`, message } };
      }
      return { value: raw };
    }
  }
}

/** "r,g,b" with channels in 0..1, or "#rrggbb". */
export function parseColour(raw: string): number[] | undefined {
  const t = raw.trim();
  const hex = /^#?([0-9a-fA-F]{6})$/.exec(t);
  if (hex) {
    const n = parseInt(hex[1]!, 16);
    return [((n >> 16) & 255) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255];
  }
  const parts = t.split(',').map(parseNumber);
  if (parts.length === 3 && parts.every((x) => x !== undefined && Number.isFinite(x))) return parts as number[];
  return undefined;
}

/** #rrggbb of a colour in 0..1 (for <input type="color">). */
export function colourToHex(c: readonly number[]): string {
  return '#' + c.map((x) => Math.round(Math.min(1, Math.max(0, x)) * 255).toString(16).padStart(2, '0')).join('');
}

/** Split "a=1&b=2" into decoded pairs; malformed percent-escapes are kept literally. */
export function splitQuery(query: string): Array<[string, string | undefined]> {
  const q = query.startsWith('?') ? query.slice(1) : query;
  const out: Array<[string, string | undefined]> = [];
  for (const part of q.split('&')) {
    if (part === '') continue;
    const eq = part.indexOf('=');
    const k = eq < 0 ? part : part.slice(0, eq);
    const v = eq < 0 ? undefined : part.slice(eq + 1);
    out.push([safeDecode(k), v === undefined ? undefined : safeDecode(v)]);
  }
  return out;
}

function safeDecode(s: string): string {
  try {
    return decodeURIComponent(s.replace(/\+/g, ' '));
  } catch {
    return s;
  }
}

/**
 * Parse a query string against a schema: start from the defaults, apply each known parameter
 * (the last occurrence wins), and report everything that could not be used. Never throws.
 */
export function parseQuery<S extends Schema>(query: string, schema: S): ParseResult<ValuesOf<S>> {
  const values: ParamValues = Object.fromEntries(schema.map((p) => [p.name, p.default]));
  const notices: Notice[] = [];
  for (const [k, v] of splitQuery(query)) {
    const p = findParam(schema, k);
    if (!p) {
      notices.push({ param: k, given: v ?? '', used: '(ignored)', message: `Unknown parameter ${quote(k)}; it was ignored.` });
      continue;
    }
    if (v === undefined) {
      notices.push({ param: k, given: '', used: formatValue(p, values[k]!), message: `${k} has no value (expected ${k}=…); using ${formatValue(p, values[k]!)}.` });
      continue;
    }
    const r = coerce(p, v);
    values[k] = r.value;
    if (r.notice) notices.push(r.notice);
  }
  // The one conversion from untyped to typed values, and a sound one: every name of the schema
  // is present (its default), and every other value is coerce(p, …), which returns
  // a valid value of p's type (an enum's option, a vector of p.size numbers, ...). TypeScript
  // cannot follow the switch in coerce from a spec to its value type, so it is said here once.
  return { values: values as ValuesOf<S>, notices };
}

/** Every parameter at its default. */
export function defaults<S extends Schema>(schema: S): ValuesOf<S> {
  return parseQuery('', schema).values;
}

/**
 * Serialise the values that differ from the defaults, in schema order. `values` has every name
 * of the schema (as parseQuery gives them, and the shell only ever holds those).
 */
export function serializeQuery(values: ParamValues, schema: Schema): string {
  const parts: string[] = [];
  for (const p of schema) {
    const v = values[p.name]!;
    if (sameValue(v, p.default)) continue;
    parts.push(`${p.name}=${encodeURIComponent(formatValue(p, v)).replace(/%2C/g, ',')}`);
  }
  return parts.join('&');
}

export function sameValue(a: ParamValue, b: ParamValue): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => x === b[i]);
  return a === b;
}

/** A route: `#/<panel>?<query>`. The empty hash and `#/` are the home page (panel ''). */
export interface Route {
  panel: string;
  query: string;
}

export function parseRoute(hash: string): Route {
  let h = hash.startsWith('#') ? hash.slice(1) : hash;
  if (h.startsWith('/')) h = h.slice(1);
  const q = h.indexOf('?');
  const panel = safeDecode(q < 0 ? h : h.slice(0, q)).replace(/\/+$/, '');
  return { panel, query: q < 0 ? '' : h.slice(q + 1) };
}

export function formatRoute(panel: string, query: string): string {
  return `#/${panel}${query ? '?' + query : ''}`;
}
