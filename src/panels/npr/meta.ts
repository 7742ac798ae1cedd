import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'npr',
  title: 'Cool-to-warm shading, silhouettes and creases',
  order: 60,
};
