import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'colour',
  title: 'Colour models and the monitor',
  order: 5,
};
