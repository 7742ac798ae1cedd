import { icosphere, uvSphere, type MeshData } from '../../mesh/mesh.ts';
import { specularLobe } from '../../model/phong.ts';
import { encodeColour } from '../../model/encode.ts';
import { cosDeg } from '../../model/lambert.ts';
import { normalize, type Vec3 } from '../../model/vec.ts';
import type { PanelValues } from '../../params/schema.ts';
import type { schema } from './schema.ts';
import { SPHERE_FILL, sphereScale } from '../surface-shaders.ts';

/**
 * The measured scene, shared by the panel and `npm run bench`: a unit sphere at the origin seen
 * along −z through an orthographic camera, one white directional light, a grey material.
 */
export type LightingModel = 'lambert' | 'phong' | 'blinn';
export type Method = 'flat' | 'gouraud' | 'phong';
export const METHODS: readonly Method[] = ['flat', 'gouraud', 'phong'];

/** UV spheres of 8..256 segments (half as many stacks) and icospheres of level 0..6. */
export const UV_SEGMENTS = [8, 16, 32, 64, 128, 256] as const;
export const ICO_LEVELS = [0, 1, 2, 3, 4, 5, 6] as const;
export const MESH_IDS: readonly string[] = [...UV_SEGMENTS.map((s) => `uv${s}`), ...ICO_LEVELS.map((l) => `ico${l}`)];

/** k_d and k_s of the grey material; the white light has intensity 1 (peak value k_d + k_s = 1). */
export const KD = 0.7;
export const KS = 0.3;
/** Fraction of the view's half-size the sphere's radius fills: the lit sphere's (src/panels/surface-shaders.ts). */
export { SPHERE_FILL };
/** Elevation of the light above the view's horizontal plane, so the highlight is off the equator. */
export const LIGHT_ELEVATION = 30;

/** The panel's state is its values (the schema's, typed). */
export type AccuracyState = PanelValues<typeof schema>;

/** Unit vector toward the light in view space: θ from the view axis toward +x, raised by LIGHT_ELEVATION. */
export function lightDirView(thetaDeg: number): Vec3 {
  const ce = cosDeg(LIGHT_ELEVATION), se = cosDeg(90 - LIGHT_ELEVATION);
  return normalize([cosDeg(90 - thetaDeg) * ce, se, cosDeg(thetaDeg) * ce]);
}

/** Orthographic scale of x and y (NDC per view unit) for a drawing buffer of this aspect: the lit sphere's. */
export const orthoScale = (width: number, height: number): [number, number] => sphereScale(width, height);

/** Column-major orthographic projection: x, y scaled, z flipped into depth (nearer = smaller). */
export function projection(width: number, height: number): number[] {
  const [sx, sy] = orthoScale(width, height);
  return [sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, -0.5, 0, 0, 0, 0, 1];
}

export interface MeshSpec {
  id: string;
  kind: 'uv' | 'ico';
  /** segments (uv) or subdivision level (ico) */
  n: number;
}

export function meshSpec(id: string): MeshSpec {
  const m = /^(uv|ico)(\d+)$/.exec(id);
  if (!m) throw new Error(`unknown mesh ${id}`);
  return { id, kind: m[1] as 'uv' | 'ico', n: Number(m[2]) };
}

export function meshData(s: MeshSpec): MeshData {
  return s.kind === 'uv' ? uvSphere(s.n, s.n / 2) : icosphere(s.n);
}

/** Triangles without building the mesh: uv n × n/2 quads less the two pole fans' halves; ico 20·4^k. */
export function triangles(s: MeshSpec): number {
  return s.kind === 'uv' ? s.n * (s.n / 2) * 2 - 2 * s.n : 20 * Math.pow(4, s.n);
}

export interface ShadeParams {
  model: LightingModel;
  n: number;
  l: Vec3;
}

/**
 * The reference in double precision at one pixel centre: the view ray through (x, y) in view
 * space hits the unit sphere at (x, y, √(1 − x² − y²)); the normal there is the point itself.
 * Returns the displayed value (one channel: the light is white and the material grey) and its
 * specular part, or null where the ray misses. Matches chunks/exact-sphere.glsl; equals
 * shade() of src/model/lighting.ts for this scene (a unit test pins the two together).
 */
export function referenceShade(x: number, y: number, p: ShadeParams): { value: number; specular: number } | null {
  const r2 = x * x + y * y;
  if (r2 > 1) return null;
  const z = Math.sqrt(1 - r2);
  const NoL = x * p.l[0] + y * p.l[1] + z * p.l[2];
  const diffuse = KD * Math.max(0, NoL);
  const specular = specularAt(x, y, z, NoL, p);
  const total = diffuse + specular;
  return { value: encodeColour([total, total, total], { gamma: false })[0], specular };
}

/** k_s times the lobe at the sphere's point (x, y, z), where n·l = NoL: 0 for Lambert and where the light is behind. */
function specularAt(x: number, y: number, z: number, NoL: number, p: ShadeParams): number {
  if (p.model === 'lambert' || NoL <= 0) return 0;
  const [lx, ly, lz] = p.l;
  let c: number;
  if (p.model === 'phong') {
    // r = 2n(n·l) − l, v = (0, 0, 1): r·v = 2 z (n·l) − l_z
    c = 2 * z * NoL - lz;
  } else {
    const hx = lx, hy = ly, hz = lz + 1;
    const hl = Math.hypot(hx, hy, hz);
    c = hl > 1e-12 ? (x * hx + y * hy + z * hz) / hl : 0;
  }
  return KS * specularLobe(c, p.n);
}

/** View-space x, y of pixel (i, j) (j counted from the bottom row, as GL stores it). */
export function pixelToView(i: number, j: number, width: number, height: number): [number, number] {
  const [sx, sy] = orthoScale(width, height);
  return [((((i + 0.5) / width) * 2 - 1) / sx), ((((j + 0.5) / height) * 2 - 1) / sy)];
}

export interface Reference {
  width: number;
  height: number;
  /** displayed value per pixel, NaN where the sphere is absent; rows bottom to top */
  value: Float64Array;
  /** the highlight region: reference specular above 1 % of its peak */
  highlight: Uint8Array;
}

/** The double-precision reference image (the value, and the highlight mask). */
export function referenceImage(width: number, height: number, p: ShadeParams): Reference {
  const value = new Float64Array(width * height).fill(NaN);
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const [x, y] = pixelToView(i, j, width, height);
      const r = referenceShade(x, y, p);
      if (r) value[j * width + i] = r.value;
    }
  }
  return { width, height, value, highlight: highlightMask(width, height, p) };
}

/**
 * The highlight region alone (Reference.highlight), without the picture: what each point of a
 * sweep needs besides its error image. No allocation per pixel: 2.1 ms at 256² against
 * referenceImage()'s 9.5 (medians of 30 runs, vitest in Node 20).
 */
export function highlightMask(width: number, height: number, p: ShadeParams): Uint8Array {
  const spec = new Float64Array(width * height);
  const [sx, sy] = orthoScale(width, height);
  let peak = 0;
  for (let j = 0; j < height; j++) {
    const y = (((j + 0.5) / height) * 2 - 1) / sy; // pixelToView's, inline
    for (let i = 0; i < width; i++) {
      const x = (((i + 0.5) / width) * 2 - 1) / sx;
      const r2 = x * x + y * y;
      if (r2 > 1) continue;
      const z = Math.sqrt(1 - r2);
      const s = specularAt(x, y, z, x * p.l[0] + y * p.l[1] + z * p.l[2], p);
      spec[j * width + i] = s;
      if (s > peak) peak = s;
    }
  }
  const highlight = new Uint8Array(width * height);
  if (peak > 0) for (let k = 0; k < spec.length; k++) highlight[k] = spec[k]! > 0.01 * peak ? 1 : 0;
  return highlight;
}
