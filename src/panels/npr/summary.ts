/** The panel's one line for the home page and its menu (apart from meta.ts: every route loads the metas, only its own panel's line). */
export const summary = 'Non-photorealistic shading (slides 105–106): Gooch’s cool-to-warm tones, and the edges a technical illustrator draws, found by two dot products per edge.';
