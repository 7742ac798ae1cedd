/** The panel's one line for the home page and its menu (apart from meta.ts: every route loads the metas, only its own panel's line). */
export const summary = 'R = 2N(N·L) − L in four steps (slides 68–72): drag L, tilt N, and see why N must be unit length.';
