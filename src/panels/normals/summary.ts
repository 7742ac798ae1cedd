/** The panel's one line for the home page and its menu (apart from meta.ts: every route loads the metas, only its own panel's line). */
export const summary = 'Computing and specifying normals (slides 107–111): a triangle’s normal from the cross product of two edges, which side is up, OpenGL’s “last normal specified”, and facet against averaged normals on the teapot.';
