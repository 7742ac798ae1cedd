/**
 * The lecture's own sequence of named states, in slide order. Lecture mode (`#/lecture`) steps
 * through them; states of panels that do not exist in this build are left out, so a panel's
 * states may be listed here before its folder lands. Append new states anywhere: they are
 * sorted by slide (stable, so states of one slide keep the order written here).
 *
 * `query` follows the panel's URL schema (CONTRACT.md); it is the whole state (unlisted
 * parameters take their defaults).
 */
export interface LectureState {
  /** the slide of /work/shared/lecture/000_d4683b62620221a5.txt the state belongs to */
  slide: number;
  /** shown large in lecture mode */
  name: string;
  panel: string;
  query: string;
}

export const LECTURE_STATES: readonly LectureState[] = [
  // Lighting I: Lambert's cosine law (slides 54–57) and the colour of light (slide 79)
  { slide: 54, name: 'Lambert: light along the normal, 100 %', panel: 'lambert', query: 'theta=0&kd=1' },
  { slide: 55, name: 'Lambert: 30° gives 87 %', panel: 'lambert', query: 'theta=30&kd=1' },
  { slide: 55, name: 'Lambert: 60° gives 50 %', panel: 'lambert', query: 'theta=60&kd=1' },
  { slide: 55, name: 'Lambert: 85° gives 9 %', panel: 'lambert', query: 'theta=85&kd=1' },
  { slide: 57, name: 'Why only 0° to 90°? Beyond 90°, n·l < 0', panel: 'lambert', query: 'theta=120&kd=1&clamp=0' },
  { slide: 79, name: 'Red light on a green surface is black', panel: 'lambert', query: 'theta=0&kd=1&light=1,0,0&surface=0,1,0' },
];
