import { lightProduct } from '../../gl/light-products.ts';
import type { GpuMesh } from '../../gl/mesh.ts';
import { GpuMesh as Mesh } from '../../gl/mesh.ts';
import type { Program, ProgramCache } from '../../gl/program.ts';
import type { ViewScene } from '../../gl/view.ts';
import { icosphere } from '../../mesh/mesh.ts';
import { mul, scale } from '../../model/vec.ts';
import { surfaceDefines } from '../../shaderlib/features.ts';
import { lightDirView, type LambertState } from './model.ts';

/** Fraction of the view's half-size the sphere's radius fills. */
export const SPHERE_FILL = 0.9;
/** Icosphere subdivision level of the view: 20·4⁵ = 20 480 triangles. */
export const SPHERE_LEVEL = 5;

/**
 * A Lambertian sphere seen along −z with an orthographic camera, so that the centre pixel's
 * normal points at the eye and the light makes exactly θ with it. Per-pixel lighting of the
 * renormalised interpolated normal: diffuse only, one directional light, nothing else compiled.
 */
export class LambertScene implements ViewScene {
  private mesh: GpuMesh | null = null;
  private programs: ProgramCache | null = null;
  state: LambertState | null = null;
  gamma = false;

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
    this.mesh = new Mesh(gl, icosphere(SPHERE_LEVEL));
  }

  program(): Program {
    const s = this.state!;
    return this.programs!.get({
      name: 'surface',
      vertex: 'programs/surface.vert',
      fragment: 'programs/surface.frag',
      defines: surfaceDefines({
        diffuse: true,
        specular: 'none',
        shading: 'phong',
        ambient: false,
        lights: { directional: 1, point: 0, spot: 0 },
        attenuation: false,
        clampNdotL: s.clamp,
        precision: 'highp',
        gamma: this.gamma,
        projection: 'orthographic',
      }),
    });
  }

  render(gl: WebGL2RenderingContext, width: number, height: number): void {
    const s = this.state;
    if (!s || !this.mesh) return;
    const p = this.program();
    gl.clearColor(0.08, 0.08, 0.1, 1);
    gl.clearDepth(1);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    p.use();
    const aspect = width / height;
    const sx = aspect >= 1 ? SPHERE_FILL / aspect : SPHERE_FILL;
    const sy = aspect >= 1 ? SPHERE_FILL : SPHERE_FILL * aspect;
    // orthographic: x, y scaled to fill the view, z flipped into depth (nearer = smaller)
    p.set('u_projection', [sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, -0.5, 0, 0, 0, 0, 1]);
    p.set('u_modelView', [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    p.set('u_normalMatrix', [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    p.set('u_dirLightDirView[0]', lightDirView(s.theta));
    p.set('u_dirLightProduct[0].diffuse', lightProduct(scale(mul(s.light, [1, 1, 1]), s.intensity), scale(s.surface, s.kd)));
    this.mesh.draw();
  }

  dispose(): void {
    this.mesh?.dispose();
    this.mesh = null;
  }
}
