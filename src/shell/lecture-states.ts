/**
 * The lecture's own sequence of named states, in slide order. Lecture mode (`#/lecture`) steps
 * through them; states of panels that do not exist in this build are left out, so a panel's
 * states may be listed here before its folder lands. Keep the list in slide order (a test checks
 * it); states of one slide keep the order written here.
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
  // in slide order: light sources (43–47), Lambert (54–57), specular and Phong (59–75),
  // the reflection vector (68–72), OpenGL's model (79–80), shading (85–101)
  { slide: 44, name: 'Ambient light only: no shape, no direction', panel: 'lights', query: 'lights=1&type=ambient' },
  { slide: 45, name: 'Directional and ambient light: a diffuse surface, so the viewer does not matter', panel: 'lights', query: 'lights=2&type=directional&pos=1,1,1&ambient=0&l1_type=ambient&l1_color=0.25,0.25,0.25&ks=0,0,0' },
  { slide: 46, name: 'Point and ambient light', panel: 'lights', query: 'lights=2&type=point&pos=1.2,1.2,1.8&ambient=0&kq=0.05&l1_type=ambient&l1_color=0.25,0.25,0.25' },
  { slide: 54, name: 'Lambert: light along the normal, 100 %', panel: 'lambert', query: 'theta=0&kd=1' },
  { slide: 55, name: 'Lambert: 30° gives 87 %', panel: 'lambert', query: 'theta=30&kd=1' },
  { slide: 55, name: 'Lambert: 60° gives 50 %', panel: 'lambert', query: 'theta=60&kd=1' },
  { slide: 55, name: 'Lambert: 85° gives 9 %', panel: 'lambert', query: 'theta=85&kd=1' },
  { slide: 57, name: 'Why only 0° to 90°? Beyond 90°, n·l < 0', panel: 'lambert', query: 'theta=120&kd=1&clamp=0' },
  { slide: 59, name: 'Specular: a highlight on a shiny sphere', panel: 'phong', query: 'n=10&theta=30&phi=0' },
  { slide: 66, name: 'n_shiny = 1: a broad, dull lobe', panel: 'phong', query: 'n=1' },
  { slide: 66, name: 'n_shiny = 10', panel: 'phong', query: 'n=10' },
  { slide: 66, name: 'n_shiny = 100: a small, sharp highlight', panel: 'phong', query: 'n=100' },
  { slide: 67, name: 'Phong examples: n = 1, 5, 10, 30, 100 side by side', panel: 'phong', query: 'compare=n' },
  { slide: 69, name: 'R, step 1: P = N cos θ, the projection of L onto N', panel: 'reflect', query: 'theta=40&step=1' },
  { slide: 71, name: 'R, step 2: P = N(N·L), since |N| = |L| = 1', panel: 'reflect', query: 'theta=40&step=2' },
  { slide: 72, name: 'R, step 3: 2P = R + L', panel: 'reflect', query: 'theta=40&step=3' },
  { slide: 72, name: 'R = 2N(N·L) − L', panel: 'reflect', query: 'theta=40&step=4' },
  { slide: 72, name: 'Always normalise: |N| = 1.5 gives a wrong R', panel: 'reflect', query: 'theta=40&step=4&nlen=1.5' },
  { slide: 75, name: 'Blinn-Phong: the halfway vector h', panel: 'phong', query: 'model=blinn&n=40' },
  { slide: 79, name: 'Red light on a green surface is black', panel: 'lambert', query: 'theta=0&kd=1&light=1,0,0&surface=0,1,0' },
  { slide: 80, name: 'OpenGL materials: brass', panel: 'lights', query: 'preset=brass' },
  { slide: 85, name: 'Flat shading: one colour per polygon', panel: 'mach', query: 'shading=flat' },
  { slide: 89, name: 'Gouraud shading: lighting at the vertices', panel: 'mach', query: 'shading=gouraud' },
  { slide: 90, name: 'Gouraud loses the highlight between vertices', panel: 'mach', query: 'shading=gouraud&turn=15' },
  { slide: 91, name: 'Mach bands: the eye sees the slope change', panel: 'mach', query: 'shading=gouraud&wire=1&focus=bands' },
  { slide: 95, name: 'Phong shading keeps the highlight', panel: 'mach', query: 'shading=phong&turn=15' },
  { slide: 95, name: 'Turned 15°: flat | Gouraud | Phong, only Phong keeps the highlight', panel: 'mach', query: 'compare=shading&turn=15' },
  { slide: 101, name: 'Shading models summary: flat | Gouraud | Phong side by side', panel: 'mach', query: 'compare=shading' },
  { slide: 101, name: 'Error against run time: which shading wins where', panel: 'accuracy', query: '' },
];
