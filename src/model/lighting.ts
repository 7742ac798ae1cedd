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
