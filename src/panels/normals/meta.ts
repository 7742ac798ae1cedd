import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'normals',
  title: 'Computing and specifying normals',
  order: 70,
};
