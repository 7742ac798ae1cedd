/** The panel's one line for the home page and its menu (apart from meta.ts: every route loads the metas, only its own panel's line). */
export const summary = 'Write shade(n, l, v) in GLSL: the lab draws your sphere beside its own, checks it pixel by pixel against the formula, and says where it differs.';
