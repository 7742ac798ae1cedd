import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'lights',
  title: 'Light sources and materials',
  summary: 'OpenGL’s lighting model made visible: ambient, directional, point and spot lights, falloff, materials, and the GL calls behind the picture.',
  order: 50,
};
