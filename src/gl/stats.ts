/**
 * Live GL object counts and draw calls, for tests and the leak check: every wrapper counts
 * itself here when it creates or deletes a GL object.
 */
export type GlKind = 'buffer' | 'vertexArray' | 'program' | 'shader' | 'texture' | 'framebuffer' | 'renderbuffer' | 'query';

export const glStats = {
  draws: 0,
  live: { buffer: 0, vertexArray: 0, program: 0, shader: 0, texture: 0, framebuffer: 0, renderbuffer: 0, query: 0 } as Record<GlKind, number>,
  compiles: 0,
};

export function track(kind: GlKind, delta: 1 | -1): void {
  glStats.live[kind] += delta;
}

export function countDraw(): void {
  glStats.draws++;
}
