import { lightProduct } from '../../gl/light-products.ts';
import { GpuMesh } from '../../gl/mesh.ts';
import type { Program, ProgramCache } from '../../gl/program.ts';
import type { ViewScene } from '../../gl/view.ts';
import type { EdgeAdjacency } from '../../mesh/edges.ts';
import type { MeshData } from '../../mesh/mesh.ts';
import { surfaceDefines } from '../../shaderlib/features.ts';
import { EdgeQuads, type EdgeSelection } from './edges-gpu.ts';
import { camera, goochColours, lightDirView, PHONG_KS, PHONG_N, type NprState } from './model.ts';

/** A light paper-like background, as technical illustrations are printed. */
export const BACKGROUND = [0.93, 0.93, 0.9] as const;
/** Edge colours: silhouettes black; creases and boundaries in Okabe–Ito vermillion and bluish green. */
export const EDGE_COLOURS = { silhouette: [0, 0, 0], crease: [0.835, 0.369, 0], boundary: [0, 0.62, 0.451] } as const;

export interface NprSceneState {
  state: NprState;
  /** the mesh with its shading normals, and a key that changes with it */
  mesh: MeshData;
  meshKey: string;
  adjacency: EdgeAdjacency;
  /** the positions the adjacency indexes (the base mesh's) */
  positions: Float64Array;
  flags: Uint8Array;
  flagsKey: string;
  show: EdgeSelection;
}

/**
 * The model shaded cool-to-warm (programs/gooch.*) or by the lab's surface program (Lambert,
 * Phong), then its selected edges as quads over it. Faces are pushed back a little (polygon
 * offset) and the edges pulled forward, so that an edge wins the depth test against its own
 * faces while the model still hides the edges behind it.
 */
export class NprScene implements ViewScene {
  s: NprSceneState | null = null;
  private programs: ProgramCache | null = null;
  private mesh: GpuMesh | null = null;
  private meshKey = '';
  private edges: EdgeQuads | null = null;
  private edgesKey = '';

  create(_gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
  }

  private surfaceProgram(st: NprState, ortho: boolean): Program {
    if (st.style === 'gooch') return this.programs!.get({ name: 'gooch', vertex: 'programs/gooch.vert', fragment: 'programs/gooch.frag', defines: st.gamma ? { USE_GAMMA: 1 } : {} });
    return this.programs!.get({
      name: 'surface',
      vertex: 'programs/surface.vert',
      fragment: 'programs/surface.frag',
      defines: surfaceDefines({ diffuse: true, specular: st.style === 'phong' ? 'phong' : 'none', shading: 'phong', ambient: false, lights: { directional: 1, point: 0, spot: 0 }, attenuation: false, clampNdotL: true, precision: 'highp', gamma: st.gamma, projection: ortho ? 'orthographic' : 'perspective' }),
    });
  }

  render(gl: WebGL2RenderingContext, width: number, height: number): void {
    const s = this.s;
    if (!s || !this.programs) return;
    if (!this.mesh || this.meshKey !== s.meshKey) {
      this.mesh?.dispose();
      this.mesh = new GpuMesh(gl, s.mesh);
      this.meshKey = s.meshKey;
    }
    this.edges ??= new EdgeQuads(gl);
    const ek = `${s.flagsKey}|${s.show.silhouette}${s.show.crease}${s.show.boundary}`;
    if (this.edgesKey !== ek) {
      this.edges.update(s.adjacency, s.positions, s.flags, s.show);
      this.edgesKey = ek;
    }
    const st = s.state;
    const cam = camera(st, width, height);
    gl.clearColor(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LEQUAL);
    gl.enable(gl.CULL_FACE);
    gl.enable(gl.POLYGON_OFFSET_FILL);
    gl.polygonOffset(1, 1);
    const p = this.surfaceProgram(st, cam.orthographic);
    p.use();
    p.set('u_modelView', Array.from(cam.modelView));
    p.set('u_projection', Array.from(cam.projection));
    p.set('u_normalMatrix', Array.from(cam.normalMatrix));
    if (st.style === 'gooch') {
      const { cool, warm } = goochColours(st);
      p.set('u_lightDirView', lightDirView(st.theta));
      p.set('u_coolColour', cool);
      p.set('u_warmColour', warm);
    } else {
      p.set('u_dirLightDirView[0]', lightDirView(st.theta));
      p.set('u_dirLightProduct[0].diffuse', lightProduct([1, 1, 1], st.surface));
      if (st.style === 'phong') {
        p.set('u_dirLightProduct[0].specular', lightProduct([1, 1, 1], [PHONG_KS, PHONG_KS, PHONG_KS]));
        p.set('u_shininess', PHONG_N);
      }
    }
    this.mesh.draw();
    gl.disable(gl.POLYGON_OFFSET_FILL);
    if (this.edges.count > 0) {
      // the quads may face either way: no culling for them
      gl.disable(gl.CULL_FACE);
      const e = this.programs.get({ name: 'edges', vertex: 'programs/edges.vert', fragment: 'programs/edges.frag', defines: {} });
      e.use();
      e.set('u_modelView', Array.from(cam.modelView));
      e.set('u_projection', Array.from(cam.projection));
      e.set('u_viewport', [width, height]);
      e.set('u_halfWidth', (st.lineWidth * (window.devicePixelRatio || 1)) / 2);
      e.set('u_depthBias', 2e-4); // 2e-4 of the depth range: enough for the faces' own edges, too little to show hidden ones
      e.set('u_edgeColours[0]', EDGE_COLOURS.silhouette);
      e.set('u_edgeColours[1]', EDGE_COLOURS.crease);
      e.set('u_edgeColours[2]', EDGE_COLOURS.boundary);
      this.edges.draw();
    }
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.DEPTH_TEST);
  }

  dispose(): void {
    this.mesh?.dispose();
    this.mesh = null;
    this.meshKey = '';
    this.edges?.dispose();
    this.edges = null;
    this.edgesKey = '';
  }
}
