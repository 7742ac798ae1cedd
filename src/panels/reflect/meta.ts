import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'reflect',
  title: 'Deriving the reflection vector R',
  order: 30,
};
