import type { Schema } from '../../params/schema.ts';
import { MESH_IDS, METHODS } from './model.ts';

export const schema = [
  { name: 'model', label: 'Lighting model', type: 'enum', options: ['lambert', 'phong', 'blinn'], default: 'phong', help: 'lambert: diffuse only; phong: + k_s (r·v)^n; blinn: + k_s (n·h)^n' },
  { name: 'n', label: 'Shininess n', type: 'number', min: 1, max: 256, default: 32, scale: 'log', logMin: 1, help: 'the specular exponent n_shiny', when: (v) => v.model !== 'lambert' },
  { name: 'light', label: 'Light direction θ', type: 'number', unit: '°', min: -80, max: 80, default: 30, step: 1, help: 'angle of the light from the view axis, toward the right (30° above the horizon)' },
  { name: 'size', label: 'Render size', type: 'integer', unit: 'px', min: 32, max: 512, default: 256, step: 1, help: 'width and height of the measured images' },
  { name: 'metric', label: 'Error measure on the plot', type: 'enum', options: ['rmse', 'max', 'p99'], default: 'rmse', help: 'root mean square, largest, or 99th percentile of the interior error' },
  { name: 'method', label: 'Selected shading method', type: 'enum', options: METHODS, default: 'phong', help: 'the point whose error image and readouts are shown' },
  { name: 'mesh', label: 'Selected tessellation', type: 'enum', options: MESH_IDS, default: 'uv64', help: 'uvN: UV sphere of N segments (N/2 stacks); icoK: icosphere of level K' },
] as const satisfies Schema;
