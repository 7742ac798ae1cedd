import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'mach',
  title: 'Flat, Gouraud and Phong shading, and Mach bands',
  summary: 'Where lighting is computed (per polygon, per vertex, per pixel) shows in the picture: facets, Mach bands, lost highlights, swimming colours.',
  order: 50,
};
