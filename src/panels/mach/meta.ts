import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'mach',
  title: 'Flat, Gouraud and Phong shading, and Mach bands',
  order: 50,
};
