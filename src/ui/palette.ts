/**
 * Colour-vision-safe palette for plots and vectors: Okabe & Ito, "Color Universal Design"
 * (2008), https://jfly.uni-koeln.de/color/. Distinguishable with protan, deutan and tritan
 * vision; pair colour with a second cue (dash, label, shape) wherever meaning depends on it.
 * The same values are the CSS custom properties --c-* in src/style.css.
 */
export const PALETTE = {
  black: '#000000',
  orange: '#e69f00',
  skyBlue: '#56b4e9',
  bluishGreen: '#009e73',
  yellow: '#f0e442',
  blue: '#0072b2',
  vermillion: '#d55e00',
  reddishPurple: '#cc79a7',
} as const;

/** Roles the lab's diagrams use, mapped once onto the palette. */
export const ROLE_COLOURS = {
  /** toward the light: l, light sources, beams */
  light: PALETTE.orange,
  /** the surface normal n */
  normal: PALETTE.bluishGreen,
  /** toward the eye: v */
  view: PALETTE.blue,
  /** the mirror direction r, the half vector h */
  reflect: PALETTE.reddishPurple,
  /** a curve being plotted */
  curve: PALETTE.blue,
  /** a measured or highlighted quantity */
  mark: PALETTE.vermillion,
} as const;
