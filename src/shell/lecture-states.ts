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
  // in slide order: rasterisation (13–16), colour and the monitor (23–27), light sources (43–47),
  // Lambert (54–57), specular and Phong (59–75), the reflection vector (68–72), the full model
  // (73), falloff (76–77), OpenGL's model (79–80), shading (85–101), non-photorealistic shading
  // (105–106), computing and specifying normals (107–111). Slides 86–87 (flat shading with a
  // point light or a perspective eye) have no state: #/mach has one directional light and an
  // orthographic camera.
  { slide: 13, name: 'Bilinear interpolation: along two edges, then along the scanline', panel: 'raster', query: 'p=10.5,8.25' },
  { slide: 14, name: 'Barycentric coordinates: inside, all three ≥ 0', panel: 'raster', query: 'p=11,7.5' },
  { slide: 14, name: 'Outside the triangle: one coordinate is negative', panel: 'raster', query: 'p=19,12' },
  { slide: 15, name: 'p at a vertex: α = 1, β = γ = 0', panel: 'raster', query: 'p=3.25,2.5' },
  { slide: 16, name: 'α, β, γ as area ratios of the sub-triangles', panel: 'raster', query: 'p=12,6' },
  { slide: 23, name: 'The RGB cube: a colour is three amounts', panel: 'colour', query: 'rgb=0.9,0.55,0.15' },
  { slide: 24, name: 'Additive and subtractive: yellow light is blue ink left out', panel: 'colour', query: 'rgb=1,1,0' },
  { slide: 25, name: 'HSV: hue is an angle on the hexcone', panel: 'colour', query: 'rgb=0.2,0.5,0.9' },
  { slide: 26, name: 'YIQ: pure green is much lighter than red, red than blue', panel: 'colour', query: 'rgb=0,1,0' },
  { slide: 27, name: 'The monitor: a = 0.5 shows at a^2.2 = 22 %', panel: 'colour', query: 'monitor_gamma=2.2&a=0.5' },
  { slide: 27, name: 'A steeper monitor: γ = 3', panel: 'colour', query: 'monitor_gamma=3&a=0.5' },
  { slide: 44, name: 'Ambient light only: no shape, no direction', panel: 'lights', query: 'lights=1&type=ambient' },
  { slide: 45, name: 'Directional and ambient light: a diffuse surface, so the viewer does not matter', panel: 'lights', query: 'lights=2&type=directional&pos=1,1,1&ambient=0&l1_type=ambient&l1_color=0.25,0.25,0.25&ks=0,0,0' },
  { slide: 46, name: 'Point and ambient light', panel: 'lights', query: 'lights=2&type=point&pos=1.2,1.2,1.8&ambient=0&kq=0.05&l1_type=ambient&l1_color=0.25,0.25,0.25' },
  { slide: 47, name: 'Lights fixed to the world: the eye moves, the lit side stays (see the outside view)', panel: 'lights', query: 'lights=1&type=point&pos=2,2,3&space=world&eye=4,1,3' },
  { slide: 47, name: 'Lights attached to the camera, like car headlights: they move with the eye', panel: 'lights', query: 'lights=1&type=point&pos=2,2,3&space=camera&eye=4,1,3' },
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
  { slide: 73, name: 'The full Phong model, term by term, with the numbers in', panel: 'lights', query: 'model=phong' },
  { slide: 75, name: 'Blinn-Phong: the halfway vector h', panel: 'phong', query: 'model=blinn&n=40' },
  { slide: 76, name: 'Quadratic falloff with distance: the inverse square law', panel: 'lights', query: 'lights=1&type=point&pos=2,2,3&kc=0&kl=0&kq=0.1' },
  { slide: 77, name: 'OpenGL’s attenuation 1 / (a r² + b r + c): a = k_q, b = k_l, c = k_c', panel: 'lights', query: 'lights=1&type=point&pos=2,2,3&kc=0.5&kl=0.2&kq=0.05' },
  { slide: 79, name: 'Red light on a green surface is black', panel: 'lambert', query: 'theta=0&kd=1&light=1,0,0&surface=0,1,0' },
  { slide: 80, name: 'OpenGL materials: brass', panel: 'lights', query: 'preset=brass' },
  { slide: 85, name: 'Flat shading: one colour per polygon', panel: 'mach', query: 'shading=flat' },
  { slide: 88, name: 'Vertex normals averaged from the facets', panel: 'mach', query: 'shading=phong&normals=average&shownormals=vertex' },
  { slide: 88, name: 'Vertex normals from the sphere itself (analytic)', panel: 'mach', query: 'shading=phong&normals=analytic&shownormals=vertex' },
  { slide: 89, name: 'Gouraud shading: lighting at the vertices', panel: 'mach', query: 'shading=gouraud' },
  { slide: 90, name: 'Gouraud loses the highlight between vertices', panel: 'mach', query: 'shading=gouraud&turn=15' },
  { slide: 91, name: 'Mach bands: the eye sees the slope change', panel: 'mach', query: 'shading=gouraud&wire=1&focus=bands' },
  { slide: 93, name: 'Affine interpolation under perspective: the stripes bend', panel: 'mach', query: 'interp=affine&pan=0.5' },
  { slide: 94, name: 'Perspective-correct interpolation: “hardly ever done” in 2005, what every GPU does now', panel: 'mach', query: 'interp=perspective&pan=0.5' },
  { slide: 95, name: 'Phong shading keeps the highlight', panel: 'mach', query: 'shading=phong&turn=15' },
  { slide: 95, name: 'Turned 15°: flat | Gouraud | Phong, only Phong keeps the highlight', panel: 'mach', query: 'compare=shading&turn=15' },
  { slide: 98, name: 'Silhouettes stay polygonal, whatever the shading', panel: 'mach', query: 'shading=phong&slices=8&stacks=4' },
  { slide: 99, name: 'Orientation: the same vertex colours, split along different diagonals', panel: 'mach', query: 'shading=gouraud' },
  { slide: 101, name: 'Shading models summary: flat | Gouraud | Phong side by side', panel: 'mach', query: 'compare=shading' },
  { slide: 101, name: 'Error against run time: which shading wins where', panel: 'accuracy', query: '' },
  { slide: 105, name: 'Cool-to-warm: k_w = (1 + n·l)/2 blends cool into warm', panel: 'npr', query: 'theta=45&silhouette=0&crease=0&boundary=0' },
  { slide: 105, name: 'Cool-to-warm keeps the shape where Lambert goes black', panel: 'npr', query: 'theta=120&style=lambert&silhouette=0' },
  { slide: 105, name: 'Cool-to-warm, light from behind: the far side still has shape', panel: 'npr', query: 'theta=120' },
  { slide: 106, name: 'Silhouettes and creases on the teapot', panel: 'npr', query: 'model=teapot&theta=45' },
  { slide: 106, name: 'A cube: six silhouette edges, twelve creases, no diagonals', panel: 'npr', query: 'model=cube&camera=orthographic&turn=30&tilt=20&line_width=3' },
  { slide: 106, name: 'Edge-on faces: “≤ 0” marks all their edges', panel: 'npr', query: 'model=cube&camera=orthographic&turn=0&tilt=0&crease=0&line_width=3' },
  { slide: 107, name: 'Per-vertex normals from the facets: facet against averaged on the teapot', panel: 'normals', query: 'model=teapot&crease=180' },
  { slide: 109, name: 'Three points form two vectors; their cross product is the normal', panel: 'normals', query: '' },
  { slide: 110, name: 'Which side is up? Clockwise order flips the normal, and culling drops it', panel: 'normals', query: 'winding=cw' },
  { slide: 111, name: 'Per-vertex normals: each glVertex3f takes the last glNormal3f', panel: 'normals', query: 'spec=vertex' },
  { slide: 111, name: 'Per-face normals: one glNormal3f for the whole triangle', panel: 'normals', query: 'spec=face' },
];
