import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'raster',
  title: 'Rasterisation and interpolation',
  order: 2,
};
