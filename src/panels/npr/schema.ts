import type { ParamValues, Schema } from '../../params/schema.ts';

const gooch = (v: ParamValues): boolean => v.style === 'gooch';
const lecture = (v: ParamValues): boolean => gooch(v) && v.gooch === 'lecture';
const paper = (v: ParamValues): boolean => gooch(v) && v.gooch === 'paper';
const orbit = (v: ParamValues): boolean => v.model !== 'sphere';

export const schema = [
  { name: 'theta', label: 'Light angle θ from the view axis', type: 'number', unit: '°', min: -180, max: 180, default: 45, step: 0.5, help: 'the light turns in the x–z plane: 0 = from the eye, 90 = from the right, 180 = from behind' },
  { name: 'style', label: 'Shading', type: 'enum', options: ['gooch', 'lambert', 'phong'], default: 'gooch', help: 'cool-to-warm, or the realistic models to compare: diffuse only, or diffuse plus a Phong highlight' },
  { name: 'model', label: 'Model', type: 'enum', options: ['sphere', 'cube', 'teapot', 'bunny', 'tube'], default: 'sphere', help: 'sphere: orthographic, centred; the Utah teapot and the Stanford bunny are loaded when chosen; tube: an open cylinder' },
  { name: 'gooch', label: 'Cool and warm colours from', type: 'enum', options: ['lecture', 'paper'], default: 'lecture', help: 'lecture: c_c and c_w as given (slide 105); paper: k_cool = k_blue + α k_d, k_warm = k_yellow + β k_d (Gooch et al. 1998)', when: gooch },
  { name: 'cool', label: 'Cool colour c_c', type: 'colour', default: [0.1, 0.25, 0.75], when: lecture },
  { name: 'warm', label: 'Warm colour c_w', type: 'colour', default: [0.95, 0.75, 0.2], when: lecture },
  // defaults: the values of the paper's own figures, b = y = 0.4, α = 0.2, β = 0.6 (Gooch, Gooch,
  // Shirley, Cohen, SIGGRAPH 1998, section 4.2; the paper says the exact values are not crucial)
  { name: 'b', label: 'Blue tone b: k_blue = (0, 0, b)', type: 'number', min: 0, max: 1, default: 0.4, step: 0.01, when: paper },
  { name: 'y', label: 'Yellow tone y: k_yellow = (y, y, 0)', type: 'number', min: 0, max: 1, default: 0.4, step: 0.01, when: paper },
  { name: 'alpha', label: 'α: share of k_d in the cool colour', type: 'number', min: 0, max: 1, default: 0.2, step: 0.01, when: paper },
  { name: 'beta', label: 'β: share of k_d in the warm colour', type: 'number', min: 0, max: 1, default: 0.6, step: 0.01, when: paper },
  { name: 'surface', label: 'Surface colour k_d', type: 'colour', default: [0.75, 0.1, 0.1], when: (v) => !gooch(v) || v.gooch === 'paper' },
  { name: 'silhouette', label: 'Draw silhouettes: (e·n₀)(e·n₁) ≤ 0', type: 'boolean', default: true },
  { name: 'crease', label: 'Draw creases: n₀·n₁ ≤ cos(crease angle)', type: 'boolean', default: true },
  { name: 'boundary', label: 'Draw boundary edges (one face)', type: 'boolean', default: true },
  { name: 'crease_angle', label: 'Crease angle', type: 'number', unit: '°', min: 0, max: 180, default: 60, step: 1, help: 'an edge whose faces turn by at least this much is a crease; the shading normals split there too' },
  { name: 'line_width', label: 'Line width', type: 'number', unit: 'px', min: 1, max: 8, default: 2, step: 0.5, help: 'edges are drawn as screen-space quads: WebGL lines are one pixel wide' },
  { name: 'camera', label: 'Camera', type: 'enum', options: ['perspective', 'orthographic'], default: 'perspective', when: orbit },
  { name: 'turn', label: 'Turn (about the vertical axis)', type: 'number', unit: '°', min: -180, max: 180, default: 30, step: 0.5, when: orbit },
  { name: 'tilt', label: 'Tilt (toward the viewer)', type: 'number', unit: '°', min: -90, max: 90, default: 20, step: 0.5, when: orbit },
  { name: 'probe', label: 'Probe point (x,y in the view, 0..1)', type: 'vector', size: 2, min: 0, max: 1, default: [0.5, 0.5], help: 'click the view to probe a pixel' },
] as const satisfies Schema;
