import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'npr',
  title: 'Cool-to-warm shading, silhouettes and creases',
  summary: 'Non-photorealistic shading (slides 105–106): Gooch’s cool-to-warm tones, and the edges a technical illustrator draws, found by two dot products per edge.',
  order: 60,
};
