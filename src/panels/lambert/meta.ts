import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'lambert',
  title: "Lambert's cosine law",
  summary: 'Why a surface tilted away from the light is darker: the beam spreads over 1/cos θ more area.',
  order: 10,
};
