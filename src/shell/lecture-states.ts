import { highlightInView } from '../panels/phong/model.ts';
import type { WhereAnswer } from './where.ts';

/**
 * The lecture's own sequence of named states, in slide order. Lecture mode (`#/lecture`) steps
 * through them; states of panels that do not exist in this build are left out, so a panel's
 * states may be listed here before its folder lands. Keep the list in slide order (a test checks
 * it); states of one slide keep the order written here.
 *
 * `query` follows the panel's URL schema (CONTRACT.md); it is the whole state (unlisted
 * parameters take their defaults).
 */
/**
 * A question asked before a state's answer is drawn (clicker keys 1–5 pick, Enter or → reveals).
 * The step's own `query` is the "before" picture; `reveal` is the answer state of the same panel,
 * so the answer can be checked on screen.
 */
export interface LectureQuestion {
  text: string;
  /** 2 to 5; none (`[]`) for a question answered by a click on a view (`where`) */
  choices: string[];
  /** index into choices; −1 with `where` */
  correct: number;
  /** "click where …": the answer is this place on one of the panel's views (where.ts) */
  where?: WhereAnswer;
  /** the explanation shown after the reveal */
  answer: string;
  /** the answer state's query, for the same panel */
  reveal: string;
}

export interface LectureState {
  /** the slide of /work/shared/lecture/000_d4683b62620221a5.txt the state belongs to */
  slide: number;
  /** shown large in lecture mode */
  name: string;
  panel: string;
  /** the state shown; with a question, the state before the answer */
  query: string;
  question?: LectureQuestion;
}

/** A Blinn-Phong shade() that passes the shader panel's check (tests/browser/shader.test.ts has the same). */
const BLINN_CODE = 'float NoL = dot(n, l);\nvec3 h = normalize(l + v);\nfloat s = NoL > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;\nreturn u_light * (u_kd * max(NoL, 0.0) + u_ks * s);';

export const LECTURE_STATES: readonly LectureState[] = [
  // in slide order: rasterisation (13–16), colour and the monitor (23–27), light sources (43–47),
  // Lambert (54–57), specular and Phong (59–75), the reflection vector (68–72), the full model
  // (73), falloff (76–77), OpenGL's model (79–80), shading (85–101), non-photorealistic shading
  // (105–106), computing and specifying normals (107–111). Slides 86–87 use #/mach's point light
  // and perspective eye; 100 its T-junction panel; 102–104 (Shutterbug) its loaded teapot.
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
  {
    slide: 55,
    name: 'Lambert: the light at 60° from the normal. How bright?',
    panel: 'lambert',
    query: 'theta=30&kd=1',
    question: {
      text: 'At 30° the surface gets 87 %. The light turns on to 60° from the normal: how bright is it now?',
      choices: ['33 %: brightness falls linearly with the angle', '50 %', '71 %', '87 %: the same as at 30°'],
      correct: 1,
      answer: 'I = k_d I_light cos θ, and cos 60° = 0.5: half as bright. The cosine falls slowly near the normal and fast near grazing, not linearly (slide 55).',
      reveal: 'theta=60&kd=1',
    },
  },
  { slide: 55, name: 'Lambert: 85° gives 9 %', panel: 'lambert', query: 'theta=85&kd=1' },
  { slide: 57, name: 'Why only 0° to 90°? Beyond 90°, n·l < 0', panel: 'lambert', query: 'theta=120&kd=1&clamp=0' },
  { slide: 59, name: 'Specular: a highlight on a shiny sphere', panel: 'phong', query: 'n=10&theta=30&phi=0' },
  {
    slide: 65,
    name: '(cos φ)^n: the viewer moves, the light stays. What does the highlight do?',
    panel: 'phong',
    query: 'n=10&theta=45&phi=0',
    question: {
      text: 'The light stays where it is; the eye moves 25° away from the mirror direction r. The highlight…',
      choices: ['stays as bright: it depends on the light alone', 'dims: I_specular goes as (cos φ)^n, φ between r and the eye', 'gets brighter'],
      correct: 1,
      answer: 'The specular term k_s I_light (cos φ)^n depends on φ, the angle between the mirror direction r and the eye: the highlight moves with the viewer (slides 59, 65). See (cos φ)^n in the readouts.',
      reveal: 'n=10&theta=45&phi=25',
    },
  },
  {
    slide: 65,
    name: 'Specular: the eye moves 60° around the sphere. Where will the highlight be?',
    panel: 'phong',
    query: 'n=30&theta=20&phi=0',
    question: {
      text: 'The light is fixed to the sphere. The eye moves 60° further around it, away from the light (φ: 0° → 60°). Click where the highlight will be.',
      choices: [],
      correct: -1,
      // 0.9: the phong view's SPHERE_FILL (a unit test pins them together)
      where: { view: 'sphere', at: highlightInView(20, 60, 0.9), near: 0.1, label: 'the highlight', unit: { size: 0.9, name: 'the sphere’s radius' } },
      answer: 'The highlight sits where the normal bisects l and v, (2θ + φ)/2 from the view axis: 20° → 50°. It moves half as far as the eye turns. It does not stay where it was on the screen, and it is not painted on the surface: the point that shone is now 80° from the view axis, near the rim (slides 59, 65).',
      reveal: 'n=30&theta=20&phi=60',
    },
  },
  { slide: 66, name: 'n_shiny = 1: a broad, dull lobe', panel: 'phong', query: 'n=1' },
  { slide: 66, name: 'n_shiny = 10', panel: 'phong', query: 'n=10' },
  {
    slide: 66,
    name: 'Double n_shiny from 10 to 20: how much narrower is the highlight?',
    panel: 'phong',
    query: 'n=10',
    question: {
      text: 'n_shiny goes from 10 to 20. The highlight’s width (its half-maximum angle) becomes…',
      choices: ['half as wide', 'about 0.71 × as wide', 'the same width, only dimmer', 'a quarter as wide'],
      correct: 1,
      answer: '(cos φ)^n = ½ at φ ≈ √(2 ln 2 / n): the width goes as 1/√n, so doubling n narrows it by 1/√2 ≈ 0.71 (21.1° → 15.0°; see the half-maximum angle readout). Halving the width takes four times n (slide 66).',
      reveal: 'n=20',
    },
  },
  { slide: 66, name: 'n_shiny = 100: a small, sharp highlight', panel: 'phong', query: 'n=100' },
  { slide: 67, name: 'Phong examples: n = 1, 5, 10, 30, 100 side by side', panel: 'phong', query: 'compare=n' },
  { slide: 69, name: 'R, step 1: P = N cos θ, the projection of L onto N', panel: 'reflect', query: 'theta=40&step=1' },
  { slide: 71, name: 'R, step 2: P = N(N·L), since |N| = |L| = 1', panel: 'reflect', query: 'theta=40&step=2' },
  { slide: 72, name: 'R, step 3: 2P = R + L', panel: 'reflect', query: 'theta=40&step=3' },
  { slide: 72, name: 'R = 2N(N·L) − L', panel: 'reflect', query: 'theta=40&step=4' },
  {
    slide: 72,
    name: 'Does R = 2N(N·L) − L care how long N is?',
    panel: 'reflect',
    query: 'theta=40&step=4',
    question: {
      text: 'N is left un-normalised, |N| = 1.5. What does R = 2N(N·L) − L give?',
      choices: ['the same R: only N’s direction matters', 'a wrong R, pointing away from the mirror direction', 'the right direction, only 1.5 × longer'],
      correct: 1,
      answer: 'N appears twice, so R = 2|N|² n(n·L) − L = 4.5 n(n·L) − L: neither the mirror direction nor unit length. Always normalise N (slide 72); see R in the readouts.',
      reveal: 'theta=40&step=4&nlen=1.5',
    },
  },
  { slide: 73, name: 'The full Phong model, term by term, with the numbers in', panel: 'lights', query: 'model=phong' },
  {
    slide: 75,
    name: 'Blinn-Phong with the same n: is the highlight the same?',
    panel: 'phong',
    query: 'model=phong&n=40',
    question: {
      text: 'Switch from Phong (r·v) to Blinn-Phong (n·h) and keep n_shiny = 40. The highlight becomes…',
      choices: ['exactly the same', 'wider: the angle between n and h is about half the angle between r and v', 'narrower'],
      correct: 1,
      answer: 'h lies halfway between l and v, so n·h is closer to 1 than r·v: the same n gives a broader highlight (about 4 n matches Phong; see the readouts). h must be normalised, h = (l + v)/|l + v| (slide 75).',
      reveal: 'model=blinn&n=40',
    },
  },
  { slide: 75, name: 'Blinn-Phong: the halfway vector h', panel: 'phong', query: 'model=blinn&n=40' },
  {
    slide: 75,
    name: 'Blinn-Phong in a shader: the slide’s h = (l + v)/2',
    panel: 'shader',
    query: `task=blinn&code=${encodeURIComponent(BLINN_CODE)}`,
    question: {
      text: 'This Blinn-Phong shader passes the check. Write the slide’s h = (l + v)/2 instead of normalize(l + v): the check says…',
      choices: ['pass: halving keeps h’s direction, and that is all that matters', 'fail: |h| < 1, so n·h and the highlight come out too small', 'a compile error'],
      correct: 1,
      answer: '|l + v|/2 = cos(½∠(l, v)) is less than 1 unless l = v, so (n·h)^n shrinks and the highlight dims: h must be normalised, h/|h| (slide 75). The check names the mistake.',
      reveal: `task=blinn&code=${encodeURIComponent(BLINN_CODE.replace('normalize(l + v)', '(l + v) / 2.0'))}`,
    },
  },
  { slide: 76, name: 'Quadratic falloff with distance: the inverse square law', panel: 'lights', query: 'lights=1&type=point&pos=2,2,3&kc=0&kl=0&kq=0.1' },
  { slide: 77, name: 'OpenGL’s attenuation 1 / (a r² + b r + c): a = k_q, b = k_l, c = k_c', panel: 'lights', query: 'lights=1&type=point&pos=2,2,3&kc=0.5&kl=0.2&kq=0.05' },
  {
    slide: 77,
    name: 'Attenuation: a point light twice as far away',
    panel: 'lights',
    query: 'lights=1&type=point&pos=0,0,3&kc=0&kq=1&specular=0&probe=0.5,0.5',
    question: {
      text: 'A point light with quadratic falloff (k_c = 0, k_q = 1) moves back to twice its distance from the probed point. The attenuation there becomes…',
      choices: ['the same: a light is as bright at any distance', 'half', 'a quarter: 1/(k_q d²)', 'an eighth'],
      correct: 2,
      answer: 'I_in = I_0 / (a r² + b r + c): with only the quadratic term, twice the distance gives a quarter of the light (slide 77). The probe table shows the distance and the attenuation.',
      reveal: 'lights=1&type=point&pos=0,0,5&kc=0&kq=1&specular=0&probe=0.5,0.5',
    },
  },
  {
    slide: 79,
    name: 'Red light on a green surface: what colour?',
    panel: 'lambert',
    query: 'theta=0&kd=1&light=1,0,0',
    question: {
      text: 'A red light (1, 0, 0) falls on a green surface (0, 1, 0). The surface looks…',
      choices: ['yellow: red and green mix', 'black', 'red', 'green'],
      correct: 1,
      answer: 'OpenGL multiplies the components: (1, 0, 0) × (0, 1, 0) = (0, 0, 0). A green surface reflects no red light, so it is black (slide 79).',
      reveal: 'theta=0&kd=1&light=1,0,0&surface=0,1,0',
    },
  },
  { slide: 80, name: 'OpenGL materials: brass', panel: 'lights', query: 'preset=brass' },
  {
    slide: 84,
    name: 'A directional light on a flat facet',
    panel: 'mach',
    query: 'shading=phong&model=lambert',
    question: {
      text: 'A directional light shines on a flat polygon. Across the facet, the diffuse brightness…',
      choices: ['varies smoothly, as on the curved surface', 'is constant', 'is brightest at the facet’s centre'],
      correct: 1,
      answer: 'A facet has one normal and a directional light one direction, so n·l, and the diffuse colour, is the same everywhere on it (slide 84): flat shading computes it once per polygon.',
      reveal: 'shading=flat&model=lambert',
    },
  },
  { slide: 85, name: 'Flat shading: one colour per polygon', panel: 'mach', query: 'shading=flat' },
  {
    slide: 86,
    name: 'Near light: n·l varies across each facet, yet flat shading paints one colour',
    panel: 'mach',
    query: 'mesh=cube&shading=flat&model=lambert&light=point&light_dist=1.5&turn=-30',
    question: {
      text: 'The cube really is faceted, and a point light sits close to it. Is flat shading (one lighting per face) right for it?',
      choices: ['yes: a flat face has one normal, so one colour is exact', 'no: the direction to the light changes across the face, so n·l does too', 'only with Gouraud shading'],
      correct: 1,
      answer: 'The face has one normal n, but l points from each point of it to the light, so n·l = h/d falls off away from the light’s foot: the readouts give its range over the marked face. Lit once per polygon, the face is wrong everywhere but at the point it was lit (slide 86).',
      reveal: 'mesh=cube&shading=phong&normals=facet&model=lambert&light=point&light_dist=1.5&turn=-30',
    },
  },
  { slide: 86, name: 'Near eye: v varies across each facet, so the highlight does too', panel: 'mach', query: 'mesh=cube&shading=flat&camera=perspective&eye_dist=1.8&turn=-30&n=10' },
  { slide: 87, name: 'Still faceted: every pixel lit, with its facet’s normal', panel: 'mach', query: 'shading=phong&normals=facet&light=point&light_dist=2.5&camera=perspective&eye_dist=3&turn=15' },
  { slide: 88, name: 'Vertex normals averaged from the facets', panel: 'mach', query: 'shading=phong&normals=average&shownormals=vertex' },
  { slide: 88, name: 'Vertex normals from the sphere itself (analytic)', panel: 'mach', query: 'shading=phong&normals=analytic&shownormals=vertex' },
  { slide: 89, name: 'Gouraud shading: lighting at the vertices', panel: 'mach', query: 'shading=gouraud' },
  {
    slide: 90,
    name: 'Gouraud: turn the sphere 15°',
    panel: 'mach',
    query: 'shading=gouraud',
    question: {
      text: 'The Gouraud-shaded sphere turns 15°, so that the highlight falls between vertices. The highlight…',
      choices: ['moves along, unchanged', 'dims or vanishes', 'gets sharper'],
      correct: 1,
      answer: 'Gouraud computes the lighting only at the vertices and interpolates colours: a highlight between vertices is never computed, so it is lost (slide 90).',
      reveal: 'shading=gouraud&turn=15',
    },
  },
  {
    slide: 91,
    name: 'Bands along the Gouraud edges: are they in the pixels?',
    panel: 'mach',
    query: 'shading=gouraud&wire=1',
    question: {
      text: 'You see lighter and darker bands along the polygon edges. In the pixel values, the bands are…',
      choices: ['there: Gouraud brightens the edges', 'not there: the intensity is continuous, only its slope changes', 'rounding errors of 8-bit colour'],
      correct: 1,
      answer: 'The profile along a row is continuous with kinks at the edges; the eye’s lateral inhibition exaggerates the change of slope into bands (Mach bands, slide 91). The profile figure shows the pixels.',
      reveal: 'shading=gouraud&wire=1&focus=bands',
    },
  },
  { slide: 93, name: 'Affine interpolation under perspective: the stripes bend', panel: 'mach', query: 'interp=affine&pan=0.5' },
  { slide: 94, name: 'Perspective-correct interpolation: “hardly ever done” in 2005, on every GPU now', panel: 'mach', query: 'interp=perspective&pan=0.5' },
  { slide: 95, name: 'Phong shading keeps the highlight', panel: 'mach', query: 'shading=phong&turn=15' },
  { slide: 95, name: 'Turned 15°: flat | Gouraud | Phong, only Phong keeps the highlight', panel: 'mach', query: 'compare=shading&turn=15' },
  {
    slide: 95,
    name: 'Phong shading, Phong lighting: the same thing?',
    panel: 'mach',
    query: 'shading=phong&turn=15',
    question: {
      text: 'Keep Phong shading but light with Lambert only (no specular term). That is…',
      choices: ['impossible: Phong shading is Phong’s specular model', 'fine: Phong shading interpolates normals and lights each pixel, with any lighting model', 'the same as Gouraud shading'],
      correct: 1,
      answer: 'Phong shading (per-pixel normals) and Phong lighting ((cos φ)^n) are different ideas by the same man: here the sphere is shaded per pixel with Lambert lighting, smooth and without a highlight (slide 95).',
      reveal: 'shading=phong&model=lambert&turn=15',
    },
  },
  {
    slide: 98,
    name: 'Silhouette of a coarse sphere, Phong-shaded: is it round?',
    panel: 'mach',
    query: 'shading=flat&slices=8&stacks=4',
    question: {
      text: 'An 8-sided sphere goes from flat to Phong shading. Its silhouette becomes…',
      choices: ['round: Phong shading smooths everything', 'no rounder: still a polygon', 'round only with Gouraud shading'],
      correct: 1,
      answer: 'Shading changes the colours inside the polygons, not their geometry: the outline stays polygonal whatever the shading (slide 98). Only more polygons round it.',
      reveal: 'shading=phong&slices=8&stacks=4',
    },
  },
  { slide: 99, name: 'Orientation: the same vertex colours, split along different diagonals', panel: 'mach', query: 'shading=gouraud' },
  { slide: 100, name: 'T-junction: Gouraud colours crack along the shared edge', panel: 'mach', query: 'mesh=tjunction&normals=analytic&wire=1' },
  { slide: 101, name: 'Shading models summary: flat | Gouraud | Phong side by side', panel: 'mach', query: 'compare=shading' },
  { slide: 101, name: 'Error against run time: which shading wins where', panel: 'accuracy', query: '' },
  { slide: 102, name: 'Shutterbug: the teapot, flat shading', panel: 'mach', query: 'mesh=teapot&shading=flat' },
  { slide: 103, name: 'Shutterbug: the teapot, Gouraud shading', panel: 'mach', query: 'mesh=teapot&shading=gouraud' },
  { slide: 104, name: 'Shutterbug: the teapot, Phong shading', panel: 'mach', query: 'mesh=teapot&shading=phong' },
  { slide: 105, name: 'Cool-to-warm: k_w = (1 + n·l)/2 blends cool into warm', panel: 'npr', query: 'theta=45&silhouette=0&crease=0&boundary=0' },
  {
    slide: 105,
    name: 'Cool-to-warm, light from behind: Lambert goes black, and Gooch?',
    panel: 'npr',
    query: 'theta=120&style=lambert&silhouette=0',
    question: {
      text: 'The light is behind the sphere (θ = 120°); with Lambert its unlit side is black. With cool-to-warm shading that side is…',
      choices: ['black too: no light, no colour', 'shaded in cool tones that still show the shape', 'outlined only'],
      correct: 1,
      answer: 'k_w = (1 + n·l)/2 runs from 0 to 1 over the whole sphere, not clamped at n·l = 0: the side away from the light gets the cool colour and keeps its shading (slide 105).',
      reveal: 'theta=120&silhouette=0',
    },
  },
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
