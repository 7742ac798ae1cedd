import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'shader',
  title: 'Write the shading yourself',
  order: 90,
};
