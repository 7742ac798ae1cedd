import { lightProduct } from '../../gl/light-products.ts';
import type { Program, ProgramCache } from '../../gl/program.ts';
import type { ViewScene } from '../../gl/view.ts';
import { ExactSphere, SPHERE_CLEAR, SPHERE_FILL } from '../surface-shaders.ts';
import { surfaceDefines } from '../../shaderlib/features.ts';
import { lightDirView, normalizationOf, useRobust, viewCentre, type PhongState } from './model.ts';

export { SPHERE_FILL };

/**
 * A shiny sphere seen along −z by an orthographic camera (v = +z everywhere), lit by one white
 * directional light 2θ + φ from the view axis on the left (model.ts: the diagram's θ and φ at
 * the point whose normal is θ + φ from the view axis), lit per pixel with the exact normal
 * (src/panels/surface-shaders.ts). The model, the precision and the
 * lobe's form select the program's defines: nothing is branched on at run time.
 */
export class PhongScene implements ViewScene {
  private sphere: ExactSphere | null = null;
  private programs: ProgramCache | null = null;
  state: PhongState | null = null;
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
    if (!s || !this.sphere) return;
    const p = this.program();
    gl.clearColor(SPHERE_CLEAR[0], SPHERE_CLEAR[1], SPHERE_CLEAR[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    p.use();
    p.set('u_shininess', s.n);
    p.set('u_lobeNormalization', normalizationOf(s.model, s.n));
    // one white light: ambient, diffuse and specular parts 1 (no separate global ambient)
    const white = [1, 1, 1];
    p.set('u_ambientProduct', [0, 0, 0]);
    p.set('u_dirLightDirView[0]', lightDirView(s.theta, s.phi));
    p.set('u_dirLightProduct[0].ambient', lightProduct(white, [s.ka, s.ka, s.ka]));
    p.set('u_dirLightProduct[0].diffuse', lightProduct(white, [s.kd, s.kd, s.kd]));
    p.set('u_dirLightProduct[0].specular', lightProduct(white, [s.ks, s.ks, s.ks]));
    // magnified m times about the diagram's point (viewCentre): v stays +z for every pixel
    this.sphere.draw(p, width, height, { magnify: s.magnify, centre: viewCentre(s.theta, s.phi, Math.max(1, s.magnify)) });
  }

  dispose(): void {
    this.sphere?.dispose();
    this.sphere = null;
  }
}
