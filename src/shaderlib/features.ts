import type { Defines } from './assemble.ts';

/**
 * What a lit-surface scene uses. One pure function, surfaceDefines(), turns it into the
 * program's defines; the shaders compile nothing else.
 */
export interface SurfaceFeatures {
  /** Lambert diffuse term */
  diffuse: boolean;
  specular: 'none' | 'phong' | 'blinn';
  /** where lighting is computed: once per polygon, per vertex, per pixel */
  shading: 'flat' | 'gouraud' | 'phong';
  /** an ambient term (global ambient light and the lights' ambient parts) */
  ambient: boolean;
  lights: { directional: number; point: number; spot: number };
  /** distance attenuation for point and spot lights */
  attenuation: boolean;
  /** max(0, n·l); off shows negative light in false colour */
  clampNdotL: boolean;
  /** 'mediump' emulates a phone GPU's fp16 arithmetic by rounding intermediates */
  precision: 'highp' | 'mediump';
  gamma: boolean;
  /** orthographic views have one view direction; perspective ones compute v per point */
  projection: 'orthographic' | 'perspective';
  /** scale the specular lobe by its energy normalisation (uniform u_lobeNormalization) */
  normalizedLobe?: boolean;
  /** evaluate the lobe from 1 − c without cancellation, for stiff exponents */
  robustLobe?: boolean;
  /** the material's emission term (absent: none) */
  emission?: boolean;
  /** which terms the view shows (absent: the total, and no TERMS_MODEL define) */
  terms?: 'all' | 'ambient' | 'diffuse' | 'specular';
  /** false colour where the shown value exceeds 1 and is clamped (absent: off) */
  saturation?: boolean;
}

export const MAX_LIGHTS = 8;

/** Named integer constants; shaders/chunks/common.glsl defines the same names and values. */
export const SPECULAR_VARIANT = { none: 'SPECULAR_NONE', phong: 'SPECULAR_PHONG', blinn: 'SPECULAR_BLINN' } as const;
export const SHADING_VARIANT = { flat: 'SHADING_FLAT', gouraud: 'SHADING_GOURAUD', phong: 'SHADING_PHONG' } as const;
/** shaders/chunks/lights.glsl defines the same names and values. */
export const TERMS_VARIANT = { all: 'TERMS_ALL', ambient: 'TERMS_AMBIENT', diffuse: 'TERMS_DIFFUSE', specular: 'TERMS_SPECULAR' } as const;

export function surfaceDefines(f: SurfaceFeatures): Defines {
  const { directional, point, spot } = f.lights;
  for (const n of [directional, point, spot]) {
    if (!Number.isInteger(n) || n < 0) throw new Error(`light counts are whole numbers ≥ 0, got ${n}`);
  }
  if (directional + point + spot > MAX_LIGHTS) throw new Error(`at most ${MAX_LIGHTS} lights`);
  // a view of one term compiles only that term: the others are left out like unused features
  const terms = f.terms ?? 'all';
  const ambient = f.ambient && (terms === 'all' || terms === 'ambient');
  const diffuse = f.diffuse && (terms === 'all' || terms === 'diffuse');
  const specular = terms === 'all' || terms === 'specular' ? f.specular : 'none';
  const d: Record<string, number | boolean | string> = {
    SHADING_FREQUENCY: SHADING_VARIANT[f.shading],
    SPECULAR_MODEL: SPECULAR_VARIANT[specular],
    USE_DIFFUSE: diffuse,
    NUM_DIR_LIGHTS: directional,
    NUM_POINT_LIGHTS: point,
    NUM_SPOT_LIGHTS: spot,
  };
  // the unrolled lights (lights.glsl expands each macro once with a constant index)
  const each = [...Array(directional).keys()].map((i) => `DIR_LIGHT(${i})`).concat([...Array(point).keys()].map((i) => `POINT_LIGHT(${i})`), [...Array(spot).keys()].map((i) => `SPOT_LIGHT(${i})`));
  if (each.length) d.EACH_LIGHT = each.join(' ');
  // leave out what cannot matter, so that equivalent scenes share one program
  if (ambient) d.USE_AMBIENT = 1;
  if (f.attenuation && point + spot > 0) d.USE_ATTENUATION = 1;
  if (!f.clampNdotL && diffuse) d.USE_SIGNED_LIGHT = 1;
  if (f.precision === 'mediump') d.USE_FP16 = 1;
  if (f.gamma) d.USE_GAMMA = 1;
  if (f.normalizedLobe && specular !== 'none') d.USE_NORMALIZED_LOBE = 1;
  if (f.robustLobe && specular !== 'none') d.USE_ROBUST_LOBE = 1;
  if (f.projection === 'orthographic' && specular !== 'none') d.USE_ORTHOGRAPHIC = 1;
  if (f.emission && terms === 'all') d.USE_EMISSION = 1;
  if (f.terms !== undefined) d.TERMS_MODEL = TERMS_VARIANT[f.terms];
  if (f.saturation) d.USE_SATURATION = 1;
  return d;
}
