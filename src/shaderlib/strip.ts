/**
 * GLSL as it ships: comments and indentation removed, every line kept (blank where it held
 * only a comment), so a driver's line number still names the line of the file on disk. `vite build` applies this to
 * every file under shaders/ (scripts/glsl-closure.ts); the dev server and the tests read them as written.
 * GLSL has no string literals, so `//` and `/*` always begin a comment; no shader here
 * continues a line with a backslash, so no line's leading blanks are part of a token.
 */
export function stripGlslComments(src: string): string {
  return src
    .replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, ''))
    .replace(/\/\/[^\n]*/g, '')
    .replace(/^[ \t]+|[ \t]+$/gm, '');
}
