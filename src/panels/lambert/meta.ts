import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'lambert',
  title: "Lambert's cosine law",
  order: 10,
};
