import type { MeshData } from '../../mesh/mesh.ts';
import { icosphere, uvSphere } from '../../mesh/mesh.ts';
import { withCreaseNormals } from '../../mesh/normals.ts';
import { cube, cylinder } from '../../mesh/shapes.ts';
import type { DogParams } from '../../model/mach.ts';
import type { ParamValues } from '../../params/schema.ts';
import type { LightingModel, ShadingFrequency } from './shaded.ts';

export type MeshKind = 'uvsphere' | 'icosphere' | 'cube' | 'cylinder';
export type NormalSource = 'analytic' | 'average' | 'area' | 'angle';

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
  dog: DogParams;
  gamma: boolean;
}

export function stateOf(v: ParamValues): MachState {
  return {
    compare: v.compare === 'shading' ? 'shading' : 'none',
    focus: v.focus === 'bands' ? 'bands' : 'mesh',
    shading: v.shading as ShadingFrequency,
    model: v.model as LightingModel,
    mesh: v.mesh as MeshKind,
    slices: v.slices as number,
    stacks: v.stacks as number,
    subdiv: v.subdiv as number,
    normals: v.normals as NormalSource,
    crease: v.crease as number,
    n: v.n as number,
    turn: v.turn as number,
    row: v.row as number,
    wire: v.wire === true,
    shownormals: v.shownormals as 'none' | 'face' | 'vertex',
    interp: v.interp as 'perspective' | 'affine',
    pan: v.pan as number,
    dog: { sigmaCentre: v.sigma_c as number, sigmaSurround: v.sigma_s as number, inhibition: v.inhibit as number },
    gamma: v.gamma === true,
  };
}

/** The parameters that choose the mesh and its normals, as one key. */
export function meshKey(s: MachState): string {
  const shape = s.mesh === 'icosphere' ? `ico${s.subdiv}` : s.mesh === 'cube' ? 'cube' : `${s.mesh}${s.slices}x${s.stacks}`;
  return s.normals === 'analytic' ? `${shape}|analytic` : `${shape}|${s.normals}|${s.crease}`;
}

/** The mesh with the vertex normals the state asks for (flat shading ignores them). */
export function buildMesh(s: MachState): MeshData {
  let m: MeshData;
  if (s.mesh === 'icosphere') m = icosphere(s.subdiv);
  else if (s.mesh === 'cube') m = cube();
  else if (s.mesh === 'cylinder') m = cylinder(s.slices, s.stacks);
  else m = uvSphere(s.slices, s.stacks);
  if (s.normals === 'analytic') return m;
  return withCreaseNormals(m, s.normals === 'average' ? 'uniform' : s.normals, s.crease);
}
