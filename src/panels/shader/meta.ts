import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'shader',
  title: 'Write the shading yourself',
  summary: 'Write shade(n, l, v) in GLSL: the lab draws your sphere beside its own, checks it pixel by pixel against the formula, and says where it differs.',
  order: 90,
};
