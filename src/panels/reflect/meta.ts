import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'reflect',
  title: 'Deriving the reflection vector R',
  summary: 'R = 2N(N·L) − L in four steps (slides 68–72): drag L, tilt N, and see why N must be unit length.',
  order: 30,
};
