import { lightProduct } from '../../gl/light-products.ts';
import type { Program, ProgramCache } from '../../gl/program.ts';
import type { ViewScene } from '../../gl/view.ts';
import { mul, scale } from '../../model/vec.ts';
import { surfaceDefines } from '../../shaderlib/features.ts';
import { ExactSphere, SPHERE_CLEAR, SPHERE_FILL } from '../surface-shaders.ts';
import { lightDirView, type LambertState } from './model.ts';

export { SPHERE_FILL };

/**
 * A Lambertian sphere seen along −z with an orthographic camera, so that the centre pixel's
 * normal points at the eye and the light makes exactly θ with it. Per-pixel lighting of the exact
 * normal (src/panels/surface-shaders.ts): diffuse only, one directional light, nothing else compiled.
 */
export class LambertScene implements ViewScene {
  private sphere: ExactSphere | null = null;
  private programs: ProgramCache | null = null;
  state: LambertState | null = null;
  gamma = false;

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
    this.sphere = new ExactSphere(gl);
  }

  program(): Program {
    const s = this.state!;
    return this.programs!.get({
      name: 'exact-sphere',
      vertex: 'programs/exact-sphere.vert',
      fragment: 'programs/exact-sphere.frag',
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
    if (!s || !this.sphere) return;
    const p = this.program();
    gl.clearColor(SPHERE_CLEAR[0], SPHERE_CLEAR[1], SPHERE_CLEAR[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    p.use();
    p.set('u_dirLightDirView[0]', lightDirView(s.theta));
    p.set('u_dirLightProduct[0].diffuse', lightProduct(scale(mul(s.light, [1, 1, 1]), s.intensity), scale(s.surface, s.kd)));
    this.sphere.draw(p, width, height);
  }

  dispose(): void {
    this.sphere?.dispose();
    this.sphere = null;
  }
}
