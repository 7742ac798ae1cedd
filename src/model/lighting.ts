import { attenuation, spotFactor } from './lights.ts';
import { halfVector, specularLobe } from './phong.ts';
import { reflectVector } from './reflect.ts';
import { add, clamp, dot, length, mul, normalize, scale, sub, type Vec3 } from './vec.ts';

/** Which specular lobe a scene uses. */
export type SpecularModel = 'none' | 'phong' | 'blinn';

/** A surface's reflectances, per RGB channel, 0..1 (slide 79: "percentage reflected"). */
export interface Material {
  ka: Vec3;
  kd: Vec3;
  ks: Vec3;
  /** n_shiny ≥ 0 */
  shininess: number;
  emission: Vec3;
}

/**
 * One light of OpenGL's model (slides 41–47, 79–80). Every light emits an ambient, a diffuse
 * and a specular part. Positions and directions are in the space the shading happens in.
 */
export interface Light {
  kind: 'ambient' | 'directional' | 'point' | 'spot';
  ambient: Vec3;
  diffuse: Vec3;
  specular: Vec3;
  /** point and spot: the light's position */
  position: Vec3;
  /** directional: direction toward the light; spot: the spot's axis, from the light outward */
  direction: Vec3;
  /** attenuation 1 / (kq r² + kl r + kc) for point and spot lights */
  kc: number;
  kl: number;
  kq: number;
  /** spot cone half-angle in degrees, 0..90, 180 = none */
  cutoff: number;
  /** spot exponent, 0..128 */
  exponent: number;
}

export interface ShadeOptions {
  specular: SpecularModel;
  /** apply max(0, n·l); without it, light from behind subtracts (slide 57) */
  clampNdotL: boolean;
}

/** Per-light quantities at the shaded point, what the probe shows. */
export interface LightSample {
  l: Vec3;
  distance: number;
  attenuation: number;
  spot: number;
  nDotL: number;
  rDotV: number;
  nDotH: number;
  ambient: Vec3;
  diffuse: Vec3;
  specular: Vec3;
}

export interface ShadeResult {
  emission: Vec3;
  ambient: Vec3;
  diffuse: Vec3;
  specular: Vec3;
  /** the sum, before any clamping to the displayable range */
  total: Vec3;
  lights: LightSample[];
}

/**
 * The lecture's lighting model at one point (slide 73, with OpenGL's per-light components):
 *
 *   I = emission + Σ_i att_i · spot_i · (I_a,i k_a + I_d,i k_d max(0, n·l_i) + I_s,i k_s lobe_i)
 *
 * The slide writes k_s I_ambient for the ambient term; the ambient reflectance is k_a.
 * Colours multiply per channel (slide 79). Specular is masked by n·l > 0: a light below the
 * horizon gives no highlight. n and v are unit vectors; p is the shaded point.
 */
export function shade(p: Vec3, n: Vec3, v: Vec3, lights: readonly Light[], m: Material, o: ShadeOptions): ShadeResult {
  let ambient: Vec3 = [0, 0, 0];
  let diffuse: Vec3 = [0, 0, 0];
  let specular: Vec3 = [0, 0, 0];
  const samples: LightSample[] = [];
  for (const light of lights) {
    const s = sampleLight(p, n, v, light, m, o);
    samples.push(s);
    ambient = add(ambient, s.ambient);
    diffuse = add(diffuse, s.diffuse);
    specular = add(specular, s.specular);
  }
  const total = add(add(add(m.emission, ambient), diffuse), specular);
  return { emission: m.emission, ambient, diffuse, specular, total, lights: samples };
}

function sampleLight(p: Vec3, n: Vec3, v: Vec3, light: Light, m: Material, o: ShadeOptions): LightSample {
  const zero: Vec3 = [0, 0, 0];
  if (light.kind === 'ambient') {
    return { l: zero, distance: Infinity, attenuation: 1, spot: 1, nDotL: 0, rDotV: 0, nDotH: 0, ambient: mul(light.ambient, m.ka), diffuse: zero, specular: zero };
  }
  let l: Vec3;
  let distance = Infinity;
  let att = 1;
  let spot = 1;
  if (light.kind === 'directional') {
    l = normalize(light.direction);
  } else {
    const toLight = sub(light.position, p);
    distance = length(toLight);
    l = normalize(toLight);
    att = attenuation(distance, light.kq, light.kl, light.kc);
    if (light.kind === 'spot') {
      const axis = normalize(light.direction);
      spot = spotFactor(-dot(l, axis), light.cutoff, light.exponent);
    }
  }
  const nDotL = clamp(dot(n, l), -1, 1);
  const r = reflectVector(l, n);
  const rDotV = clamp(dot(r, v), -1, 1);
  const nDotH = clamp(dot(n, halfVector(l, v)), -1, 1);
  const k = att * spot;
  const cosTerm = o.clampNdotL ? Math.max(0, nDotL) : nDotL;
  let lobe = 0;
  if (o.specular !== 'none' && nDotL > 0) lobe = specularLobe(o.specular === 'phong' ? rDotV : nDotH, m.shininess);
  return {
    l,
    distance,
    attenuation: att,
    spot,
    nDotL,
    rDotV,
    nDotH,
    ambient: scale(mul(light.ambient, m.ka), k),
    diffuse: scale(mul(light.diffuse, m.kd), k * cosTerm),
    specular: scale(mul(light.specular, m.ks), k * lobe),
  };
}

/** Which terms a view shows (the panel's `terms` parameter); 'all' is the total. */
export type Terms = 'all' | 'ambient' | 'diffuse' | 'specular';

/**
 * The value a view shows for a terms selection: the total (emission included), or one term on
 * its own (emission belongs to none of the three terms, so it shows only in the total).
 */
export function selectTerms(s: ShadeResult, terms: Terms): Vec3 {
  switch (terms) {
    case 'all':
      return s.total;
    case 'ambient':
      return s.ambient;
    case 'diffuse':
      return s.diffuse;
    case 'specular':
      return s.specular;
  }
}

/** Saturation view: just above 1 is magenta, 1 or more above is yellow, mixed in between. */
export const SATURATION_LOW: Vec3 = [1, 0, 1];
export const SATURATION_HIGH: Vec3 = [1, 1, 0];

/**
 * The saturation false-colour view of a lighting value c (before clamping): where any channel
 * exceeds 1 the framebuffer would clamp it, and the pixel is marked in false colour by how far
 * the largest channel overshoots; elsewhere it is shown as its grey level (r + g + b) / 3 so that
 * the marks stand out. Matches the USE_SATURATION branch of shaders/chunks/lights.glsl.
 */
export function saturationColour(c: Vec3): Vec3 {
  const over = Math.max(c[0], c[1], c[2]);
  if (over > 1) {
    const t = Math.min(over - 1, 1);
    return [SATURATION_LOW[0] + (SATURATION_HIGH[0] - SATURATION_LOW[0]) * t, SATURATION_LOW[1] + (SATURATION_HIGH[1] - SATURATION_LOW[1]) * t, SATURATION_LOW[2] + (SATURATION_HIGH[2] - SATURATION_LOW[2]) * t];
  }
  const g = (c[0] + c[1] + c[2]) / 3;
  return [g, g, g];
}

/** A named material of the classic OpenGL table. */
export interface MaterialPreset {
  ka: Vec3;
  kd: Vec3;
  ks: Vec3;
  /** GL_SHININESS, 0..128 */
  shininess: number;
}

/**
 * The classic OpenGL material table: Table 7, "Parameters for Common Materials", in section 10.8
 * "Choosing Material Properties" of T. McReynolds and D. Blythe, Advanced Graphics Programming
 * Techniques Using OpenGL, SIGGRAPH '99 course notes (also their book Advanced Graphics
 * Programming Using OpenGL, 2005). Values as published (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR rgb;
 * GL_SHININESS in OpenGL's 0..128). The table has no emission: all are 0. Alpha is left out.
 */
export const MATERIAL_PRESETS = {
  brass: { ka: [0.329412, 0.223529, 0.027451], kd: [0.780392, 0.568627, 0.113725], ks: [0.992157, 0.941176, 0.807843], shininess: 27.8974 },
  bronze: { ka: [0.2125, 0.1275, 0.054], kd: [0.714, 0.4284, 0.18144], ks: [0.393548, 0.271906, 0.166721], shininess: 25.6 },
  polished_bronze: { ka: [0.25, 0.148, 0.06475], kd: [0.4, 0.2368, 0.1036], ks: [0.774597, 0.458561, 0.200621], shininess: 76.8 },
  chrome: { ka: [0.25, 0.25, 0.25], kd: [0.4, 0.4, 0.4], ks: [0.774597, 0.774597, 0.774597], shininess: 76.8 },
  copper: { ka: [0.19125, 0.0735, 0.0225], kd: [0.7038, 0.27048, 0.0828], ks: [0.256777, 0.137622, 0.086014], shininess: 12.8 },
  polished_copper: { ka: [0.2295, 0.08825, 0.0275], kd: [0.5508, 0.2118, 0.066], ks: [0.580594, 0.223257, 0.0695701], shininess: 51.2 },
  gold: { ka: [0.24725, 0.1995, 0.0745], kd: [0.75164, 0.60648, 0.22648], ks: [0.628281, 0.555802, 0.366065], shininess: 51.2 },
  polished_gold: { ka: [0.24725, 0.2245, 0.0645], kd: [0.34615, 0.3143, 0.0903], ks: [0.797357, 0.723991, 0.208006], shininess: 83.2 },
  pewter: { ka: [0.105882, 0.058824, 0.113725], kd: [0.427451, 0.470588, 0.541176], ks: [0.333333, 0.333333, 0.521569], shininess: 9.84615 },
  silver: { ka: [0.19225, 0.19225, 0.19225], kd: [0.50754, 0.50754, 0.50754], ks: [0.508273, 0.508273, 0.508273], shininess: 51.2 },
  polished_silver: { ka: [0.23125, 0.23125, 0.23125], kd: [0.2775, 0.2775, 0.2775], ks: [0.773911, 0.773911, 0.773911], shininess: 89.6 },
  emerald: { ka: [0.0215, 0.1745, 0.0215], kd: [0.07568, 0.61424, 0.07568], ks: [0.633, 0.727811, 0.633], shininess: 76.8 },
  jade: { ka: [0.135, 0.2225, 0.1575], kd: [0.54, 0.89, 0.63], ks: [0.316228, 0.316228, 0.316228], shininess: 12.8 },
  obsidian: { ka: [0.05375, 0.05, 0.06625], kd: [0.18275, 0.17, 0.22525], ks: [0.332741, 0.328634, 0.346435], shininess: 38.4 },
  pearl: { ka: [0.25, 0.20725, 0.20725], kd: [1.0, 0.829, 0.829], ks: [0.296648, 0.296648, 0.296648], shininess: 11.264 },
  ruby: { ka: [0.1745, 0.01175, 0.01175], kd: [0.61424, 0.04136, 0.04136], ks: [0.727811, 0.626959, 0.626959], shininess: 76.8 },
  turquoise: { ka: [0.1, 0.18725, 0.1745], kd: [0.396, 0.74151, 0.69102], ks: [0.297254, 0.30829, 0.306678], shininess: 12.8 },
  black_plastic: { ka: [0.0, 0.0, 0.0], kd: [0.01, 0.01, 0.01], ks: [0.5, 0.5, 0.5], shininess: 32 },
  black_rubber: { ka: [0.02, 0.02, 0.02], kd: [0.01, 0.01, 0.01], ks: [0.4, 0.4, 0.4], shininess: 10 },
} as const satisfies Record<string, MaterialPreset>;

export type MaterialPresetName = keyof typeof MATERIAL_PRESETS;
