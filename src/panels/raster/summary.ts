/** The panel's one line for the home page and its menu (apart from meta.ts: every route loads the metas, only its own panel's line). */
export const summary = 'Which pixels a triangle covers, barycentric coordinates as area ratios, and why interpolated colours swim under perspective.';
