import { preprocess, PreprocessError, type SourceLine } from './preprocess.ts';

export type DefineValue = number | boolean | string;
export type Defines = Readonly<Record<string, DefineValue>>;

export interface StageSource {
  /** the complete GLSL ES 3.00 source handed to the GL */
  source: string;
  /** origin of every line of `source` (index 0 is line 1) */
  origins: SourceLine[];
}

export interface AssembleOptions {
  /** program name, emitted as SHADER_NAME and used in error messages */
  name: string;
  /** chunk name of the entry point, e.g. "programs/surface.frag" */
  entry: string;
  defines: Defines;
  lookup: (chunk: string) => string | undefined;
}

/** Defines as `#define NAME value` lines, sorted by name: one order for every cache key. */
export function defineLines(defines: Defines): string[] {
  return Object.keys(defines)
    .sort()
    .map((k) => {
      const v = defines[k]!;
      if (!/^[A-Z_][A-Z0-9_]*$/.test(k)) throw new Error(`define names are upper case: ${k}`);
      return `#define ${k} ${typeof v === 'boolean' ? (v ? 1 : 0) : v}`;
    });
}

/** The cache key of a program: its name plus the sorted defines. */
export function programKey(name: string, defines: Defines): string {
  return [name, ...defineLines(defines).map((l) => l.slice(8))].join('|');
}

/**
 * Assemble one stage. The header order is fixed: `#version 300 es` as the very first bytes,
 * the body's active `#extension` lines (ESSL 3.00 requires them before any token), the precision statements, SHADER_NAME, the sorted defines, then the body with its includes
 * expanded and inactive #if regions removed.
 */
export function assembleStage(o: AssembleOptions): StageSource {
  const header = ['#version 300 es', 'precision highp float;', 'precision highp int;', `#define SHADER_NAME ${o.name.replace(/[^\w]/g, '_')}`, ...defineLines(o.defines)];
  const macros = new Map<string, string | null>();
  for (const l of header.slice(3)) {
    const m = /^#define (\w+) ?(.*)$/.exec(l)!;
    macros.set(m[1]!, m[2]!);
  }
  const headerOrigins: SourceLine[] = header.map((_, i) => ({ file: '<header>', line: i + 1 }));
  try {
    const body = preprocess({ entry: o.entry, lookup: o.lookup, macros });
    // ESSL 3.00 wants #extension before any other token (precision included): hoist active ones
    const ext: number[] = [];
    body.lines.forEach((l, i) => {
      if (/^\s*#\s*extension\b/.test(l)) ext.push(i);
    });
    const rest = body.lines.map((_, i) => i).filter((i) => !ext.includes(i));
    const lines = [header[0]!, ...ext.map((i) => body.lines[i]!), ...header.slice(1), ...rest.map((i) => body.lines[i]!)];
    const origins = [headerOrigins[0]!, ...ext.map((i) => body.origins[i]!), ...headerOrigins.slice(1), ...rest.map((i) => body.origins[i]!)];
    return { source: lines.join('\n') + '\n', origins };
  } catch (e) {
    if (e instanceof PreprocessError) {
      const src = o.lookup(e.file);
      throw new ShaderCompileError(o.name, e.message, e.file, e.line, src ? excerpt(src.split('\n'), e.line) : '');
    }
    throw e;
  }
}

/** A few lines around `line` (1-based) with a marker on it. */
export function excerpt(lines: readonly string[], line: number, around = 2): string {
  const out: string[] = [];
  for (let i = Math.max(1, line - around); i <= Math.min(lines.length, line + around); i++) {
    out.push(`${i === line ? '>' : ' '} ${String(i).padStart(4)} | ${lines[i - 1]}`);
  }
  return out.join('\n');
}

/**
 * A shader that failed to preprocess, compile or link, located in the chunk file the line came
 * from (regl's habit: never a black canvas with a console warning).
 */
export class ShaderCompileError extends Error {
  constructor(
    readonly program: string,
    readonly detail: string,
    readonly file: string,
    readonly line: number,
    readonly excerptText: string,
  ) {
    super(`Shader “${program}” failed: ${file}:${line}: ${detail}${excerptText ? '\n' + excerptText : ''}`);
    this.name = 'ShaderCompileError';
  }
}

/**
 * Turn a driver's info log ("ERROR: 0:42: 'foo' : undeclared identifier") into a
 * ShaderCompileError at the chunk file and line that line 42 came from.
 */
export function compileErrorFromLog(program: string, log: string, stage: StageSource, lookup: (chunk: string) => string | undefined): ShaderCompileError {
  const m = /ERROR:\s*\d+:(\d+):\s*(.*)/.exec(log);
  if (!m) return new ShaderCompileError(program, log.trim() || 'unknown error', '<unknown>', 0, '');
  const outLine = parseInt(m[1]!, 10);
  const origin = stage.origins[outLine - 1] ?? { file: '<unknown>', line: outLine };
  const src = origin.file === '<header>' ? stage.source : lookup(origin.file);
  const lines = src ? src.split('\n') : [];
  return new ShaderCompileError(program, m[2]!.trim(), origin.file, origin.line, lines.length ? excerpt(lines, origin.line) : '');
}
