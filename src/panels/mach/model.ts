import type { MeshData } from '../../mesh/mesh.ts';
import { icosphere, uvSphere } from '../../mesh/mesh.ts';
import { flatMesh, withCreaseNormals } from '../../mesh/normals.ts';
import { cube, cylinder } from '../../mesh/shapes.ts';
import { tJunctionPanel } from '../../mesh/tjunction.ts';
import type { DogParams } from '../../model/mach.ts';
import type { PanelValues } from '../../params/schema.ts';
import type { schema } from './schema.ts';
import type { LightingModel, ShadingFrequency } from './shaded.ts';

export type MeshKind = 'uvsphere' | 'icosphere' | 'cube' | 'cylinder' | 'teapot' | 'bunny' | 'tjunction';
/** The models loaded from public/models/ when chosen (src/panels/model-files.ts). */
export type LoadedModel = 'teapot' | 'bunny';
/** facet: every corner carries its triangle's normal (de-indexed), so per-pixel lighting stays faceted (slide 87) */
export type NormalSource = 'analytic' | 'average' | 'area' | 'angle' | 'facet';

export function isLoadedModel(m: MeshKind): m is LoadedModel {
  return m === 'teapot' || m === 'bunny';
}

export interface MachState {
  /** shading: flat | Gouraud | Phong in one row (the main view draws Gouraud) */
  compare: 'none' | 'shading';
  /** the primary figure: the mesh (or its compared row), or the Mach-band stimulus */
  focus: 'mesh' | 'bands';
  shading: ShadingFrequency;
  model: LightingModel;
  mesh: MeshKind;
  slices: number;
  stacks: number;
  subdiv: number;
  normals: NormalSource;
  crease: number;
  n: number;
  turn: number;
  row: number;
  wire: boolean;
  shownormals: 'none' | 'face' | 'vertex';
  interp: 'perspective' | 'affine';
  pan: number;
  /** directional (at infinity) or a point light at a finite distance, lightDist from the mesh centre (slide 86) */
  light: 'directional' | 'point';
  lightDist: number;
  /** orthographic (the eye at infinity) or a perspective eye at eyeDist from the mesh centre */
  camera: 'orthographic' | 'perspective';
  eyeDist: number;
  dog: DogParams;
  gamma: boolean;
}

export type MachValues = PanelValues<typeof schema>;

/** The state: the values, with the distances and the eye model's parameters by their names in the model. */
export function stateOf(v: MachValues): MachState {
  return {
    compare: v.compare,
    focus: v.focus,
    shading: v.shading,
    model: v.model,
    mesh: v.mesh,
    slices: v.slices,
    stacks: v.stacks,
    subdiv: v.subdiv,
    normals: v.normals,
    crease: v.crease,
    n: v.n,
    turn: v.turn,
    row: v.row,
    wire: v.wire,
    shownormals: v.shownormals,
    interp: v.interp,
    pan: v.pan,
    light: v.light,
    lightDist: v.light_dist,
    camera: v.camera,
    eyeDist: v.eye_dist,
    dog: { sigmaCentre: v.sigma_c, sigmaSurround: v.sigma_s, inhibition: v.inhibit },
    gamma: v.gamma,
  };
}

/** The normals a mesh really gets: the loaded models store none, so "analytic" averages them (crease 180°). */
export function normalsUsed(s: MachState): { normals: NormalSource; crease: number } {
  if (s.normals === 'analytic' && isLoadedModel(s.mesh)) return { normals: 'average', crease: 180 };
  return { normals: s.normals, crease: s.crease };
}

/** The parameters that choose the mesh and its normals, as one key (a loaded model by its name). */
export function meshKey(s: MachState): string {
  const shape = s.mesh === 'icosphere' ? `ico${s.subdiv}` : s.mesh === 'cube' || s.mesh === 'tjunction' || isLoadedModel(s.mesh) ? s.mesh : `${s.mesh}${s.slices}x${s.stacks}`;
  const u = normalsUsed(s);
  return u.normals === 'analytic' || u.normals === 'facet' ? `${shape}|${u.normals}` : `${shape}|${u.normals}|${u.crease}`;
}

/** The built-in shape of a state (a loaded model is not built in: see buildMesh). */
export function builtinShape(s: MachState): MeshData {
  if (s.mesh === 'icosphere') return icosphere(s.subdiv);
  if (s.mesh === 'cube') return cube();
  if (s.mesh === 'cylinder') return cylinder(s.slices, s.stacks);
  if (s.mesh === 'tjunction') return tJunctionPanel();
  return uvSphere(s.slices, s.stacks);
}

/** A shape with the vertex normals the state asks for (flat shading ignores them). */
export function withNormals(m: MeshData, s: MachState): MeshData {
  const u = normalsUsed(s);
  if (u.normals === 'analytic') return m;
  if (u.normals === 'facet') return flatMesh(m);
  return withCreaseNormals(m, u.normals === 'average' ? 'uniform' : u.normals, u.crease);
}

/**
 * The mesh with the vertex normals the state asks for. A loaded model (the teapot, the bunny)
 * is fetched the first time it is chosen (once per page, src/panels/model-files.ts); the
 * promise rejects with an Error in words when it cannot be, and the caller falls back.
 */
export async function buildMesh(s: MachState, load: (name: LoadedModel) => Promise<MeshData>): Promise<MeshData> {
  const base = isLoadedModel(s.mesh) ? await load(s.mesh) : builtinShape(s);
  return withNormals(base, s);
}
