import type { Schema } from '../../params/schema.ts';

export const schema = [
  { name: 'theta', label: 'Light angle θ from the normal', type: 'number', unit: '°', min: -180, max: 180, default: 30, step: 0.5, help: 'angle between the surface normal and the direction toward the light' },
  { name: 'kd', label: 'Diffuse coefficient k_d', type: 'number', min: 0, max: 1, default: 0.8, step: 0.01 },
  { name: 'intensity', label: 'Light intensity I_light', type: 'number', min: 0, max: 2, default: 1, step: 0.01 },
  { name: 'light', label: 'Light colour', type: 'colour', default: [1, 1, 1] },
  { name: 'surface', label: 'Surface colour', type: 'colour', default: [1, 1, 1] },
  { name: 'clamp', label: 'Clamp: max(0, n·l)', type: 'boolean', default: true, help: 'off: light from behind the surface counts as negative, drawn in false colour' },
] as const satisfies Schema;
