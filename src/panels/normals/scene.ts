import { lightProduct } from '../../gl/light-products.ts';
import { GpuMesh } from '../../gl/mesh.ts';
import type { Program, ProgramCache } from '../../gl/program.ts';
import type { ViewScene } from '../../gl/view.ts';
import type { MeshData } from '../../mesh/mesh.ts';
import { normalize } from '../../model/vec.ts';
import { surfaceDefines } from '../../shaderlib/features.ts';

/** One white directional light up and to the right of the eye (view space), k_d grey 0.85, a little ambient. */
export const LIGHT_DIR_VIEW = normalize([0.3, 0.5, 0.81]);
export const KD = 0.85;
export const AMBIENT = 0.1;
const BACKGROUND = [0.08, 0.08, 0.1] as const;

export interface MeshViewState {
  mesh: MeshData;
  key: string;
  modelView: number[];
  projection: number[];
  normalMatrix: number[];
  /** Gouraud: lit at the vertices, as OpenGL's fixed pipeline; Phong: per pixel */
  shading: 'gouraud' | 'phong';
  gamma: boolean;
}

/**
 * A lit mesh through the lab's surface program, back faces culled (counter-clockwise on screen
 * is the front, OpenGL's default glFrontFace(GL_CCW)).
 */
export class MeshView implements ViewScene {
  s: MeshViewState | null = null;
  /** which projection the camera is (for the specular-free program only the defines differ) */
  projection: 'orthographic' | 'perspective' = 'perspective';
  private programs: ProgramCache | null = null;
  private mesh: GpuMesh | null = null;
  private key = '';

  create(_gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
  }

  /** Everything render() draws from, the mesh by its key (ViewScene.stateKey). */
  stateKey(): string {
    const s = this.s;
    return s ? JSON.stringify([s.key, s.modelView, s.projection, s.normalMatrix, s.shading, s.gamma, this.projection]) : '';
  }

  private program(s: MeshViewState): Program {
    return this.programs!.get({ name: 'surface', vertex: 'programs/surface.vert', fragment: 'programs/surface.frag', defines: surfaceDefines({ diffuse: true, specular: 'none', shading: s.shading, ambient: true, lights: { directional: 1, point: 0, spot: 0 }, attenuation: false, clampNdotL: true, precision: 'highp', gamma: s.gamma, projection: this.projection }) });
  }

  render(gl: WebGL2RenderingContext): void {
    const s = this.s;
    if (!s || !this.programs) return;
    if (!this.mesh || this.key !== s.key) {
      this.mesh?.dispose();
      this.mesh = new GpuMesh(gl, s.mesh);
      this.key = s.key;
    }
    gl.clearColor(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    const p = this.program(s);
    p.use();
    p.set('u_modelView', s.modelView);
    p.set('u_projection', s.projection);
    p.set('u_normalMatrix', s.normalMatrix);
    p.set('u_ambientProduct', lightProduct([AMBIENT, AMBIENT, AMBIENT], [1, 1, 1]));
    p.set('u_dirLightDirView[0]', LIGHT_DIR_VIEW);
    p.set('u_dirLightProduct[0].ambient', [0, 0, 0]);
    p.set('u_dirLightProduct[0].diffuse', lightProduct([1, 1, 1], [KD, KD, KD]));
    this.mesh.draw();
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.DEPTH_TEST);
  }

  dispose(): void {
    this.mesh?.dispose();
    this.mesh = null;
    this.key = '';
  }
}
