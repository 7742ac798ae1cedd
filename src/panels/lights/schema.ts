import { MATERIAL_PRESETS, type MaterialPresetName } from '../../model/lighting.ts';
import type { ParamValues, Schema } from '../../params/schema.ts';

/** The lights: 0 … 7. */
export const LIGHT_INDICES = [0, 1, 2, 3, 4, 5, 6, 7] as const;
export type LightIndex = (typeof LIGHT_INDICES)[number];
export const MAX_LIGHTS = LIGHT_INDICES.length;
export const LIGHT_TYPES = ['ambient', 'directional', 'point', 'spot'] as const;
export type LightType = (typeof LIGHT_TYPES)[number];
export const PRESET_NAMES = ['custom', ...(Object.keys(MATERIAL_PRESETS) as MaterialPresetName[])] as const;

export type LightPrefix = '' | `l${Exclude<LightIndex, 0>}_`;

/** Light 0's parameters have no prefix, light k ≥ 1's the prefix `l<k>_`. */
export function lightPrefix(k: LightIndex): LightPrefix {
  return k === 0 ? '' : `l${k}_`;
}

/** The per-light parameter names, without prefix. */
export const LIGHT_FIELDS = ['type', 'pos', 'dir', 'color', 'ambient', 'diffuse', 'specular', 'kc', 'kl', 'kq', 'cutoff', 'exponent'] as const;
export type LightField = (typeof LIGHT_FIELDS)[number];

interface LightDefault {
  type: LightType;
  pos: readonly [number, number, number];
  dir: readonly [number, number, number];
  color: readonly [number, number, number];
}

/** Light 0: a white point light up and to the right; light 1: a dim ambient light; 2..7 spares. */
const LIGHT_DEFAULTS: readonly LightDefault[] = [
  { type: 'point', pos: [2, 2, 3], dir: [0, 0, -1], color: [1, 1, 1] },
  { type: 'ambient', pos: [-2, 2, 3], dir: [0, 0, -1], color: [0.25, 0.25, 0.25] },
  { type: 'point', pos: [-3, 1, 2], dir: [0, 0, -1], color: [0.4, 0.4, 1] },
  { type: 'point', pos: [0, -3, 2], dir: [0, 0, -1], color: [1, 0.4, 0.4] },
  { type: 'spot', pos: [0, 3, 2], dir: [0, -3, -2], color: [1, 1, 0.6] },
  { type: 'directional', pos: [-1, 0, 1], dir: [0, 0, -1], color: [0.4, 1, 0.4] },
  { type: 'point', pos: [3, -2, -1], dir: [0, 0, -1], color: [1, 0.6, 0] },
  { type: 'directional', pos: [0, 1, -1], dir: [0, 0, -1], color: [0.6, 0, 1] },
];

/** What each light type uses: an ambient light has no position, only a spot has a cone. */
export const FIELDS_OF: Record<LightType, ReadonlySet<LightField>> = {
  ambient: new Set(['type', 'color']),
  directional: new Set(['type', 'pos', 'color', 'ambient', 'diffuse', 'specular']),
  point: new Set(['type', 'pos', 'color', 'ambient', 'diffuse', 'specular', 'kc', 'kl', 'kq']),
  spot: new Set(LIGHT_FIELDS),
};

/** Light k's parameters; their names are typed (`${LightPrefix}cutoff`), so the values of all eight lights are. */
function lightParams(k: LightIndex) {
  const p = lightPrefix(k);
  const d = LIGHT_DEFAULTS[k]!;
  const who = `Light ${k}`;
  // a light that is off, or a field its type does not use, has no control on screen
  const uses = (field: LightField) => (v: ParamValues): boolean => k < Number(v.lights) && (FIELDS_OF[v[`${p}type`] as LightType] ?? FIELDS_OF.spot).has(field);
  const fields = [
    { name: `${p}type`, label: `${who}: type`, type: 'enum', options: LIGHT_TYPES, default: d.type, help: 'ambient (no direction), directional (w = 0), point (w = 1), spot (point + direction + cutoff)' },
    { name: `${p}pos`, label: `${who}: position (directional: direction toward the light)`, type: 'vector', size: 3, min: -10, max: 10, default: d.pos, help: 'GL_POSITION x,y,z; w = 0 for a directional light, whose position is the direction toward it' },
    { name: `${p}dir`, label: `${who}: spot direction`, type: 'vector', size: 3, min: -10, max: 10, default: d.dir, help: 'GL_SPOT_DIRECTION: the spot’s axis, from the light outward' },
    { name: `${p}color`, label: `${who}: colour`, type: 'colour', default: d.color },
    { name: `${p}ambient`, label: `${who}: ambient part (× colour)`, type: 'number', min: 0, max: 1, default: 0, step: 0.01, help: 'GL_AMBIENT = this × colour (an ambient light uses its colour)' },
    { name: `${p}diffuse`, label: `${who}: diffuse part (× colour)`, type: 'number', min: 0, max: 1, default: 1, step: 0.01, help: 'GL_DIFFUSE = this × colour' },
    { name: `${p}specular`, label: `${who}: specular part (× colour)`, type: 'number', min: 0, max: 1, default: 1, step: 0.01, help: 'GL_SPECULAR = this × colour' },
    { name: `${p}kc`, label: `${who}: constant attenuation k_c (slide 77’s c)`, type: 'number', min: 0, max: 10, default: 1, step: 0.01, help: '1 / (k_q r² + k_l r + k_c), slide 77’s 1 / (a r² + b r + c): a = k_q, b = k_l, c = k_c; all ≥ 0, not all zero' },
    { name: `${p}kl`, label: `${who}: linear attenuation k_l (slide 77’s b)`, type: 'number', min: 0, max: 10, default: 0, step: 0.01 },
    { name: `${p}kq`, label: `${who}: quadratic attenuation k_q (slide 77’s a)`, type: 'number', min: 0, max: 10, default: 0, step: 0.01 },
    { name: `${p}cutoff`, label: `${who}: spot cutoff`, type: 'number', unit: '°', min: 0, max: 180, default: k === 4 ? 30 : 180, step: 0.5, help: 'cone half-angle 0..90, or 180 for no cone' },
    { name: `${p}exponent`, label: `${who}: spot exponent`, type: 'number', min: 0, max: 128, default: k === 4 ? 8 : 0, step: 0.5, help: 'cos^e of the angle from the axis; 0 is uniform inside the cone' },
  ] as const;
  return fields.map((f) => ({ ...f, when: uses(f.name.slice(p.length) as LightField) }));
}

export const schema = [
  { name: 'lights', label: 'Number of lights', type: 'integer', min: 1, max: MAX_LIGHTS, default: 2, help: 'lights 0 … n−1 are on; the shader is compiled for exactly these' },
  ...LIGHT_INDICES.flatMap(lightParams),
  { name: 'preset', label: 'Material preset', type: 'enum', options: PRESET_NAMES, default: 'custom', help: 'classic OpenGL materials (McReynolds & Blythe); custom: k_a, k_d, k_s, shininess as set' },
  { name: 'ka', label: 'Material ambient k_a', type: 'colour', default: [0.7, 0.45, 0.2] },
  { name: 'kd', label: 'Material diffuse k_d', type: 'colour', default: [0.8, 0.5, 0.25] },
  { name: 'ks', label: 'Material specular k_s', type: 'colour', default: [0.6, 0.6, 0.6] },
  { name: 'shininess', label: 'Shininess n_shiny', type: 'number', min: 0, max: 128, default: 32, step: 0.1, help: 'GL_SHININESS, 0..128' },
  { name: 'emission', label: 'Material emission', type: 'colour', default: [0, 0, 0], help: 'GL_EMISSION: light the surface gives off itself' },
  { name: 'model', label: 'Specular model', type: 'enum', options: ['blinn', 'phong'], default: 'blinn', help: 'blinn: (n·h)^n as OpenGL’s fixed pipeline; phong: (r·v)^n as slide 68' },
  { name: 'space', label: 'Lights live in', type: 'enum', options: ['world', 'camera'], default: 'world', help: 'world: fixed to the scene; camera: eye coordinates (the eye at 0,0,0 looking down −z), attached to the eye: pos 0,0,0 is a headlight' },
  { name: 'eye', label: 'Eye position (world)', type: 'vector', size: 3, min: -20, max: 20, default: [0, 0, 5], help: 'the camera looks from here at the sphere’s centre; drag the view to orbit' },
  { name: 'terms', label: 'Show terms', type: 'enum', options: ['all', 'ambient', 'diffuse', 'specular'], default: 'all' },
  { name: 'saturation', label: 'Mark clamped pixels (false colour)', type: 'boolean', default: false, help: 'magenta to yellow where the sum exceeds 1 and the framebuffer clamps it' },
  { name: 'probe', label: 'Probe point (x,y in the view, 0..1)', type: 'vector', size: 2, min: 0, max: 1, default: [0.4, 0.4], help: 'click the view to probe a pixel' },
] as const satisfies Schema;
