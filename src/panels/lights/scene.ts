import { lightProduct } from '../../gl/light-products.ts';
import type { Program, ProgramCache, UniformValue } from '../../gl/program.ts';
import { VertexArray } from '../../gl/vertex-array.ts';
import type { ViewScene } from '../../gl/view.ts';
import { spotCosCutoff, spotExponentUsed } from '../../model/lights.ts';
import type { Light } from '../../model/lighting.ts';
import { surfaceDefines, type SurfaceFeatures } from '../../shaderlib/features.ts';
import { ambientSum, countLights, FOVY_DEG, modelLights, placeLights, transformPoint, usedTerms, type LightsState, type Mat4 } from './model.ts';

/** The features a state declares: the program is compiled for exactly these. */
export function featuresOf(s: LightsState, gamma: boolean, saturation: boolean): SurfaceFeatures {
  const u = usedTerms(s);
  return {
    diffuse: u.diffuse,
    specular: u.specular ? s.specular : 'none',
    shading: 'phong',
    ambient: u.ambient,
    lights: countLights(s),
    attenuation: u.attenuation,
    clampNdotL: true,
    precision: 'highp',
    gamma,
    projection: 'perspective',
    emission: u.emission,
    terms: s.terms,
    saturation,
  };
}

/**
 * The lit sphere seen by a camera (the main camera, or the outside observer), per-pixel
 * lighting in that camera's view space. It records the uniforms it sets, for the code listing.
 *
 * The sphere is drawn exactly (programs/sphere-perspective.frag): one triangle covers the view
 * (exact-sphere.vert) and each pixel casts the camera's ray at the true unit sphere, as the
 * probe's shadePixel() does. A program of its own, not a branch of the orthographic
 * exact-sphere.frag, which #/accuracy downloads too (the branch cost it 143 B gzip, over its JS
 * bound). It replaced an icosphere of level 5 (20,480 triangles) whose vertices and triangles
 * were most of SwiftShader's work in each of the two views: input to frame on the first slider
 * went from a median of 52 to 43 ms at 1280×720
 * (`npm run build && node tests/tools/input-latency.mjs --changes 30 --only lights`).
 */
export class LightsScene implements ViewScene {
  /** the view-covering triangle (no vertex buffer: gl_VertexID makes it) */
  private triangle: VertexArray | null = null;
  private programs: ProgramCache | null = null;
  state: LightsState | null = null;
  /** world → this camera's eye coordinates */
  view: Mat4 | null = null;
  fovy = FOVY_DEG;
  gamma = false;
  /** the saturation view applies to the main camera only */
  saturation = false;
  /** the program of the last frame and the uniforms it was given */
  program: Program | null = null;
  uniforms: Array<[string, UniformValue]> = [];

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
    this.triangle = new VertexArray(gl, gl.TRIANGLES, [], 3);
  }

  /**
   * Everything render() draws from but the size (ViewScene.stateKey): the whole state but the
   * probe (the probe's marks are the SVG overlay's), the camera and the switches.
   */
  stateKey(): string {
    return this.state && this.view ? JSON.stringify([{ ...this.state, probe: null }, Array.from(this.view), this.fovy, this.gamma, this.saturation]) : '';
  }

  render(gl: WebGL2RenderingContext, width: number, height: number): void {
    const s = this.state, view = this.view;
    if (!s || !view || !this.triangle || !this.programs) return;
    const p = this.programs.get({ name: 'sphere-perspective', vertex: 'programs/exact-sphere.vert', fragment: 'programs/sphere-perspective.frag', defines: surfaceDefines(featuresOf(s, this.gamma, this.saturation)) });
    this.program = p;
    this.uniforms = [];
    const set = (name: string, v: UniformValue): void => {
      if (!p.has(name)) return; // a feature the scene does not use has no uniform
      this.uniforms.push([name, v]);
      p.set(name, v);
    };
    gl.clearColor(0.08, 0.08, 0.1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    p.use();
    const m = s.material;
    set('u_shininess', m.shininess);
    set('u_emission', m.emission);
    set('u_ambientProduct', lightProduct(ambientSum(s), m.ka));
    const lights = modelLights(placeLights(s), view);
    const idx = { directional: 0, point: 0, spot: 0 };
    lights.forEach((l: Light, k) => {
      if (l.kind === 'ambient') return;
      const i = idx[l.kind]++;
      const base = l.kind === 'directional' ? 'u_dirLight' : l.kind === 'point' ? 'u_pointLight' : 'u_spotLight';
      if (l.kind === 'directional') set(`${base}DirView[${i}]`, l.direction);
      else set(`${base}PosView[${i}]`, l.position);
      set(`${base}Product[${i}].ambient`, lightProduct(l.ambient, m.ka));
      set(`${base}Product[${i}].diffuse`, lightProduct(l.diffuse, m.kd));
      set(`${base}Product[${i}].specular`, lightProduct(l.specular, m.ks));
      if (l.kind !== 'directional') set(`${base}Atten[${i}]`, [l.kc, l.kl, l.kq]);
      if (l.kind === 'spot') {
        const src = s.lights[k]!;
        set(`${base}DirView[${i}]`, l.direction);
        set(`${base}CosCutoff[${i}]`, spotCosCutoff(src.cutoff));
        set(`${base}Exponent[${i}]`, spotExponentUsed(src.cutoff, src.exponent));
      }
    });
    // the eye at the view-space origin, the unit sphere at the world origin
    const slope = Math.tan((this.fovy * Math.PI) / 360);
    set('u_viewport', [width, height]);
    set('u_ndcToView', [slope * (width / height), slope]);
    set('u_sphereCentre', transformPoint(view, [0, 0, 0]));
    this.triangle.draw();
  }

  dispose(): void {
    this.triangle?.dispose();
    this.triangle = null;
  }
}
