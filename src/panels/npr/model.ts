import { icosphere, type MeshData } from '../../mesh/mesh.ts';
import { withCreaseNormals } from '../../mesh/normals.ts';
import { cube } from '../../mesh/shapes.ts';
import { tube } from '../../mesh/tube.ts';
import { coolToWarm, goochPaperColours, warmWeight } from '../../model/npr.ts';
import { phongSpecular } from '../../model/phong.ts';
import { reflectVector } from '../../model/reflect.ts';
import { identity, invert, multiply, normalMatrix as normalMatrixOf, orthographic, perspective, rotationX, rotationY, transform4, transformNormal, translation, type Mat3, type Mat4 } from '../../model/camera.ts';
import { cosDeg } from '../../model/lambert.ts';
import { dot, type Vec3 } from '../../model/vec.ts';
import type { PanelValues } from '../../params/schema.ts';
import type { schema } from './schema.ts';

export type ModelName = 'sphere' | 'cube' | 'teapot' | 'bunny' | 'tube';
export type Style = 'gooch' | 'lambert' | 'phong';

export interface NprState {
  theta: number;
  style: Style;
  model: ModelName;
  gooch: 'lecture' | 'paper';
  cool: Vec3;
  warm: Vec3;
  b: number;
  y: number;
  alpha: number;
  beta: number;
  surface: Vec3;
  silhouette: boolean;
  crease: boolean;
  boundary: boolean;
  creaseAngle: number;
  lineWidth: number;
  camera: 'perspective' | 'orthographic';
  turn: number;
  tilt: number;
  probe: readonly [number, number];
  gamma: boolean;
}

export type NprValues = PanelValues<typeof schema>;

/** The state: the values, with the edges' angle and width by their names in the model. */
export function stateOf(v: NprValues): NprState {
  return {
    theta: v.theta,
    style: v.style,
    model: v.model,
    gooch: v.gooch,
    cool: v.cool,
    warm: v.warm,
    b: v.b,
    y: v.y,
    alpha: v.alpha,
    beta: v.beta,
    surface: v.surface,
    silhouette: v.silhouette,
    crease: v.crease,
    boundary: v.boundary,
    creaseAngle: v.crease_angle,
    lineWidth: v.line_width,
    camera: v.camera,
    turn: v.turn,
    tilt: v.tilt,
    probe: v.probe,
    gamma: v.gamma,
  };
}

/** Direction toward the light in view space: θ from the view axis +z, turning toward +x (as #/lambert). */
export function lightDirView(thetaDeg: number): Vec3 {
  return [cosDeg(90 - thetaDeg), 0, cosDeg(thetaDeg)];
}

/** The cool and warm colours the state shades with (the paper's are made from b, y, α, β, k_d). */
export function goochColours(s: NprState): { cool: Vec3; warm: Vec3 } {
  if (s.gooch === 'paper') return goochPaperColours({ b: s.b, y: s.y, alpha: s.alpha, beta: s.beta, kd: s.surface });
  return { cool: s.cool, warm: s.warm };
}

/** The realistic styles' material: k_d = the surface colour under a white light, k_s = 0.5, n = 32. */
export const PHONG_KS = 0.5;
export const PHONG_N = 32;

/**
 * The colour a style gives a point with unit view-space normal `n`, seen from `v` (toward the
 * eye), before the frame's clamp. Gooch: slide 105 (n·l unclamped). Lambert: k_d max(0, n·l).
 * Phong: that plus k_s (r·v)^n (slide 73, one white light, no ambient).
 */
export function shadeStyle(s: NprState, n: Vec3, v: Vec3): { nDotL: number; kw: number; colour: Vec3 } {
  const l = lightDirView(s.theta);
  const nDotL = dot(n, l);
  const kw = warmWeight(nDotL);
  if (s.style === 'gooch') {
    const { cool, warm } = goochColours(s);
    return { nDotL, kw, colour: coolToWarm(nDotL, cool, warm) };
  }
  const d = Math.max(0, nDotL);
  const spec = s.style === 'phong' ? phongSpecular(PHONG_KS, 1, v, reflectVector(l, n), nDotL, PHONG_N) : 0;
  return { nDotL, kw, colour: [s.surface[0] * d + spec, s.surface[1] * d + spec, s.surface[2] * d + spec] };
}

/** Fraction of the view's half-size the unit sphere (every model fits in it) fills. */
export const FILL = 0.9;
/** Perspective camera: vertical field of view, and the eye's distance that fits the unit sphere in it. */
export const FOVY = 30;
export const EYE_DISTANCE = 1 / Math.sin(((FOVY / 2) * Math.PI) / 180) / FILL;

export interface NprCamera {
  modelView: Mat4;
  projection: Mat4;
  normalMatrix: Mat3;
  /** inverse of projection · modelView: from clip space back to the model */
  inverse: Mat4;
  /** the eye in model space: a point (perspective) or the direction toward it (orthographic) */
  eye: { kind: 'point'; position: [number, number, number] } | { kind: 'direction'; toward: [number, number, number] };
  orthographic: boolean;
}

/**
 * The camera, in double precision (src/model/camera.ts).
 * The sphere: orthographic along −z, centred, so that the centre pixel's normal faces the eye
 * (as #/lambert). Other models: turned about y, tilted about x, then seen from +z, in
 * perspective or orthographic.
 */
export function camera(s: NprState, width: number, height: number): NprCamera {
  const aspect = width / height;
  const ortho = s.model === 'sphere' || s.camera === 'orthographic';
  const rot = s.model !== 'sphere' ? multiply(rotationX(s.tilt), rotationY(s.turn)) : identity();
  let modelView: Mat4, projection: Mat4;
  if (ortho) {
    modelView = rot;
    const hx = aspect >= 1 ? aspect / FILL : 1 / FILL;
    const hy = aspect >= 1 ? 1 / FILL : 1 / (FILL * aspect);
    // z from +2 (near) to −2 (far): the unit sphere fits
    projection = orthographic(-hx, hx, -hy, hy, -2, 2);
  } else {
    modelView = multiply(translation(0, 0, -EYE_DISTANCE), rot);
    // fit the unit sphere's angular size in the shorter side
    const fovy = aspect >= 1 ? FOVY : (2 * Math.atan(Math.tan((FOVY * Math.PI) / 360) / aspect) * 180) / Math.PI;
    projection = perspective(fovy, aspect, EYE_DISTANCE - 1.5, EYE_DISTANCE + 1.5);
  }
  const normalMatrix = normalMatrixOf(modelView);
  const inverse = invert(multiply(projection, modelView))!;
  const invMV = invert(modelView)!;
  let eye: NprCamera['eye'];
  if (ortho) {
    const t = transform4(invMV, [0, 0, 1], 0);
    eye = { kind: 'direction', toward: [t[0], t[1], t[2]] };
  } else {
    const t = transform4(invMV, [0, 0, 0], 1);
    eye = { kind: 'point', position: [t[0], t[1], t[2]] };
  }
  return { modelView, projection, normalMatrix, inverse, eye, orthographic: ortho };
}

/** The ray through a pixel's centre (x right, y down, pixels), in model space. */
export function pixelRay(cam: NprCamera, x: number, y: number, width: number, height: number): { origin: number[]; dir: number[] } {
  const nx = ((x + 0.5) / width) * 2 - 1, ny = 1 - ((y + 0.5) / height) * 2;
  const unproject = (z: number): number[] => {
    const p = transform4(cam.inverse, [nx, ny, z], 1);
    return [p[0] / p[3], p[1] / p[3], p[2] / p[3]];
  };
  const a = unproject(-1), b = unproject(1);
  return { origin: a, dir: [b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!] };
}

/** Model-space normal to view space (the normal matrix), unit length. */
export function normalToView(cam: NprCamera, n: readonly number[]): Vec3 {
  return transformNormal(cam.normalMatrix, n);
}

/** Model-space point to view space. */
export function pointToView(cam: NprCamera, p: readonly number[]): Vec3 {
  const t = transform4(cam.modelView, p, 1);
  return [t[0], t[1], t[2]];
}

/** Icosphere level of the sphere: 20·4⁴ = 5120 triangles, its silhouette a loop of short edges. */
export const SPHERE_LEVEL = 4;

/** The built-in models (the teapot and the bunny are loaded: models.ts). */
export function builtinMesh(name: 'sphere' | 'cube' | 'tube'): MeshData {
  if (name === 'sphere') return icosphere(SPHERE_LEVEL);
  if (name === 'cube') return cube();
  return tube(24, 4);
}

/** Shading normals: the sphere keeps its analytic ones; other meshes average facets, split at the crease angle. */
export function shadingMesh(name: ModelName, base: MeshData, creaseDeg: number): MeshData {
  return name === 'sphere' ? base : withCreaseNormals(base, 'angle', creaseDeg);
}
