import type { Schema } from '../../params/schema.ts';

export const schema = [
  { name: 'theta', label: 'Light angle θ from the normal', type: 'number', unit: '°', min: -89, max: 89, default: 40, step: 0.5, help: 'angle from N to L, counter-clockwise' },
  { name: 'ntilt', label: 'Normal tilt τ from +y', type: 'number', unit: '°', min: -45, max: 45, default: 0, step: 0.5, help: 'N = nlen · (−sin τ, cos τ), counter-clockwise from straight up' },
  { name: 'nlen', label: 'Length of N, |N|', type: 'number', min: 0.1, max: 3, default: 1, step: 0.01, help: 'the formula assumes 1: any other length gives a wrong R (always normalise)' },
  { name: 'step', label: 'Derivation step', type: 'integer', min: 1, max: 4, default: 4, help: '1: P = N cos θ; 2: P = N(N·L); 3: 2P = R + L; 4: R = 2N(N·L) − L' },
  { name: 'n', label: 'Shininess n_shiny (3D view)', type: 'number', min: 0, max: 1000, default: 20, scale: 'log', logMin: 0.1, help: 'exponent of the Phong lobe (v·r)^n in the 3D view' },
] as const satisfies Schema;
