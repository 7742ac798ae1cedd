import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'colour',
  title: 'Colour models and the monitor',
  summary: 'The RGB cube, CMY, HSV and YIQ; metamers and gamuts in CIE xy; and the monitor’s gamma, with the Lambert sphere shown raw and corrected.',
  order: 5,
};
