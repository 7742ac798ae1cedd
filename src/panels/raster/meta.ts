import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'raster',
  title: 'Rasterisation and interpolation',
  summary: 'Which pixels a triangle covers, barycentric coordinates as area ratios, and why interpolated colours swim under perspective.',
  order: 2,
};
