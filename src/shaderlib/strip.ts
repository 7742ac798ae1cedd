/**
 * GLSL as it ships: comments removed, every line kept (blank where it held only a comment), so
 * a driver's line number still names the line of the file on disk. `vite build` applies this to
 * every file under shaders/ (scripts/glsl-closure.ts); the dev server and the tests read them as written.
 * GLSL has no string literals, so `//` and `/*` always begin a comment.
 */
export function stripGlslComments(src: string): string {
  return src
    .replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, ''))
    .replace(/\/\/[^\n]*/g, '')
    .replace(/[ \t]+$/gm, '');
}
