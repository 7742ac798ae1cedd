import type { Program } from '../gl/program.ts';
import { VertexArray } from '../gl/vertex-array.ts';
import SOURCES from 'virtual:glsl/programs/surface.vert,programs/surface.frag,programs/exact-sphere.vert,programs/exact-sphere.frag';

/**
 * The lit-surface program (programs/surface.*), the exact sphere (programs/exact-sphere.*) and
 * every chunk they include, imported with the code of the panels that draw them (lambert,
 * phong, lights, mach, normals, npr, accuracy): one shared module, so
 * the text is downloaded once and never in a second round of requests after the panel's code.
 * A binding of this module, not a re-export (`export { default as … } from`): re-exported, the
 * panels would import the record past this module, and the rest of it (the exact sphere) became
 * a file of its own for #/accuracy (+103 B gzip, one more request).
 */
export const SURFACE_SHADERS = SOURCES;

/**
 * The orthographic lit sphere of #/lambert, #/phong and #/accuracy's reference, drawn exactly:
 * one triangle covers the view and each pixel casts its ray at the true unit sphere
 * (programs/exact-sphere.frag), so every pixel is lit with the exact normal at its centre.
 *
 * The tessellated sphere it replaces (20,480 triangles) cost SwiftShader most of each frame,
 * and its interpolated normals were one more approximation between the pixels and the formula.
 * Input to frame on #/phong's first slider went from a median 79 to 62 ms at 1280×720
 * (`npm run build && node tests/tools/input-latency.mjs --changes 30 --only phong`).
 *
 * A scene asks its ProgramCache for programs/exact-sphere.{vert,frag} with the surface
 * program's defines (the lighting is the same shadeSurface()); they ship in SURFACE_SHADERS
 * above. This module is already in the chunk of every lit-surface panel: in a module of its own
 * the sphere became one more file for #/accuracy (353 B gzip, over its JS budget).
 */

/** Fraction of the view's half-size (the shorter side) that the sphere's radius fills. */
export const SPHERE_FILL = 0.9;

/** Background of the lit-sphere views. */
export const SPHERE_CLEAR: readonly [number, number, number] = [0.08, 0.08, 0.1];

/** The projection's x and y scales: the sphere round on any aspect, magnified m times. */
export function sphereScale(width: number, height: number, magnify = 1): [number, number] {
  const aspect = width / height;
  const m = Math.max(1, magnify);
  return aspect >= 1 ? [(SPHERE_FILL / aspect) * m, SPHERE_FILL * m] : [SPHERE_FILL * m, SPHERE_FILL * aspect * m];
}

/** The view-filling triangle of the exact sphere (no vertex buffer: gl_VertexID makes it). */
export class ExactSphere {
  private triangle: VertexArray | null;

  constructor(gl: WebGL2RenderingContext) {
    this.triangle = new VertexArray(gl, gl.TRIANGLES, [], 3);
  }

  /**
   * Draw with `p` in use and its lighting uniforms set: the unit sphere at the view's centre,
   * magnified m times about the view-space point `centre` (which lands on the view's centre).
   */
  draw(p: Program, width: number, height: number, o: { magnify?: number; centre?: readonly [number, number] } = {}): void {
    const [sx, sy] = sphereScale(width, height, o.magnify);
    p.set('u_viewport', [width, height]);
    p.set('u_ndcToView', [1 / sx, 1 / sy]);
    p.set('u_viewCentre', o.centre ?? [0, 0]);
    this.triangle?.draw();
  }

  dispose(): void {
    this.triangle?.dispose();
    this.triangle = null;
  }
}
