import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'lights',
  title: 'Light sources and materials',
  order: 50,
};
