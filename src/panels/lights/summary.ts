/** The panel's one line for the home page and its menu (apart from meta.ts: every route loads the metas, only its own panel's line). */
export const summary = 'OpenGL’s lighting model made visible: ambient, directional, point and spot lights, falloff, materials, and the GL calls behind the picture.';
