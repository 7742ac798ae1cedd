/** The panel's one line for the home page and its menu (apart from meta.ts: every route loads the metas, only its own panel's line). */
export const summary = 'The RGB cube, CMY, HSV and YIQ; metamers and gamuts in CIE xy; and the monitor’s gamma, with the Lambert sphere shown raw and corrected.';
