import type { PanelMeta } from '../../shell/panel.ts';

export const meta: PanelMeta = {
  id: 'normals',
  title: 'Computing and specifying normals',
  summary: 'Computing and specifying normals (slides 107–111): a triangle’s normal from the cross product of two edges, which side is up, OpenGL’s “last normal specified”, and facet against averaged normals on the teapot.',
  order: 70,
};
