import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'accuracy',
  title: 'Error against run time',
  order: 90,
};
