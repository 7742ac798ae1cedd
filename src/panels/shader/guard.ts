/**
 * What the lab checks in a student's code before the GPU sees it, and where a compiler's error
 * lands in the student's own lines. Pure TS (unit-tested): no DOM, no GL.
 *
 * The rule, as the notice explains it: the GPU runs a fragment shader for every pixel and cannot
 * be interrupted, so a loop that never ends freezes the whole browser (or the GPU driver resets).
 * Hence no `while` or `do`, and `for` only in the form `for (int i = 0; i < N; i++)` with N a
 * number up to MAX_LOOP. GLSL has no recursion (the compiler rejects it), no pointers and no
 * memory to run out of, so that is all a loop needs. Preprocessor lines (`#define`, `#if`) are
 * refused too: a macro could hide a loop from this check, and none is needed in a function body.
 */
export const MAX_CODE = 4000;
export const MAX_LOOP = 64;

export interface Refusal {
  /** 1-based, in the student's code */
  line: number;
  column: number;
  message: string;
}

/** Blank out comments (keeping every character's line and column) so that a rule never matches inside one. */
export function stripComments(code: string): string {
  return code.replace(/\/\*[\s\S]*?(\*\/|$)|\/\/[^\n]*/g, (m) => m.replace(/[^\n]/g, ' '));
}

function position(code: string, index: number): { line: number; column: number } {
  const before = code.slice(0, index).split('\n');
  return { line: before.length, column: before[before.length - 1]!.length + 1 };
}

/**
 * Refuse code that could hang the GPU or escape shade()'s body. Returns null when the code may
 * be compiled. `banned`: identifiers a task forbids (reflect in the reflect task).
 */
export function refuse(code: string, banned: readonly { token: string; why: string }[] = []): Refusal | null {
  if (code.length > MAX_CODE) return { line: 1, column: 1, message: `Your code is ${code.length} characters long; the lab takes at most ${MAX_CODE}.` };
  const text = stripComments(code);
  const at = (index: number, message: string): Refusal => ({ ...position(code, index), message });
  const pre = /^[ \t]*#/m.exec(text);
  if (pre) return at(pre.index + pre[0].length - 1, 'Preprocessor lines (#define, #if, …) are not allowed in shade(): write plain GLSL statements.');
  const loop = /\b(while|do)\b/.exec(text);
  if (loop) return at(loop.index, `“${loop[1]}” loops are not allowed: a loop that never ends freezes the GPU and the whole page. Use for (int i = 0; i < N; i++) with N a number up to ${MAX_LOOP}.`);
  const forRe = /\bfor\b/g;
  for (let m = forRe.exec(text); m; m = forRe.exec(text)) {
    const head = /^for\s*\(\s*int\s+([A-Za-z_]\w*)\s*=\s*(\d+)\s*;\s*([A-Za-z_]\w*)\s*(<|<=)\s*(\d+)\s*;\s*(?:([A-Za-z_]\w*)\s*\+\+|\+\+\s*([A-Za-z_]\w*))\s*\)/.exec(text.slice(m.index));
    const ok = head && head[1] === head[3] && head[1] === (head[6] ?? head[7]) && Number(head[5]) - Number(head[2]) <= MAX_LOOP;
    if (!ok) return at(m.index, `This for loop is not allowed: only for (int i = 0; i < N; i++) with N a number up to ${MAX_LOOP} is, so that every loop ends (a loop that never ends freezes the GPU).`);
    // the counter must not be changed inside the loop, or the bound means nothing
    const name = head![1]!;
    const body = text.slice(m.index + head![0].length);
    const change = new RegExp(`\\b${name}\\s*([-+*/]?=(?!=)|\\+\\+|--)|(\\+\\+|--)\\s*${name}\\b`).exec(loopBody(body));
    if (change) return at(m.index + head![0].length + change.index, `The loop counter ${name} is changed inside its loop: the loop might then never end. Leave ${name} to the for (…) line.`);
  }
  for (const b of banned) {
    const m = new RegExp(`\\b${b.token}\\b`).exec(text);
    if (m) return at(m.index, `“${b.token}” is not allowed here: ${b.why}.`);
  }
  // a } that closes shade() early would let the code declare things outside it
  let depth = 0;
  for (let i = 0; i < text.length; i++) {
    if (text[i] === '{') depth++;
    else if (text[i] === '}' && --depth < 0) return at(i, 'This } closes shade() itself: write only the body of the function.');
  }
  return null;
}

/** The text of a loop's body: one statement, or a { … } block. */
function loopBody(rest: string): string {
  const t = rest.trimStart();
  const skip = rest.length - t.length;
  if (!t.startsWith('{')) return rest.slice(0, skip + (t.indexOf(';') + 1 || t.length));
  let depth = 0;
  for (let i = 0; i < t.length; i++) {
    if (t[i] === '{') depth++;
    else if (t[i] === '}' && --depth === 0) return rest.slice(0, skip + i + 1);
  }
  return rest;
}

/** The chunk the lab compiles: the student's body inside shade()'s signature. Line 1 is the signature. */
export function wrapBody(code: string): string {
  return `vec3 shade(vec3 n, vec3 l, vec3 v) {\n${code}\n}\n`;
}

/** The first line of the chunk that holds the student's code (wrapBody's signature is line 1). */
export const BODY_FIRST_LINE = 2;

/**
 * A compiler message at a line of the chunk (wrapBody's output) as a place in the student's
 * code: "line N" counting from the first line of the student's code, and a column where the
 * message quotes a token found on that line (ANGLE's messages give no column: 'foo' : …).
 */
export function studentPlace(code: string, chunkLine: number, detail: string): { line: number; column: number | null } {
  const lines = code.split('\n');
  // the closing } of the wrapper: an error there (a missing ; or }) belongs to the last line
  const line = Math.max(1, Math.min(lines.length, chunkLine - BODY_FIRST_LINE + 1));
  const quoted = /'([^']+)'/.exec(detail)?.[1];
  let column: number | null = null;
  if (quoted) {
    const i = lines[line - 1]!.indexOf(quoted);
    if (i >= 0) column = i + 1;
  }
  return { line, column };
}
