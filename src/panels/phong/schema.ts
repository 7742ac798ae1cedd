import type { Schema } from '../../params/schema.ts';

/** compare=n: the exponents of slide 67's "Phong examples", left to right. */
export const COMPARED_N = [1, 5, 10, 30, 100] as const;
/** the panel's own sphere view (and its readouts, diagram and plots) shows this one */
export const MAIN_COMPARED_N = 10;

export const schema = [
  { name: 'n', label: 'Shininess n_shiny', type: 'number', min: 0, max: 1e6, default: 10, scale: 'log', logMin: 1, sliderMax: 1000, help: 'exponent of the lobe (cos φ)^n: larger is a tighter, shinier highlight. The slider runs 1..1000 (slide 66’s 1..100 over two thirds of it); type up to 10⁶ in the box', when: (v) => v.compare !== 'n' },
  { name: 'compare', label: 'Compare side by side', type: 'enum', options: ['none', 'n'], default: 'none', help: `n: spheres for n = ${COMPARED_N.join(', ')} in one row (slide 67), the same light, viewer and coefficients` },
  { name: 'phi', label: 'Viewer angle φ from r', type: 'number', unit: '°', min: -90, max: 90, default: 10, step: 0.1, help: 'angle between v and the mirror direction r, in the plane of incidence' },
  { name: 'theta', label: 'Light angle θ from the normal', type: 'number', unit: '°', min: 0, max: 90, default: 45, step: 0.5, help: 'angle of incidence of l' },
  { name: 'model', label: 'Specular model', type: 'enum', options: ['phong', 'blinn'], default: 'phong', help: 'phong: (r·v)^n; blinn: (n·h)^n with the halfway vector h' },
  { name: 'ka', label: 'Ambient coefficient k_a', type: 'number', min: 0, max: 1, default: 0.1, step: 0.01 },
  { name: 'kd', label: 'Diffuse coefficient k_d', type: 'number', min: 0, max: 1, default: 0.5, step: 0.01 },
  { name: 'ks', label: 'Specular coefficient k_s', type: 'number', min: 0, max: 1, default: 0.5, step: 0.01 },
  { name: 'normalized', label: 'Energy-normalised lobe', type: 'boolean', default: false, help: 'scale the lobe by (n+2)/2π (Phong) or (n+8)/8π (Blinn-Phong)' },
  { name: 'precision', label: 'GPU precision', type: 'enum', options: ['highp', 'mediump'], default: 'highp', help: 'mediump rounds every step to a half float, as a phone GPU would' },
  { name: 'lobe', label: 'Lobe evaluation in the shader', type: 'enum', options: ['auto', 'pow', 'robust'], default: 'auto', help: 'pow: exp2(n·log2 c); robust: 1 − c from a cross product and log1p; auto: robust for n ≥ 4096' },
  { name: 'magnify', label: 'Magnify the view on the highlight', type: 'number', unit: '×', min: 1, max: 1000, default: 1, scale: 'log', logMin: 1, help: 'zoom the sphere view onto the highlight: at n = 10⁶ it is smaller than a pixel' },
  { name: 'logy', label: 'Logarithmic y axis', type: 'boolean', default: false },
  { name: 'zoom', label: 'Zoom the falloff plot on the peak', type: 'boolean', default: false },
] as const satisfies Schema;
