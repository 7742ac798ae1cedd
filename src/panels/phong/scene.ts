import { lightProduct } from '../../gl/light-products.ts';
import { GpuMesh } from '../../gl/mesh.ts';
import type { Program, ProgramCache } from '../../gl/program.ts';
import type { ViewScene } from '../../gl/view.ts';
import { icosphere } from '../../mesh/mesh.ts';
import { surfaceDefines } from '../../shaderlib/features.ts';
import { lightDirView, normalizationOf, useRobust, viewCentre, type PhongState } from './model.ts';

/** Fraction of the view's half-size the sphere's radius fills. */
export const SPHERE_FILL = 0.9;
/** Icosphere subdivision level: 20·4⁵ = 20 480 triangles. */
export const SPHERE_LEVEL = 5;
/** Background grey of the view. */
export const CLEAR: readonly [number, number, number] = [0.08, 0.08, 0.1];

/**
 * A shiny sphere seen along −z by an orthographic camera (v = +z everywhere), lit by one white
 * directional light 2θ + φ from the view axis on the left (model.ts: the diagram's θ and φ at
 * the point whose normal is θ + φ from the view axis), per-pixel lighting. The model, the precision and the
 * lobe's form select the program's defines: nothing is branched on at run time.
 */
export class PhongScene implements ViewScene {
  private mesh: GpuMesh | null = null;
  private programs: ProgramCache | null = null;
  state: PhongState | null = null;
  gamma = false;

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
    this.mesh = new GpuMesh(gl, icosphere(SPHERE_LEVEL));
  }

  program(): Program {
    const s = this.state!;
    return this.programs!.get({
      name: 'surface',
      vertex: 'programs/surface.vert',
      fragment: 'programs/surface.frag',
      defines: surfaceDefines({
        diffuse: true,
        specular: s.model,
        shading: 'phong',
        ambient: true,
        lights: { directional: 1, point: 0, spot: 0 },
        attenuation: false,
        clampNdotL: true,
        precision: s.precision,
        gamma: this.gamma,
        projection: 'orthographic',
        normalizedLobe: s.normalized,
        robustLobe: useRobust(s),
      }),
    });
  }

  render(gl: WebGL2RenderingContext, width: number, height: number): void {
    const s = this.state;
    if (!s || !this.mesh) return;
    const p = this.program();
    gl.clearColor(CLEAR[0], CLEAR[1], CLEAR[2], 1);
    gl.clearDepth(1);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    p.use();
    const aspect = width / height;
    const m = Math.max(1, s.magnify);
    const sx = (aspect >= 1 ? SPHERE_FILL / aspect : SPHERE_FILL) * m;
    const sy = (aspect >= 1 ? SPHERE_FILL : SPHERE_FILL * aspect) * m;
    const [cx, cy] = viewCentre(s.theta, s.phi, m);
    // orthographic, magnified m times about (cx, cy): v stays +z for every pixel
    p.set('u_projection', [sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, -0.5, 0, -sx * cx, -sy * cy, 0, 1]);
    p.set('u_modelView', [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    p.set('u_normalMatrix', [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    p.set('u_shininess', s.n);
    p.set('u_lobeNormalization', normalizationOf(s.model, s.n));
    // one white light: ambient, diffuse and specular parts 1 (no separate global ambient)
    const white = [1, 1, 1];
    p.set('u_ambientProduct', [0, 0, 0]);
    p.set('u_dirLightDirView[0]', lightDirView(s.theta, s.phi));
    p.set('u_dirLightProduct[0].ambient', lightProduct(white, [s.ka, s.ka, s.ka]));
    p.set('u_dirLightProduct[0].diffuse', lightProduct(white, [s.kd, s.kd, s.kd]));
    p.set('u_dirLightProduct[0].specular', lightProduct(white, [s.ks, s.ks, s.ks]));
    this.mesh.draw();
  }

  dispose(): void {
    this.mesh?.dispose();
    this.mesh = null;
  }
}
