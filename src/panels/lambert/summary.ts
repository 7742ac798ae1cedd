/** The panel's one line for the home page and its menu (apart from meta.ts: every route loads the metas, only its own panel's line). */
export const summary = 'Why a surface tilted away from the light is darker: the beam spreads over 1/cos θ more area.';
