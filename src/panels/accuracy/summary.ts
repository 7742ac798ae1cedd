/** The panel's one line for the home page and its menu (apart from meta.ts: every route loads the metas, only its own panel's line). */
export const summary = 'Flat, Gouraud and Phong shading at every tessellation, measured against an exact sphere: what each millisecond buys.';
