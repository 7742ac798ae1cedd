import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'phong',
  title: 'Phong and Blinn-Phong specular',
  order: 20,
};
