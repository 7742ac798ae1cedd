/** The panel's one line for the home page and its menu (apart from meta.ts: every route loads the metas, only its own panel's line). */
export const summary = 'Why shiny surfaces have a highlight: the (cos φ)^n falloff around the mirror direction, and Blinn’s halfway vector.';
