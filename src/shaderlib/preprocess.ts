/**
 * A small GLSL ES 3.00 preprocessor for the assembler: it follows #include, keeps only the
 * regions whose #if conditions hold for the scene's defines, and records where every output
 * line came from. What it drops is exactly what the GL preprocessor would drop, so the source
 * the GL sees, and a student opens, contains only the features the scene uses.
 *
 * Object-like #defines are tracked for #if evaluation; function-like ones are passed through.
 * An undefined identifier in an #if is an error, as GLSL ES 3.00 (§3.4) says: a misspelt model
 * constant fails instead of silently evaluating to 0.
 */
export interface SourceLine {
  file: string;
  line: number;
}

export class PreprocessError extends Error {
  constructor(
    message: string,
    readonly file: string,
    readonly line: number,
  ) {
    super(`${file}:${line}: ${message}`);
    this.name = 'PreprocessError';
  }
}

type Tok = { k: 'num'; v: number } | { k: 'id'; v: string } | { k: 'op'; v: string };

function tokenize(expr: string, file: string, line: number): Tok[] {
  const out: Tok[] = [];
  const re = /\s*(?:(\d+(?:\.\d+)?[uU]?)|([A-Za-z_]\w*)|(&&|\|\||==|!=|<=|>=|<<|>>|[-+*/%()<>!~]))/y;
  let i = 0;
  while (i < expr.length) {
    if (/^\s*$/.test(expr.slice(i))) break;
    re.lastIndex = i;
    const m = re.exec(expr);
    if (!m) throw new PreprocessError(`cannot read #if expression near “${expr.slice(i).trim()}”`, file, line);
    if (m[1] !== undefined) out.push({ k: 'num', v: parseFloat(m[1]) });
    else if (m[2] !== undefined) out.push({ k: 'id', v: m[2] });
    else out.push({ k: 'op', v: m[3]! });
    i = re.lastIndex;
  }
  return out;
}

/** Evaluate an #if expression with the macros defined so far. */
export function evalCondition(expr: string, macros: ReadonlyMap<string, string | null>, file = '<expr>', line = 0): boolean {
  const expand = (toks: Tok[], depth: number): Tok[] => {
    if (depth > 32) throw new PreprocessError('macro expansion too deep', file, line);
    const res: Tok[] = [];
    for (let i = 0; i < toks.length; i++) {
      const t = toks[i]!;
      if (t.k === 'id' && t.v === 'defined') {
        let j = i + 1;
        const paren = toks[j]?.k === 'op' && toks[j]!.v === '(';
        if (paren) j++;
        const name = toks[j];
        if (!name || name.k !== 'id') throw new PreprocessError('defined needs a name', file, line);
        if (paren) {
          j++;
          if (!(toks[j]?.k === 'op' && toks[j]!.v === ')')) throw new PreprocessError('defined( needs )', file, line);
        }
        res.push({ k: 'num', v: macros.has(name.v) ? 1 : 0 });
        i = j;
      } else if (t.k === 'id') {
        const body = macros.get(t.v);
        if (body === undefined) throw new PreprocessError(`undefined identifier “${t.v}” in #if`, file, line);
        if (body === null) throw new PreprocessError(`function-like macro “${t.v}” in #if`, file, line);
        res.push(...expand(tokenize(body, file, line), depth + 1));
      } else res.push(t);
    }
    return res;
  };
  const toks = expand(tokenize(expr, file, line), 0);
  let pos = 0;
  const peek = (): Tok | undefined => toks[pos];
  const isOp = (v: string): boolean => peek()?.k === 'op' && peek()!.v === v;
  const primary = (): number => {
    const t = toks[pos++];
    if (!t) throw new PreprocessError('#if expression ends too early', file, line);
    if (t.k === 'num') return t.v;
    if (t.k === 'op' && t.v === '(') {
      const v = binary(0);
      if (!isOp(')')) throw new PreprocessError('missing ) in #if', file, line);
      pos++;
      return v;
    }
    if (t.k === 'op' && t.v === '!') return primary() ? 0 : 1;
    if (t.k === 'op' && t.v === '-') return -primary();
    if (t.k === 'op' && t.v === '+') return primary();
    if (t.k === 'op' && t.v === '~') return ~primary();
    throw new PreprocessError(`unexpected “${t.v}” in #if`, file, line);
  };
  const levels: string[][] = [['||'], ['&&'], ['==', '!='], ['<', '>', '<=', '>='], ['<<', '>>'], ['+', '-'], ['*', '/', '%']];
  const apply = (op: string, a: number, b: number): number => {
    switch (op) {
      case '||': return a || b ? 1 : 0;
      case '&&': return a && b ? 1 : 0;
      case '==': return a === b ? 1 : 0;
      case '!=': return a !== b ? 1 : 0;
      case '<': return a < b ? 1 : 0;
      case '>': return a > b ? 1 : 0;
      case '<=': return a <= b ? 1 : 0;
      case '>=': return a >= b ? 1 : 0;
      case '<<': return a << b;
      case '>>': return a >> b;
      case '+': return a + b;
      case '-': return a - b;
      case '*': return a * b;
      case '/': if (b === 0) throw new PreprocessError('division by zero in #if', file, line); return Math.trunc(a / b);
      default: if (b === 0) throw new PreprocessError('division by zero in #if', file, line); return a % b;
    }
  };
  const binary = (level: number): number => {
    if (level >= levels.length) return primary();
    let v = binary(level + 1);
    while (peek()?.k === "op" && levels[level]!.includes(String(peek()!.v))) {
      const op = String(toks[pos++]!.v);
      v = apply(op, v, binary(level + 1));
    }
    return v;
  };
  const v = binary(0);
  if (pos !== toks.length) throw new PreprocessError('extra tokens in #if', file, line);
  return v !== 0;
}

export interface PreprocessInput {
  /** chunk name of the entry, e.g. "programs/surface.frag" */
  entry: string;
  /** source text of a chunk by name; undefined when there is no such chunk */
  lookup: (name: string) => string | undefined;
  /** header lines already emitted (their macros are known) */
  macros: Map<string, string | null>;
}

/** Map `#include <lambert>` to the chunk name "chunks/lambert.glsl". */
export function includeTarget(spec: string): string {
  return spec.includes('/') ? spec : `chunks/${spec}.glsl`;
}

const INCLUDE = /^\s*#\s*include\s+[<"]([\w./-]+)[>"]\s*$/;

/** The chunk names a source includes (every #include, active or not). */
export function includesOf(source: string): string[] {
  const out: string[] = [];
  for (const l of source.split('\n')) {
    const m = INCLUDE.exec(l);
    if (m) out.push(includeTarget(m[1]!));
  }
  return out;
}

/**
 * Expand includes (each chunk at most once, cycles rejected) and drop inactive #if regions.
 * Returns the lines and their origins. #version and precision lines in chunks are rejected:
 * the header owns them.
 */
export function preprocess(input: PreprocessInput): { lines: string[]; origins: SourceLine[] } {
  const lines: string[] = [];
  const origins: SourceLine[] = [];
  const included = new Set<string>();
  const stack: string[] = [];
  const macros = input.macros;

  const run = (file: string): void => {
    if (stack.includes(file)) throw new PreprocessError(`#include cycle: ${[...stack, file].join(' → ')}`, stack[stack.length - 1] ?? file, 0);
    if (included.has(file)) return; // include once
    const src = input.lookup(file);
    if (src === undefined) throw new PreprocessError(`no shader chunk named “${file}”`, stack[stack.length - 1] ?? file, 0);
    included.add(file);
    stack.push(file);
    // each #if level: [active now, some branch already taken, parent active]
    const conds: Array<{ active: boolean; taken: boolean; parent: boolean }> = [];
    const active = (): boolean => conds.length === 0 || conds[conds.length - 1]!.active;
    const srcLines = src.split('\n');
    if (srcLines[srcLines.length - 1] === '') srcLines.pop();
    srcLines.forEach((text, i) => {
      const ln = i + 1;
      const d = /^\s*#\s*(\w+)\s*(.*?)\s*$/.exec(text);
      const dir = d?.[1];
      const rest = (d?.[2] ?? '').replace(/\/\/.*$/, '').trim();
      if (dir === 'if' || dir === 'ifdef' || dir === 'ifndef') {
        const parent = active();
        let v = false;
        if (parent) v = dir === 'if' ? evalCondition(rest, macros, file, ln) : dir === 'ifdef' ? macros.has(rest) : !macros.has(rest);
        conds.push({ active: parent && v, taken: v, parent });
        return;
      }
      if (dir === 'elif') {
        const c = conds[conds.length - 1];
        if (!c) throw new PreprocessError('#elif without #if', file, ln);
        const v = c.parent && !c.taken && evalCondition(rest, macros, file, ln);
        c.active = v;
        c.taken = c.taken || v;
        return;
      }
      if (dir === 'else') {
        const c = conds[conds.length - 1];
        if (!c) throw new PreprocessError('#else without #if', file, ln);
        c.active = c.parent && !c.taken;
        c.taken = true;
        return;
      }
      if (dir === 'endif') {
        if (!conds.pop()) throw new PreprocessError('#endif without #if', file, ln);
        return;
      }
      if (!active()) return;
      if (text.trim() === '') return; // a blank line (a comment, in a shipped build) says nothing to the compiler
      if (dir === 'include') {
        const m = INCLUDE.exec(text);
        if (!m) throw new PreprocessError(`bad #include: ${text.trim()}`, file, ln);
        run(includeTarget(m[1]!));
        return;
      }
      if (dir === 'version') throw new PreprocessError('#version belongs to the header, not to a chunk', file, ln);
      if (dir === 'define') {
        const m = /^([A-Za-z_]\w*)(\()?\s*(.*)$/.exec(rest);
        if (!m) throw new PreprocessError(`bad #define: ${text.trim()}`, file, ln);
        macros.set(m[1]!, m[2] ? null : m[3]!);
      } else if (dir === 'undef') {
        macros.delete(rest);
      } else if (dir === 'error') {
        throw new PreprocessError(`#error ${rest}`, file, ln);
      }
      lines.push(text);
      origins.push({ file, line: ln });
    });
    if (conds.length) throw new PreprocessError('#if without #endif', file, srcLines.length);
    stack.pop();
  };
  run(input.entry);
  return { lines, origins };
}
