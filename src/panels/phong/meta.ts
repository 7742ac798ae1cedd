import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'phong',
  title: 'Phong and Blinn-Phong specular',
  summary: 'Why shiny surfaces have a highlight: the (cos φ)^n falloff around the mirror direction, and Blinn’s halfway vector.',
  order: 20,
};
