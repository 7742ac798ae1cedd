import type { ProgramCache } from '../../gl/program.ts';
import type { ViewScene } from '../../gl/view.ts';
import type { MeshData } from '../../mesh/mesh.ts';
import { normalLines, wireframe } from '../../mesh/normals.ts';
import type { Vec3 } from '../../model/vec.ts';
import { FloatTarget, GpuArrays, readRow } from './gpu.ts';
import { multiply, normalMatrix, perspective, rotateX, rotateY, translate, type Mat4 } from './mat.ts';
import { planeCamera, planeGeometry } from './plane.ts';
import { ShadedMesh, type ShadedLighting, type ShadedLook } from './shaded.ts';

/** Fraction of the view's half-size that the unit sphere (every mesh fits in it) fills. */
export const MESH_FILL = 0.9;
/**
 * Spheres are seen from their equator, so that the middle row runs just below a ring of
 * vertices; the cube and the cylinder are tipped toward the viewer so that their top shows.
 */
export function meshTilt(mesh: string): number {
  return mesh === 'cube' || mesh === 'cylinder' ? 25 : mesh === 'teapot' || mesh === 'bunny' ? 15 : 0;
}
const BACKGROUND: Vec3 = [0.08, 0.08, 0.1];

/**
 * The light of the mesh view, in view space: a white directional light 60° to the left of the
 * view axis, level with the eye. Its highlight (the normal halfway between l and v) lies on the
 * view's middle row, 30° left of centre: on a vertex of the default 12-slice sphere, between
 * vertices once the sphere turns by 15°. The material is
 * grey (all channels equal) and k_a + k_d + k_s < 1, so nothing saturates and the profile is the
 * lighting itself.
 */
export const MESH_LIGHTING: ShadedLighting = {
  lightDirView: [-Math.sin((60 * Math.PI) / 180), 0, Math.cos((60 * Math.PI) / 180)],
  lightColour: [1, 1, 1],
  ambientLight: [0.06, 0.06, 0.06],
  ka: [1, 1, 1],
  kd: [0.6, 0.6, 0.6],
  ks: [0.32, 0.32, 0.32],
};

/** Direction toward the mesh view's light, view space: 60° left of the view axis, at eye level. */
export const LIGHT_DIR_VIEW = MESH_LIGHTING.lightDirView;

export interface MeshCamera {
  modelView: Mat4;
  projection: Mat4;
  normalMatrix: number[];
  mvp: Mat4;
  /** the mesh centre in view space: the origin (orthographic) or (0, 0, −eyeDist) */
  centre: Vec3;
  /** the eye in view space (the origin), or null for an orthographic camera (the eye at infinity) */
  eye: Vec3 | null;
}

/**
 * The mesh view's camera. Orthographic along −z (eyeDist null): every ray parallel, so
 * Gouraud's colours are linear along a row and v = (0, 0, 1) everywhere. Perspective: the eye
 * at eyeDist (> 1) from the mesh centre on +z, its field of view just wide enough that the unit
 * sphere's outline (half-angle asin(1/eyeDist)) fills MESH_FILL of the shorter side.
 */
export function meshCamera(width: number, height: number, turnDeg: number, tiltDeg = 0, eyeDist: number | null = null): MeshCamera {
  const aspect = width / height;
  const turned = multiply(rotateX(tiltDeg), rotateY(turnDeg));
  if (eyeDist === null) {
    const sx = aspect >= 1 ? MESH_FILL / aspect : MESH_FILL;
    const sy = aspect >= 1 ? MESH_FILL : MESH_FILL * aspect;
    const projection: Mat4 = [sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, -0.5, 0, 0, 0, 0, 1];
    return { modelView: turned, projection, normalMatrix: normalMatrix(turned), mvp: multiply(projection, turned), centre: [0, 0, 0], eye: null };
  }
  const D = Math.max(1.01, eyeDist);
  // tangent of the sphere's outline angle; f = 1/tan(fov/2) so that it lands at ±MESH_FILL
  const t = 1 / Math.sqrt(D * D - 1);
  const fShort = MESH_FILL / t;
  // perspective() takes the vertical field of view: f = fShort vertically when the view is wide,
  // fShort·aspect (so that x gets fShort) when it is tall
  const f = aspect >= 1 ? fShort : fShort * aspect;
  const fov = (2 * Math.atan(1 / f) * 180) / Math.PI;
  const projection = perspective(fov, aspect, Math.max(0.01, D - 1.05), D + 1.05);
  const modelView = multiply(translate(0, 0, -D), turned);
  return { modelView, projection, normalMatrix: normalMatrix(modelView), mvp: multiply(projection, modelView), centre: [0, 0, -D], eye: [0, 0, 0] };
}

/**
 * The light of a state, in view space: the directional light of MESH_LIGHTING, or a point
 * light on the same line at lightDist from the mesh centre. It has no attenuation. What matters
 * here is that its direction l changes across a facet (slide 86).
 */
export function meshLighting(light: 'directional' | 'point', lightDist: number, cam: MeshCamera): ShadedLighting {
  if (light === 'directional') return MESH_LIGHTING;
  const d = LIGHT_DIR_VIEW;
  return { ...MESH_LIGHTING, lightPosView: [cam.centre[0] + lightDist * d[0], cam.centre[1] + lightDist * d[1], cam.centre[2] + lightDist * d[2]] };
}

export interface MeshSceneState {
  key: string;
  mesh: MeshData;
  look: ShadedLook;
  turn: number;
  tilt: number;
  /** null: orthographic */
  eyeDist: number | null;
  lightDist: number;
  wire: boolean;
  normals: 'none' | 'face' | 'vertex';
  /** profile row, pixels from the top */
  rowY: number;
}

/** The lit mesh, its overlays, and the read-back profile row. */
export class MeshScene implements ViewScene {
  state: MeshSceneState | null = null;
  /** false for the compared row's other views: the profile is read from the main view only */
  constructor(readonly readsProfile = true) {}
  /** the profile row as displayed (RGBA bytes), read back before the overlays; null when the float row was read */
  profile: Uint8Array | null = null;
  /** the same row drawn into a float target (RGBA, 0..1), or null without float targets */
  profileFloat: Float32Array | null = null;
  profileSize = { width: 0, height: 0 };
  private gl: WebGL2RenderingContext | null = null;
  private programs: ProgramCache | null = null;
  private shaded: ShadedMesh | null = null;
  private shadedKey = '';
  private wire: GpuArrays | null = null;
  private normalGeo: GpuArrays | null = null;
  private normalKey = '';
  private target: FloatTarget | null = null;

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.gl = gl;
    this.programs = programs;
  }

  private sync(): void {
    const gl = this.gl!, s = this.state!;
    if (this.shadedKey !== s.key || !this.shaded) {
      this.shaded?.dispose();
      this.wire?.dispose();
      this.wire = null;
      this.shaded = new ShadedMesh(gl, s.mesh);
      this.shadedKey = s.key;
      this.normalKey = '';
    }
    // the wireframe's edges only while it is shown (a new mesh on every slices change)
    if (s.wire && !this.wire) {
      const w = wireframe(s.mesh);
      this.wire = new GpuArrays(gl, [{ location: 0, size: 3, data: w }], gl.LINES, w.length / 3);
    }
    const nk = `${s.key}|${s.normals}`;
    if (this.normalKey !== nk) {
      this.normalGeo?.dispose();
      this.normalGeo = null;
      if (s.normals !== 'none') {
        const l = normalLines(s.mesh, s.normals, 0.18);
        this.normalGeo = new GpuArrays(gl, [{ location: 0, size: 3, data: l }], gl.LINES, l.length / 3);
      }
      this.normalKey = nk;
    }
  }

  /** Vertices the GPU receives for the current state. */
  vertexCount(): number {
    const s = this.state;
    if (!s) return 0;
    return s.look.shading === 'flat' ? s.mesh.indices.length : s.mesh.positions.length / 3;
  }

  render(gl: WebGL2RenderingContext, width: number, height: number): void {
    const s = this.state;
    if (!s || !this.programs) return;
    this.sync();
    const cam = meshCamera(width, height, s.turn, s.tilt, s.eyeDist);
    const lighting = meshLighting(s.look.light ?? 'directional', s.lightDist, cam);
    const surface = (): void => {
      gl.clearColor(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 1);
      gl.clearDepth(1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.enable(gl.DEPTH_TEST);
      gl.depthFunc(gl.LEQUAL);
      gl.enable(gl.CULL_FACE);
      // push the faces back a little so that lines on them win the depth test
      gl.enable(gl.POLYGON_OFFSET_FILL);
      gl.polygonOffset(1, 1);
      this.shaded!.draw(this.programs!, s.look, cam, lighting);
      gl.disable(gl.POLYGON_OFFSET_FILL);
    };
    // the same draw into a float target: the row without 8-bit rounding (the view that shows
    // the profile only: the compared row's others need no target)
    if (this.readsProfile && (!this.target || this.target.width !== width || this.target.height !== height)) {
      this.target?.dispose();
      this.target = new FloatTarget(gl, width, height);
    }
    if (this.readsProfile && this.target?.ok) {
      // only the profile row is read: the scissor keeps the rasteriser to it (the same
      // triangles, depth test and shading, so the row is what the full frame would hold)
      this.target.bind();
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(0, height - 1 - s.rowY, width, 1);
      surface();
      gl.disable(gl.SCISSOR_TEST);
      this.profileFloat = this.target.readRow(s.rowY);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    } else this.profileFloat = null;
    surface();
    // the profile is what the shading drew: read before any overlay (from the screen only
    // without a float row: a second synchronous read-back would wait for this whole frame)
    this.profile = this.readsProfile && !this.profileFloat ? readRow(gl, s.rowY, width, height) : null;
    this.profileSize = { width, height };
    if (s.wire || s.normals !== 'none') {
      const p = this.programs.get({ name: 'lines', vertex: 'programs/lines.vert', fragment: 'programs/lines.frag', defines: {} });
      p.use();
      p.set('u_modelView', cam.modelView);
      p.set('u_projection', cam.projection);
      if (s.wire) {
        p.set('u_colour', [0.1, 0.75, 0.95]);
        this.wire!.draw();
      }
      if (this.normalGeo) {
        p.set('u_colour', s.normals === 'face' ? [1, 0.55, 0.1] : [0.3, 0.9, 0.35]);
        this.normalGeo.draw();
      }
    }
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.DEPTH_TEST);
  }

  dispose(): void {
    this.shaded?.dispose();
    this.shaded = null;
    this.wire?.dispose();
    this.wire = null;
    this.normalGeo?.dispose();
    this.normalGeo = null;
    this.target?.dispose();
    this.target = null;
    this.shadedKey = '';
    this.normalKey = '';
  }
}

/** Stimulus layout: 8 bands in the top half; in the bottom half a ramp over the middle sixth. */
export const STIMULUS = { bands: 8, range: [0.2, 0.8] as const, rampFrom: 5 / 12, rampTo: 7 / 12 };

/** The Mach-band stimulus; reads back the middle row of each half. */
export class StimulusScene implements ViewScene {
  rows: { stairs: Uint8Array; ramp: Uint8Array; width: number; height: number } | null = null;
  private programs: ProgramCache | null = null;
  private empty: GpuArrays | null = null;

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
    this.empty = new GpuArrays(gl, [], gl.TRIANGLES, 3);
  }

  render(gl: WebGL2RenderingContext, width: number, height: number): void {
    if (!this.programs || !this.empty) return;
    const p = this.programs.get({ name: 'stimulus', vertex: 'programs/fullscreen.vert', fragment: 'programs/stimulus.frag', defines: {} });
    p.use();
    p.set('u_size', [width, height]);
    p.set('u_bands', STIMULUS.bands);
    p.set('u_range', STIMULUS.range);
    p.set('u_ramp', [STIMULUS.rampFrom * width, STIMULUS.rampTo * width]);
    this.empty.draw();
    this.rows = { stairs: readRow(gl, Math.floor(height / 4), width, height), ramp: readRow(gl, Math.floor((3 * height) / 4), width, height), width, height };
  }

  dispose(): void {
    this.empty?.dispose();
    this.empty = null;
  }
}

/** The plane at a grazing angle, its u interpolated perspective-correctly or affinely. */
export class PlaneScene implements ViewScene {
  interp: 'perspective' | 'affine' = 'perspective';
  pan = 0;
  /** whether the browser offered NV_shader_noperspective_interpolation (else the w trick) */
  noperspective = false;
  private programs: ProgramCache | null = null;
  private geo: GpuArrays | null = null;

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
    // a test hook turns the extension down, so that the divide-by-w path is exercised too
    const off = (globalThis as { __shadingLabNoNoperspective?: boolean }).__shadingLabNoNoperspective === true;
    this.noperspective = !off && !!gl.getExtension('NV_shader_noperspective_interpolation');
    const g = planeGeometry();
    this.geo = new GpuArrays(gl, [{ location: 0, size: 3, data: g.positions }, { location: 1, size: 2, data: g.uvs }], gl.TRIANGLES, g.positions.length / 3);
  }

  render(gl: WebGL2RenderingContext, width: number, height: number): void {
    if (!this.programs || !this.geo) return;
    gl.clearColor(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    const defines: Record<string, string | number> = { INTERPOLATION: this.interp === 'affine' ? 'INTERP_AFFINE' : 'INTERP_PERSPECTIVE' };
    if (this.interp === 'affine' && this.noperspective) defines.USE_NOPERSPECTIVE = 1;
    const p = this.programs.get({ name: 'plane', vertex: 'programs/plane.vert', fragment: 'programs/plane.frag', defines });
    const cam = planeCamera(width, height, this.pan);
    p.use();
    p.set('u_modelView', cam.modelView);
    p.set('u_projection', cam.projection);
    this.geo.draw();
  }

  dispose(): void {
    this.geo?.dispose();
    this.geo = null;
  }
}

/** Corner greys of the two quads: bright at top-left and bottom-right, dark at the others. */
export const QUAD_BRIGHT = 0.9;
export const QUAD_DARK = 0.1;

/** Two equal quads with equal vertex colours, split along different diagonals (slide 99). */
export function quadGeometry(): { positions: number[]; colours: number[] } {
  const positions: number[] = [];
  const colours: number[] = [];
  const quad = (x0: number, x1: number, diag: 'down' | 'up'): void => {
    const y0 = -0.8, y1 = 0.8;
    const TL = [x0, y1, 0], TR = [x1, y1, 0], BR = [x1, y0, 0], BL = [x0, y0, 0];
    const g = (p: number[]): number => (p === TL || p === BR ? QUAD_BRIGHT : QUAD_DARK);
    const tris = diag === 'down' ? [TL, BL, BR, TL, BR, TR] : [BL, TR, TL, BL, BR, TR];
    for (const p of tris) {
      positions.push(...p);
      colours.push(g(p), g(p), g(p));
    }
  };
  quad(-0.9, -0.1, 'down');
  quad(0.1, 0.9, 'up');
  return { positions, colours };
}

export class QuadScene implements ViewScene {
  private programs: ProgramCache | null = null;
  private geo: GpuArrays | null = null;

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
    const g = quadGeometry();
    this.geo = new GpuArrays(gl, [{ location: 0, size: 3, data: g.positions }, { location: 1, size: 3, data: g.colours }], gl.TRIANGLES, g.positions.length / 3);
  }

  render(gl: WebGL2RenderingContext): void {
    if (!this.programs || !this.geo) return;
    gl.clearColor(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    const p = this.programs.get({ name: 'vcolour', vertex: 'programs/vcolour.vert', fragment: 'programs/vcolour.frag', defines: {} });
    p.use();
    this.geo.draw();
  }

  dispose(): void {
    this.geo?.dispose();
    this.geo = null;
  }
}
