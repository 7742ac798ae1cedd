import { MATERIAL_PRESETS, selectTerms, shade, type Light, type Material, type MaterialPresetName, type ShadeResult, type Terms } from '../../model/lighting.ts';
import { invert, lookAt, multiply, perspective, transformDir, transformPoint, type ReadonlyMat4 } from '../../model/camera.ts';
import { add, dot, length, normalize, scale, sub, type Vec3 } from '../../model/vec.ts';
import type { PanelValues } from '../../params/schema.ts';
import type { Notice } from '../../params/url.ts';
import type { Fixes, Reconciled } from '../../shell/panel.ts';
import { LIGHT_INDICES, lightPrefix, type LightIndex, type LightType, type schema } from './schema.ts';

export type LightsValues = PanelValues<typeof schema>;

/** One light as the user set it, in the space the `space` parameter names. */
export interface LightParams {
  index: LightIndex;
  type: LightType;
  pos: Vec3;
  dir: Vec3;
  color: Vec3;
  ambient: number;
  diffuse: number;
  specular: number;
  kc: number;
  kl: number;
  kq: number;
  cutoff: number;
  exponent: number;
}

export interface LightsState {
  lights: LightParams[];
  preset: LightsValues['preset'];
  material: Material;
  specular: 'phong' | 'blinn';
  space: 'world' | 'camera';
  eye: Vec3;
  terms: Terms;
  saturation: boolean;
  probe: readonly [number, number];
}

/** The main camera: looks from `eye` at the sphere's centre (the origin), y up. */
export const FOVY_DEG = 35;
/** the near and far planes of the overlays' projections (the sphere itself is ray-cast: no planes) */
export const NEAR = 0.1;
export const FAR = 100;
/** The eye must stay outside the unit sphere: at least this far from its centre. */
export const MIN_EYE_DISTANCE = 1.5;

/**
 * The panel's reconcile step: the combinations of valid values that cannot be used together,
 * fixed to the nearest that can, each with a notice; and the preset, which the material
 * follows (choosing a preset sets k_a, k_d, k_s, n_shiny; changing one of them makes it custom).
 */
export function reconcile(v: LightsValues, changed: ReadonlySet<string>): Reconciled<LightsValues> {
  const fixes: Fixes<LightsValues> = {};
  const notices: Notice[] = [];
  const fix = <K extends keyof LightsValues>(name: K, given: string, used: LightsValues[K], why: string): void => {
    fixes[name] = used;
    const text = String(used); // a vector's numbers, comma-separated
    notices.push({ param: name, given, used: text, message: `${name} = “${given}” ${why}; using ${text} instead.` });
  };
  for (const k of LIGHT_INDICES.slice(0, v.lights)) {
    const p = lightPrefix(k);
    const cutoff = v[`${p}cutoff`];
    if (cutoff > 90 && cutoff < 180) fix(`${p}cutoff`, String(cutoff), cutoff < 135 ? 90 : 180, 'is neither in 0..90 nor 180 (no cone)');
    if (v[`${p}kc`] === 0 && v[`${p}kl`] === 0 && v[`${p}kq`] === 0) fix(`${p}kc`, '0', 1, `with ${p}kl = ${p}kq = 0 leaves no attenuation 1/(k_c + k_l r + k_q r²) defined`);
    if (v[`${p}type`] === 'directional' && length(v[`${p}pos`]) === 0) fix(`${p}pos`, '0,0,0', [0, 0, 1], 'gives a directional light no direction');
    if (v[`${p}type`] === 'spot' && length(v[`${p}dir`]) === 0) fix(`${p}dir`, '0,0,0', [0, 0, -1], 'gives the spot no axis');
  }
  const d = length(v.eye);
  if (!(d >= MIN_EYE_DISTANCE)) {
    const e = scale(v.eye, MIN_EYE_DISTANCE / d);
    const at = (round: (x: number) => number): Vec3 => [round(e[0]), round(e[1]), round(e[2])];
    let used = d > 0 ? at((x) => Number(x.toFixed(4))) : ([0, 0, 5] as const);
    // the nearest 4 decimals can be inside again (0.1,0.1,0.1 → 0.866 each, 1.49995 from the
    // centre): then round away from it, so that the fixed eye needs no fix
    if (length(used) < MIN_EYE_DISTANCE) used = at((x) => (Math.sign(x) * Math.ceil(Math.abs(x) * 1e4)) / 1e4);
    fix('eye', String(v.eye), used, `puts the eye inside or on the sphere (it must be ${MIN_EYE_DISTANCE} or more from its centre)`);
  }
  if (v.preset !== 'custom' && !matchesPreset(v, v.preset)) {
    if (changed.has('preset')) Object.assign(fixes, presetValues(v.preset));
    else fixes.preset = 'custom';
  }
  return { fixes, notices };
}

/** Light k as the model and the scene use it. */
function lightOf(v: LightsValues, k: LightIndex): LightParams {
  const p = lightPrefix(k);
  return {
    index: k,
    type: v[`${p}type`],
    pos: v[`${p}pos`],
    dir: v[`${p}dir`],
    color: v[`${p}color`],
    ambient: v[`${p}ambient`],
    diffuse: v[`${p}diffuse`],
    specular: v[`${p}specular`],
    kc: v[`${p}kc`],
    kl: v[`${p}kl`],
    kq: v[`${p}kq`],
    cutoff: v[`${p}cutoff`],
    exponent: v[`${p}exponent`],
  };
}

/** The panel's state from its (reconciled) values: the lights that are on, the material a preset names. */
export function stateOf(v: LightsValues): LightsState {
  const pm = v.preset !== 'custom' ? MATERIAL_PRESETS[v.preset] : undefined;
  const material: Material = {
    ka: pm ? pm.ka : v.ka,
    kd: pm ? pm.kd : v.kd,
    ks: pm ? pm.ks : v.ks,
    shininess: pm ? pm.shininess : v.shininess,
    emission: v.emission, // the table has no emission: it stays the user's
  };
  return {
    lights: LIGHT_INDICES.slice(0, v.lights).map((k) => lightOf(v, k)),
    preset: v.preset,
    material,
    specular: v.model,
    space: v.space,
    eye: v.eye,
    terms: v.terms,
    saturation: v.saturation,
    probe: v.probe,
  };
}

/** The material parameters a preset stands for (what the controls and the address show); emission is not one. */
export function presetValues(name: MaterialPresetName): Pick<LightsValues, 'ka' | 'kd' | 'ks' | 'shininess'> {
  const p = MATERIAL_PRESETS[name];
  return { ka: p.ka, kd: p.kd, ks: p.ks, shininess: p.shininess }; // readonly: shared, never written
}

/** Whether the material parameters still equal the preset's (else the preset becomes custom). */
export function matchesPreset(v: LightsValues, name: MaterialPresetName): boolean {
  const want = presetValues(name);
  return (['ka', 'kd', 'ks', 'shininess'] as const).every((k) => JSON.stringify(v[k]) === JSON.stringify(want[k]));
}

// ---- camera ----------------------------------------------------------------------------------

/**
 * The camera maths is src/model/camera.ts; these are the names this panel (and its tests) use.
 * The view is a lookAt, so invertRigid is the general inverse (never null for it).
 */
export type Mat4 = ReadonlyMat4;
export { lookAt, multiply as mulMat, perspective, transformDir, transformPoint };

export function invertRigid(m: Mat4): Mat4 {
  return invert(m)!;
}

export function mainView(s: LightsState): Mat4 {
  return lookAt(s.eye, [0, 0, 0]);
}

// ---- lights in a space -----------------------------------------------------------------------

/** A light placed in world space (what the outside view draws), from the user's parameters. */
export interface PlacedLight extends LightParams {
  /** world position (point, spot), world direction toward the light (directional) */
  posWorld: Vec3;
  /** world spot axis */
  dirWorld: Vec3;
}

/**
 * Slide 47: positions and directions go through the modelview matrix current when they are
 * set. World space: set after the camera (gluLookAt), so they stay with the scene. Camera space:
 * set with the identity, so they are eye coordinates and move with the eye.
 */
export function placeLights(s: LightsState): PlacedLight[] {
  const toWorld = s.space === 'camera' ? invertRigid(mainView(s)) : null;
  return s.lights.map((l) => ({
    ...l,
    posWorld: toWorld ? (l.type === 'directional' ? transformDir(toWorld, l.pos) : transformPoint(toWorld, l.pos)) : l.pos,
    dirWorld: toWorld ? transformDir(toWorld, l.dir) : l.dir,
  }));
}

/** The model's lights in the space of a camera with view matrix `view`. */
export function modelLights(placed: readonly PlacedLight[], view: Mat4): Light[] {
  return placed.map((l) => {
    const zero: Vec3 = [0, 0, 0];
    if (l.type === 'ambient') return { kind: 'ambient', ambient: l.color, diffuse: zero, specular: zero, position: zero, direction: zero, kc: 1, kl: 0, kq: 0, cutoff: 180, exponent: 0 };
    return {
      kind: l.type,
      ambient: scale(l.color, l.ambient),
      diffuse: scale(l.color, l.diffuse),
      specular: scale(l.color, l.specular),
      position: l.type === 'directional' ? zero : transformPoint(view, l.posWorld),
      direction: l.type === 'directional' ? normalize(transformDir(view, l.posWorld)) : normalize(transformDir(view, l.dirWorld)),
      kc: l.kc,
      kl: l.kl,
      kq: l.kq,
      cutoff: l.cutoff,
      exponent: l.exponent,
    };
  });
}

// ---- the probe -------------------------------------------------------------------------------

export interface ProbeHit {
  /** the shaded point, normal and eye vector in the main camera's view space */
  p: Vec3;
  n: Vec3;
  v: Vec3;
  result: ShadeResult;
  /** what the view shows there (the selected terms), before clamping */
  shown: Vec3;
}

/**
 * Shade what the main view shows at pixel (x, y) (pixel indices, rows from the top) of a
 * width × height view: the ray through the pixel centre meets the unit sphere, and the model
 * shades that point. null where the ray misses the sphere.
 */
export function shadePixel(s: LightsState, width: number, height: number, x: number, y: number, lights: Light[] = modelLights(placeLights(s), mainView(s))): ProbeHit | null {
  const view = mainView(s);
  const t = Math.tan((FOVY_DEG * Math.PI) / 360);
  const ndcX = ((x + 0.5) / width) * 2 - 1;
  const ndcY = 1 - ((y + 0.5) / height) * 2;
  const dir = normalize([ndcX * t * (width / height), ndcY * t, -1]);
  const c = transformPoint(view, [0, 0, 0]);
  // |o + t d − c|² = 1 with o = 0
  const b = dot(dir, c);
  const disc = b * b - (dot(c, c) - 1);
  if (!(disc >= 0)) return null;
  const tHit = b - Math.sqrt(disc);
  if (!(tHit > 0)) return null;
  const p = scale(dir, tHit);
  const n = normalize(sub(p, c));
  const v = normalize(scale(p, -1));
  const result = shade(p, n, v, lights, s.material, { specular: s.specular, clampNdotL: true });
  const shown = selectTerms(result, s.terms);
  return { p, n, v, result, shown };
}

/** The probe's pixel in a width × height view. */
export function probePixel(s: LightsState, width: number, height: number): [number, number] {
  return [Math.min(width - 1, Math.floor(s.probe[0] * width)), Math.min(height - 1, Math.floor(s.probe[1] * height))];
}

// ---- what the shader needs -------------------------------------------------------------------

export interface LightCounts {
  directional: number;
  point: number;
  spot: number;
}

export function countLights(s: LightsState): LightCounts {
  const c = { directional: 0, point: 0, spot: 0 };
  for (const l of s.lights) if (l.type !== 'ambient') c[l.type]++;
  return c;
}

const nonzero = (v: Vec3): boolean => v[0] !== 0 || v[1] !== 0 || v[2] !== 0;

/**
 * Which terms can contribute: the scene's shader is compiled for exactly these. A term whose
 * material coefficient or whose lights' parts are all zero adds exactly 0 and is left out.
 */
export function usedTerms(s: LightsState): { ambient: boolean; diffuse: boolean; specular: boolean; attenuation: boolean; emission: boolean } {
  const m = s.material;
  const direct = s.lights.filter((l) => l.type !== 'ambient');
  const anyAmbientLight = s.lights.some((l) => (l.type === 'ambient' ? nonzero(l.color) : l.ambient > 0 && nonzero(l.color)));
  return {
    ambient: nonzero(m.ka) && anyAmbientLight,
    diffuse: nonzero(m.kd) && direct.some((l) => l.diffuse > 0 && nonzero(l.color)),
    specular: nonzero(m.ks) && direct.some((l) => l.specular > 0 && nonzero(l.color)),
    attenuation: direct.some((l) => (l.type === 'point' || l.type === 'spot') && !(l.kc === 1 && l.kl === 0 && l.kq === 0)),
    emission: nonzero(m.emission),
  };
}

/** The sum of the ambient lights' colours (times k_a, the shader's u_ambientProduct). */
export function ambientSum(s: LightsState): Vec3 {
  let a: Vec3 = [0, 0, 0];
  for (const l of s.lights) if (l.type === 'ambient') a = add(a, l.color);
  return a;
}

// ---- presets of slides 44–46 -----------------------------------------------------------------

/** The three light-type slides as parameter sets (lights 0 and 1; everything else unchanged). */
export const LIGHT_PRESETS: Record<'ambient' | 'directional' | 'point', { title: string; values: Partial<LightsValues> }> = {
  ambient: {
    title: 'Ambient only (slide 44)',
    values: { lights: 1, type: 'ambient', color: [1, 1, 1], space: 'world' },
  },
  directional: {
    title: 'Directional + ambient (slide 45)',
    values: { lights: 2, type: 'directional', pos: [1, 1, 1], color: [1, 1, 1], ambient: 0, diffuse: 1, specular: 1, l1_type: 'ambient', l1_color: [0.25, 0.25, 0.25], space: 'world' },
  },
  point: {
    title: 'Point + ambient (slide 46)',
    values: { lights: 2, type: 'point', pos: [1.2, 1.2, 1.8], color: [1, 1, 1], ambient: 0, diffuse: 1, specular: 1, kc: 1, kl: 0, kq: 0.05, l1_type: 'ambient', l1_color: [0.25, 0.25, 0.25], space: 'world' },
  },
};
