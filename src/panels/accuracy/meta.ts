import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'accuracy',
  title: 'Error against run time',
  summary: 'Flat, Gouraud and Phong shading at every tessellation, measured against an exact sphere: what each millisecond buys.',
  order: 90,
};
