import { provideChunks } from '../../gl/sources.ts';
import type { GLView } from '../../gl/view.ts';
import { SURFACE_SHADERS } from '../surface-shaders.ts';
/** The Mach-band panel's own programs (beyond the lit surface), with the chunks they include. */
import MACH_SHADERS from 'virtual:glsl/programs/lines.vert,programs/lines.frag,programs/fullscreen.vert,programs/stimulus.frag,programs/plane.vert,programs/plane.frag,programs/vcolour.vert,programs/vcolour.frag';
import { triangleCount } from '../../mesh/mesh.ts';
import { lateralInhibition } from '../../model/mach.ts';
import { Plot } from '../../plot/plot.ts';
import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h } from '../../ui/dom.ts';
import { Animation } from '../../ui/motion.ts';
import { formatNumber } from '../../ui/format.ts';
import { readoutList } from '../../ui/readout.ts';
import './mach.css';
import type { MeshData } from '../../mesh/mesh.ts';
import { tJunctionPanel, tJunctionVertex } from '../../mesh/tjunction.ts';
import type { Vec3 } from '../../model/vec.ts';
import { loadModel } from '../model-files.ts';
import { buildMesh, isLoadedModel, meshKey, normalsUsed, stateOf, type MachState, type MachValues } from './model.ts';
import { facetSpread, pickPixel, tJunctionStep } from './probe.ts';
import type { ShadingFrequency } from './shaded.ts';
import { analyseProfile, rowCrossings, rowPixel } from './profile.ts';
import { meshCamera, meshLighting, MeshScene, meshTilt, PlaneScene, QuadScene, StimulusScene } from './scene.ts';
import { schema } from './schema.ts';
import { summary } from './summary.ts';

const MESH_DEPS = ['compare', 'focus', 'shading', 'model', 'mesh', 'slices', 'stacks', 'subdiv', 'normals', 'crease', 'n', 'light', 'light_dist', 'camera', 'eye_dist', 'turn', 'row', 'wire', 'shownormals', 'gamma', 'size'];
const MESH_NAMES: Record<string, string> = { uvsphere: 'UV sphere', icosphere: 'icosphere', cube: 'cube', cylinder: 'cylinder', teapot: 'teapot', bunny: 'bunny', tjunction: 'T-junction panel' };
const STIMULUS_DEPS = ['focus', 'sigma_c', 'sigma_s', 'inhibit', 'size'];
const PLANE_DEPS = ['interp', 'pan', 'size'];
/** Turning speed while playing, degrees per second; `turn` is set once per degree (the address follows at most a second behind). */
const TURN_SPEED = 10;

/** compare=shading: the row's views, left to right; the main view (the panel's own) draws Gouraud. */
const COMPARED: ReadonlyArray<{ shading: ShadingFrequency; caption: string }> = [
  { shading: 'flat', caption: 'Flat: lit once per polygon' },
  { shading: 'gouraud', caption: 'Gouraud: lit at the vertices, colours interpolated' },
  { shading: 'phong', caption: 'Phong: normals interpolated, lit at every pixel' },
];
const MAIN_COMPARED: ShadingFrequency = 'gouraud';

/** Which figure carries the lesson: the mesh view, the row of three, or the Mach-band stimulus. */
type Arrangement = 'mesh' | 'compare' | 'bands';
function arrangementOf(s: MachState): Arrangement {
  return s.focus === 'bands' ? 'bands' : s.compare === 'shading' ? 'compare' : 'mesh';
}

function group(title: string): HTMLElement {
  return h('div', { class: 'mach-group' }, h('h2', { text: title }));
}

function mount(host: PanelHost<MachValues>): PanelInstance<MachValues> {
  provideChunks(SURFACE_SHADERS);
  provideChunks(MACH_SHADERS);

  // 1. the shaded mesh and its row profile. The mesh view sits in a row that compare=shading
  // fills with two more views (made the first time it is asked for, and kept)
  const meshRow = h('div', { class: 'mach-mesh-row' });
  const meshView = host.view('mesh', 'Shaded mesh', { parent: meshRow });
  host.figure(meshRow, { primary: true }); // marks the mesh view's canvas
  meshView.element.classList.add('mach-view-mesh');
  const g1 = host.figure(group('The profile of one pixel row of the shaded mesh'));
  const meshScene = new MeshScene();
  meshView.setScene(meshScene);
  const rowLine = h('div', { class: 'mach-row-line', 'aria-hidden': 'true' });
  const rowHandle = h('div', { class: 'mach-row-handle', tabindex: 0, role: 'slider', 'aria-label': 'Profile row (drag, or use the arrow keys)', 'aria-valuemin': 0, 'aria-valuemax': 1 });
  // the slow turn, played and paused by its button: a degree at a time
  let acc = 0;
  const turning = new Animation(
    'the turn',
    (dt) => {
      acc += dt * TURN_SPEED;
      if (acc < 1) return;
      const whole = Math.floor(acc);
      acc -= whole;
      let turn = host.values().turn + whole;
      if (turn > 180) turn -= 360;
      host.set({ turn: Math.round(turn * 10) / 10 });
    },
    { play: '▶ Turn the mesh', pause: '❚❚ Pause' },
  );
  turning.button.classList.add('mach-play');
  const meshCaption = h('figcaption');
  // the pixel whose facet the n·l and v readouts describe: the middle of the profile row
  const probeMark = h('div', { class: 'mach-probe', 'aria-hidden': 'true' });
  const mainLabel = h('figcaption', { class: 'mach-compare-label', text: COMPARED.find((c) => c.shading === MAIN_COMPARED)!.caption, hidden: true });
  meshView.element.append(rowLine, rowHandle, probeMark, mainLabel, h('div', { class: 'mach-tools' }, turning.button), meshCaption);
  /** the row's other views, by shading, once compare=shading has been on */
  const compared = new Map<ShadingFrequency, { view: GLView; scene: MeshScene }>();
  const comparedViews = (): Array<{ view: GLView; scene: MeshScene }> => {
    if (!compared.size) {
      for (const c of COMPARED) {
        if (c.shading === MAIN_COMPARED) continue;
        const view = host.view(`mesh-${c.shading}`, `Shaded mesh, ${c.shading} shading`, { parent: meshRow });
        view.element.append(h('figcaption', { class: 'mach-compare-label', text: c.caption }));
        const scene = new MeshScene(false);
        view.setScene(scene);
        compared.set(c.shading, { view, scene });
      }
      // left to right in COMPARED's order, the main view in its place
      for (const c of COMPARED) meshRow.append(c.shading === MAIN_COMPARED ? meshView.element : compared.get(c.shading)!.view.element);
    }
    return [...compared.values()];
  };

  const profilePlot = new Plot({ name: 'profile', title: 'Intensity along the row, read back from the framebuffer', width: 460, height: 220, x: { domain: [0, 360], label: 'x (pixels)' }, y: { domain: [0, 255], label: 'level (0–255)', ticks: [0, 64, 128, 192, 255] } });
  const slopePlot = new Plot({ name: 'slope', title: 'First difference of the row: the slope, levels per pixel', width: 460, height: 200, x: { domain: [0, 360], label: 'x (pixels)' }, y: { domain: [-4, 4], label: 'levels / pixel' } });
  slopePlot.hline('zero', 0);
  g1.append(h('figure', { class: 'plot-figure' }, profilePlot.element, slopePlot.element, h('figcaption', { text: 'Dashed: where the row crosses a polygon edge. Gouraud: straight pieces whose slope jumps at the edges — where the eye sees Mach bands. Flat: steps. Phong: no jumps.' })));

  // 2. the Mach-band stimulus and its plots: with focus=bands, the primary figure (one row of
  // two squares, the stimulus and the plots)
  const g2 = host.figure(group('Mach bands: what is drawn, and what the eye reports'));
  const bands = h('div', { class: 'mach-bands' });
  g2.append(bands);
  const stimView = host.view('stimulus', 'Mach-band stimulus: a staircase of greys above, a ramp below', { parent: bands });
  stimView.element.classList.add('mach-stimulus');
  const stimScene = new StimulusScene();
  stimView.setScene(stimScene);
  stimView.element.append(h('figcaption', { text: 'Each band is one uniform grey and the ramp is exactly linear (the plots below are read back from these pixels). The light and dark lines at the steps and the ramp’s knees are made by your eye.' }));
  const perceivedPlot = new Plot({ name: 'perceived', title: 'What the eye reports: difference-of-Gaussians lateral inhibition of the drawn rows', width: 480, height: 200, x: { domain: [0, 480], label: 'x (pixels)' }, y: { domain: [0, 255], label: 'reported level', ticks: [0, 64, 128, 192, 255] } });
  const drawnPlot = new Plot({ name: 'drawn', title: 'What is drawn: the rows read back from the framebuffer', width: 480, height: 200, x: { domain: [0, 480], label: 'x (pixels)' }, y: { domain: [0, 255], label: 'level (0–255)', ticks: [0, 64, 128, 192, 255] } });
  const dogCaption = h('figcaption');
  bands.append(h('figure', { class: 'plot-figure' }, perceivedPlot.element, drawnPlot.element, dogCaption));

  // 3. perspective and interpolation; orientation
  const g3 = host.figure(group('Interpolation in screen space: perspective, and the orientation of the triangles'));
  const planeView = host.view('plane', 'A plane at a grazing angle');
  planeView.element.classList.add('mach-plane');
  const planeCaption = h('figcaption');
  planeView.element.append(planeCaption);
  g3.append(planeView.element);
  const planeScene = new PlaneScene();
  planeView.setScene(planeScene);
  const quadView = host.view('quads', 'Two quads with the same vertex colours, split along different diagonals');
  quadView.element.classList.add('mach-quads');
  quadView.element.append(h('figcaption', { text: 'Same four corner colours (light at top-left and bottom-right). Split along the light diagonal, a bright ridge; along the dark one, a dark valley: interpolation depends on the polygon’s orientation (slide 99). And in the mesh view, whatever the shading, the silhouette stays polygonal (slide 98).' }));
  g3.append(quadView.element);
  const quadScene = new QuadScene();
  quadView.setScene(quadScene);

  // readouts
  const triangles = host.readout('triangles', 'Triangles', (x) => String(x));
  const vertices = host.readout('vertices', 'Vertices sent to the GPU', (x) => String(x));
  const maxJump = host.readout('max_slope_jump', 'Largest slope jump along the row', (x) => `${formatNumber(x)} levels/pixel`);
  const edges = host.readout('profile_edges', 'Polygon edges crossed by the row', (x) => String(x));
  const peak = host.readout('row_peak', 'Brightest level on the row', (x) => `${formatNumber(x, 4)} of 255`);
  // the row's readouts come from the framebuffer: hidden until a frame has been read back
  const profileReadouts = readoutList([['max slope jump', maxJump], ['edges crossed by the row', edges], ['brightest on the row', peak]]);
  profileReadouts.hidden = true;
  // slide 86: how much n·l and v vary across the facet under the marker (src/model/facet.ts)
  const ndotlMin = host.readout('ndotl_min', 'smallest n·l on the marked facet', (x) => formatNumber(x, 4));
  const ndotlMax = host.readout('ndotl_max', 'largest n·l on the marked facet', (x) => formatNumber(x, 4));
  const ndotlSpread = host.readout('ndotl_spread', 'spread of n·l over the marked facet (largest − smallest)', (x) => formatNumber(x, 4));
  const viewSpread = host.readout('view_spread', 'largest angle between the view directions v at two corners of the marked facet', (x) => `${formatNumber(x, 4)}°`);
  const facetReadouts = readoutList([['n·l on the marked facet, smallest', ndotlMin], ['largest', ndotlMax], ['spread (largest − smallest)', ndotlSpread], ['v turns between its corners by', viewSpread]]);
  facetReadouts.hidden = true;
  // slide 100: the colour step along the T-junction's edge (mesh=tjunction, Gouraud or Phong)
  const crack = host.readout('tjunction_step', 'colour step along the T-junction edge, right side minus left side', (x) => `${formatNumber(x, 4)} levels`);
  const crackReadouts = readoutList([['step along the T-junction edge (right − left)', crack]]);
  crackReadouts.hidden = true;
  host.side.append(readoutList([['triangles', triangles], ['vertices (sent to the GPU)', vertices]]), profileReadouts, facetReadouts, crackReadouts);
  const explain = h('p', { class: 'note' });
  const precisionNote = h('p', { class: 'note' });
  // where the lecture slips or dates: said where a student meets it, as the Snell's-law slip is
  const lectureNotes = h('p', { class: 'note', 'data-note': 'lecture-slips', text: 'Slide 96 writes Phong shading’s ambient term as k_d·I_ambient; k_a·I_ambient is meant (slide 73 has k_s·I_ambient: the same slip), and this lab uses k_a. Slide 97’s “no direct support in hardware” is dated: every GPU since about 2002 runs per-pixel lighting in a fragment shader, as this lab’s Phong shading does.' });
  const setupNote = h('p', { class: 'note' });
  const facetNote = h('p', { class: 'note', 'data-note': 'facet' });
  const tNote = h('p', { class: 'note', 'data-note': 'tjunction', hidden: true });
  const modelNote = h('p', { class: 'note', hidden: true });
  host.side.append(explain, facetNote, tNote, modelNote, precisionNote, lectureNotes, setupNote);

  // the row: drag in the view, or the handle's arrow keys
  const rowFromPointer = (e: PointerEvent): void => {
    const r = meshView.canvas.getBoundingClientRect();
    const row = Math.min(1, Math.max(0, 1 - (e.clientY - r.top) / r.height));
    host.set({ row: Number(row.toFixed(4)) });
  };
  let dragging = false;
  meshView.canvas.addEventListener('pointerdown', (e) => {
    dragging = true;
    meshView.canvas.setPointerCapture(e.pointerId);
    rowFromPointer(e);
  });
  meshView.canvas.addEventListener('pointermove', (e) => {
    if (dragging) rowFromPointer(e);
  });
  const endDrag = (): void => {
    dragging = false;
  };
  meshView.canvas.addEventListener('pointerup', endDrag);
  meshView.canvas.addEventListener('pointercancel', endDrag);
  rowHandle.addEventListener('keydown', (e) => {
    const hgt = meshView.canvas.height || 360;
    const step = (e.shiftKey ? 10 : 1) / hgt;
    const row = host.values().row;
    let next = row;
    if (e.key === 'ArrowUp') next = row + step;
    else if (e.key === 'ArrowDown') next = row - step;
    else return;
    e.preventDefault();
    host.set({ row: Number(Math.min(1, Math.max(0, next)).toFixed(4)) });
  });

  let builtKey = '';
  let built: MeshData | null = null;
  let first = true;
  /** a mesh state not drawn yet (its model still loading when a later state came): draw it next time */
  let meshStale = true;
  let carried = new Set<string>();
  /** the loaded model that could not be fetched, and why */
  let failed: { mesh: string; message: string } | null = null;

  // which figure is primary: moved only when the arrangement changes
  let arranged: Arrangement = 'mesh';
  const arrange = (a: Arrangement): void => {
    if (a === arranged) return;
    arranged = a;
    const row = a === 'compare';
    if (row) comparedViews();
    for (const { view } of compared.values()) view.element.hidden = !row;
    mainLabel.hidden = !row;
    meshRow.classList.toggle('view-row', row);
    if (row) meshRow.dataset.views = String(COMPARED.length);
    else delete meshRow.dataset.views;
    bands.classList.toggle('view-row', a === 'bands');
    if (a === 'bands') bands.dataset.views = '2';
    else delete bands.dataset.views;
    // the stimulus group leaves the figures for the primary place, and comes back before group 3
    host.setPrimary(a === 'bands' ? g2 : row ? meshRow : meshView.canvas, { before: a === 'bands' ? g1 : g3 });
  };

  /**
   * The mesh of a state, built once per key. A loaded model is fetched the first time (the
   * fetch is shared and cached by model-files.ts); if it cannot be, a notice says so and the UV
   * sphere of the current slices and stacks is drawn instead.
   */
  const meshOf = async (s: MachState, retry: boolean): Promise<{ s: MachState; key: string; mesh: MeshData }> => {
    let key = meshKey(s);
    if (built && key === builtKey) return { s, key, mesh: built };
    let mesh: MeshData;
    try {
      // a model that failed is fetched again only when the mesh is chosen again, not on every redraw
      if (failed?.mesh === s.mesh && !retry) throw new Error(failed.message);
      mesh = await buildMesh(s, loadModel);
      host.notify(null, 'mach-model');
      failed = null;
    } catch (err) {
      failed = { mesh: s.mesh, message: (err as Error).message };
      host.notify(`Mesh: ${failed.message}. Showing the UV sphere instead.`, 'mach-model');
      s = { ...s, mesh: 'uvsphere' };
      key = meshKey(s);
      mesh = built && key === builtKey ? built : await buildMesh(s, loadModel);
    }
    return { s, key, mesh };
  };

  /** Draw the mesh views for s; false when a later state arrived while the model loaded (it is drawn next). */
  const drawMesh = async (s: MachState, state: MachValues, retry: boolean): Promise<boolean> => {
    // in the compared row the main view draws Gouraud (the shading control is hidden)
    if (arrangementOf(s) === 'compare') s = { ...s, shading: MAIN_COMPARED };
    const got = await meshOf(s, retry);
    // latest state wins: the host runs update again with the newer values
    if (host.values() !== state) return false;
    arrange(arrangementOf(s));
    s = got.s;
    const key = got.key;
    built = got.mesh;
    builtKey = key;
    const eyeDist = s.camera === 'perspective' ? s.eyeDist : null;
    const look = { shading: s.shading, model: s.model, shininess: s.n, projection: s.camera, light: s.light, gamma: s.gamma } as const;
    meshScene.state = {
      key,
      mesh: built,
      look,
      turn: s.turn,
      tilt: meshTilt(s.mesh),
      eyeDist,
      lightDist: s.lightDist,
      wire: s.wire,
      normals: s.shownormals,
      rowY: rowPixel(s.row, meshView.canvas.height),
    };
    // the canvas gets its real size on the first draw: settle it, then place the row
    if (!meshView.draw()) {
      triangles.set(triangleCount(built));
      vertices.set(meshScene.vertexCount());
      return true;
    }
    const W = meshView.canvas.width, H = meshView.canvas.height;
    const y = rowPixel(s.row, H);
    if (meshScene.state.rowY !== y) {
      meshScene.state.rowY = y;
      meshView.draw();
    }
    // the compared row: the same mesh, model, light, turn and overlays; only the shading differs
    if (arranged === 'compare') {
      for (const [shading, c] of compared) {
        c.scene.state = { ...meshScene.state, look: { ...meshScene.state.look, shading } };
        c.view.draw();
      }
    }
    rowLine.style.top = rowHandle.style.top = `${meshView.canvas.offsetTop + ((y + 0.5) / H) * meshView.canvas.clientHeight}px`;
    rowHandle.setAttribute('aria-valuenow', String(s.row));
    rowHandle.setAttribute('aria-valuetext', `pixel row ${y} from the top`);
    // grey material: red = green = blue; levels 0..255, unrounded where float targets exist
    const pf = meshScene.profileFloat, pb = meshScene.profile;
    const values = Array.from({ length: W }, (_, i) => (pf ? pf[4 * i]! * 255 : (pb?.[4 * i] ?? NaN)));
    const cam = meshCamera(W, H, s.turn, meshTilt(s.mesh), eyeDist);
    const cross = rowCrossings(built, cam.mvp, W, H, y);
    const a = analyseProfile(values, cross.spans);
    triangles.set(triangleCount(built));
    vertices.set(meshScene.vertexCount());
    profileReadouts.hidden = false;
    maxJump.set(a.maxJump);
    edges.set(cross.edges.length);
    peak.set(Math.max(0, ...values.filter((_, i) => a.covered[i])));
    profilePlot.setAxis('x', { domain: [0, W], label: 'x (pixels)' });
    slopePlot.setAxis('x', { domain: [0, W], label: 'x (pixels)' });
    const span = Math.max(2, Math.ceil(Math.max(0, ...a.slope.filter((_, i) => a.covered[i] && a.covered[i + 1]).map(Math.abs))));
    slopePlot.setAxis('y', { domain: [-span, span], label: 'levels / pixel' });
    slopePlot.hline('zero', 0);
    const mark = (lo: number, hi: number): Array<[number, number]> => cross.edges.slice(0, 400).flatMap((x): Array<[number, number]> => [[x, lo], [x, hi], [NaN, NaN]]);
    profilePlot.line('edges', mark(0, 255), { stroke: '#b35900', 'stroke-width': 1, 'stroke-dasharray': '3 3' });
    slopePlot.line('edges', mark(-span, span), { stroke: '#b35900', 'stroke-width': 1, 'stroke-dasharray': '3 3' });
    profilePlot.line('values', values.map((v, i) => [i + 0.5, a.covered[i] ? v : NaN] as [number, number]), { stroke: '#0b5cad', 'stroke-width': 1.5 });
    slopePlot.line('slope', a.slope.map((d, i) => [i + 1, a.covered[i] && a.covered[i + 1] ? d : NaN] as [number, number]), { stroke: '#1b7f3b', 'stroke-width': 1.5 });
    profilePlot.element.dataset.row = String(y);
    profilePlot.element.dataset.edges = cross.edges.map((x) => x.toFixed(3)).join(',');
    profilePlot.element.dataset.values = values.map((v) => String(v)).join(',');
    profilePlot.element.dataset.precision = pf ? 'float' : '8bit';
    precisionNote.textContent = pf
      ? 'The profile is read back from a floating-point copy of the same frame (same program, same triangles), so slopes and jumps smaller than one 8-bit level show; rounded, it equals the pixels on screen.'
      : 'The profile is read back from the 8-bit pixels on screen: rounding to whole levels adds up to ±1 to every slope.';
    const facetNormals = normalsUsed(s).normals === 'facet';
    const freq = { flat: 'once per polygon (flat)', gouraud: facetNormals ? 'at the vertices with the facet normal, colours interpolated' : 'at the vertices, colours interpolated (Gouraud)', phong: facetNormals ? 'at every pixel with the facet normal (per-pixel lighting, still faceted)' : 'at every pixel from interpolated, renormalised normals (Phong shading)' }[s.shading];
    const model = { lambert: 'Lambert diffuse only', phong: `Phong lighting, (r·v)^${formatNumber(s.n)}`, blinn: `Blinn-Phong lighting, (n·h)^${formatNumber(s.n)}` }[s.model];
    meshCaption.textContent = arranged === 'compare'
      ? `Model: ${model}, the same in all three views. The profile row is read from this (Gouraud) view: drag in it to move the row.`
      : `Lighting computed ${freq}; model: ${model}. Drag in the view to move the profile row; the ring marks the facet of the n·l readouts.`;
    explain.textContent = arranged === 'compare'
      ? 'The same mesh, light and turn, shaded three ways. Flat: one colour per facet. Gouraud: colours interpolated from the vertices, their slope jumping at the edges (the profile below). Phong shading: lighting at every pixel. Turn the mesh by 15°: the Gouraud highlight fades, the Phong highlight stays.'
      : s.shading === 'gouraud'
        ? 'Gouraud: the colour is linear inside each triangle, so the slope is constant there and jumps at every edge. Turn the mesh: a highlight that falls between vertices fades or vanishes.'
        : s.shading === 'flat'
          ? 'Flat: one colour per polygon, lit with the facet normal, so the row is a staircase and the vertex normals are not used at all. A highlight shows only on a facet that happens to face the halfway direction: on a coarse mesh it can vanish altogether.'
          : facetNormals
            ? 'Per-pixel lighting with the facet normals (slide 87): every pixel is lit, but with its polygon’s one normal. With a point light or a perspective eye, l and v change across each facet, so each facet is graded rather than uniform: better than flat, yet still clearly faceted, since the normal jumps at every edge. Only vertex normals (average, area, angle) make it smooth.'
            : 'Phong shading: the normal is interpolated and renormalised, and lighting runs per pixel: the slope changes smoothly, so no Mach bands, and the highlight stays wherever the mesh turns.';
    describeSetup(s, eyeDist);
    const facetLine = describeFacet(s, cam, W, H, y);
    const tLine = describeTJunction(s, cam);
    // the sentence of the lesson on screen goes in the caption, under the view (on a stage the side notes may be off it)
    const lesson = tLine || facetLine;
    // (alone: a third caption line shrinks the stage's picture; the side notes say where lighting is computed)
    if (lesson && arranged !== 'compare') meshCaption.textContent = lesson;
    return true;
  };

  const describeSetup = (s: MachState, eyeDist: number | null): void => {
    const light = s.light === 'point'
      ? `a white point light ${formatNumber(s.lightDist)} mesh radii from the centre, 60° left of the view axis at eye level, with no distance attenuation`
      : 'white, directional, 60° left of the view axis at eye level (its highlight lies on the middle row, 30° left of centre)';
    const eye = eyeDist === null ? 'The camera is orthographic: the eye is at infinity, v = (0, 0, 1) everywhere.' : `The camera is perspective, the eye ${formatNumber(eyeDist)} mesh radii from the centre: v points to the eye from each point.`;
    setupNote.textContent = `Light: ${light}. Material grey, k_a·I_a = 0.06, k_d = 0.6, k_s = 0.32: nothing saturates, so the profile is the lighting itself. ${eye}`;
    const m = MESH_NAMES[s.mesh] ?? s.mesh;
    modelNote.hidden = !isLoadedModel(s.mesh);
    modelNote.textContent = isLoadedModel(s.mesh)
      ? `The ${m} was loaded from models/${s.mesh}.bin (made by npm run models).${s.normals === 'analytic' ? ' Its file stores no normals, so there are no analytic ones: the normals shown are averaged from the facets (crease 180°).' : ''} It is not convex: the dashed edge marks of the profile include edges hidden behind nearer faces.`
      : '';
  };

  /** Slide 86: n·l and v over the facet under the marker (the middle of the profile row). */
  /** Returns a short caption sentence when the light or the eye is near (else ''). */
  const describeFacet = (s: MachState, cam: ReturnType<typeof meshCamera>, W: number, H: number, y: number): string => {
    const px = Math.floor(W / 2);
    probeMark.style.left = `${meshView.canvas.offsetLeft + ((px + 0.5) / W) * meshView.canvas.clientWidth}px`;
    probeMark.style.top = rowLine.style.top;
    const hit = pickPixel(built!, cam, px, y, W, H);
    probeMark.hidden = !hit;
    facetReadouts.hidden = !hit;
    if (!hit) {
      facetNote.textContent = 'The marker (the middle of the profile row) is off the mesh: drag the row onto it to see how n·l and v vary across a facet.';
      return '';
    }
    const lighting = meshLighting(s.light, s.lightDist, cam);
    const f = facetSpread(hit, cam, lighting, s.light);
    ndotlMin.set(f.ndotlMin);
    ndotlMax.set(f.ndotlMax);
    ndotlSpread.set(f.ndotlMax - f.ndotlMin);
    viewSpread.set(f.viewSpread);
    const near = s.light === 'point' || s.camera === 'perspective';
    const flatAt = 'flat shading lights it once, at its last (provoking) vertex, as OpenGL does, and paints that colour over all of it';
    facetNote.textContent = !near
      ? `The marked facet: n·l = ${formatNumber(f.ndotlMax, 3)} all over it and one view direction v. A directional light and an orthographic eye give a flat facet one lighting everywhere (slide 84), so flat shading is exact for it. Choose a perspective eye or a point light at a finite distance (slide 86).`
      : `Across the marked facet n·l runs from ${formatNumber(f.ndotlMin, 3)} to ${formatNumber(f.ndotlMax, 3)}${s.camera === 'perspective' ? ` and v turns by ${formatNumber(f.viewSpread, 3)}° between its corners` : ''}: with ${s.light === 'point' ? 'a near light, l' : 'a near eye, v'}${s.light === 'point' && s.camera === 'perspective' ? ' and v' : ''} change${s.light === 'point' && s.camera === 'perspective' ? '' : 's'} from point to point, yet ${flatAt}. So flat shading is wrong even for a truly faceted object (slide 86); bring the ${s.light === 'point' ? 'light' : 'eye'} nearer and the spread grows.`;
    if (!near) return '';
    const range = s.light === 'point' ? `n·l runs from ${formatNumber(f.ndotlMin, 3)} to ${formatNumber(f.ndotlMax, 3)}${f.ndotlMax <= 0 ? ' (below 0: it faces away from the light)' : ''}` : 'n·l is one value';
    const turns = s.camera === 'perspective' ? `${s.light === 'point' ? ' and' : ', but'} v turns ${formatNumber(f.viewSpread, 3)}° between its corners` : '';
    return `Slide 86: across the ringed facet ${range}${turns}, yet flat shading lights a facet once: wrong even for a faceted object.`;
  };

  /** Slide 100: the colour step along the T-junction panel's shared edge; returns a caption sentence (or ''). */
  const describeTJunction = (s: MachState, cam: ReturnType<typeof meshCamera>): string => {
    const on = s.mesh === 'tjunction';
    tNote.hidden = !on;
    crackReadouts.hidden = !on || s.shading === 'flat';
    if (!on) return '';
    const base = tJunctionPanel(), v = tJunctionVertex();
    const at = (i: number): Vec3 => [base.positions[3 * i]!, base.positions[3 * i + 1]!, base.positions[3 * i + 2]!];
    if (s.shading === 'flat') {
      tNote.textContent = 'T-junction (slide 100): the right half has a vertex M in the middle of the left polygon’s edge. Flat shading steps at every edge anyway; choose Gouraud shading to see the crack along that edge.';
      return '';
    }
    // triangle 1 of the panel holds the left edge T–B, triangle 2 holds M (src/mesh/tjunction.ts)
    const step = tJunctionStep(built!, 1, 2, at(v.m), [at(v.top), at(v.bottom)], cam, meshLighting(s.light, s.lightDist, cam), s.light, s.model, s.n, s.shading);
    crack.set(step);
    const what = s.shading === 'gouraud'
      ? 'Gouraud lights M for the right half, but the left polygon never sees M: along its edge it blends the colours of the edge’s two ends'
      : 'Phong shading interpolates normals, and the left polygon blends the normals of the edge’s two ends while the right half uses M’s own';
    tNote.textContent = `T-junction (slide 100): the right half was split once, and its new vertex M sits in the middle of the left polygon’s edge (on the surface it would open a hole). ${what}. So the colour jumps by ${formatNumber(step, 3)} levels where the two halves meet — a crack down the middle of that edge, widest at M and closing toward its ends. The cure: split the left polygon at M as well, so that neighbours share every vertex.`;
    return `T-junction (slide 100): the colours jump by ${formatNumber(step, 3)} levels along the middle edge, most at M (the ring): ${s.shading === 'gouraud' ? 'the right half lights M, the left polygon never sees it and blends the edge’s two ends' : 'the left polygon blends the normals of the edge’s ends, the right half uses M’s own'}.`;
  };


  const drawStimulus = (s: MachState): void => {
    if (!stimView.draw() || !stimScene.rows) return;
    const { stairs, ramp, width } = stimScene.rows;
    const a = Array.from({ length: width }, (_, i) => stairs[4 * i]!);
    const b = Array.from({ length: width }, (_, i) => ramp[4 * i]!);
    for (const p of [drawnPlot, perceivedPlot]) p.setAxis('x', { domain: [0, width], label: 'x (pixels)' });
    const pts = (v: ArrayLike<number>): Array<[number, number]> => Array.from(v, (y, i) => [i + 0.5, y] as [number, number]);
    drawnPlot.line('stairs', pts(a), { stroke: '#0b5cad', 'stroke-width': 1.5 });
    drawnPlot.line('ramp', pts(b), { stroke: '#b35900', 'stroke-width': 1.5, 'stroke-dasharray': '5 3' });
    const seenA = lateralInhibition(a, s.dog), seenB = lateralInhibition(b, s.dog);
    perceivedPlot.line('stairs', pts(seenA), { stroke: '#0b5cad', 'stroke-width': 1.5 });
    perceivedPlot.line('ramp', pts(seenB), { stroke: '#b35900', 'stroke-width': 1.5, 'stroke-dasharray': '5 3' });
    // the plotted numbers, for tests (as the profile plot's data-values)
    perceivedPlot.element.dataset.stairs = Array.from(seenA, (v) => v.toFixed(4)).join(',');
    perceivedPlot.element.dataset.ramp = Array.from(seenB, (v) => v.toFixed(4)).join(',');
    dogCaption.textContent = `Solid: the staircase row; dashed: the ramp row. Eye model: R = [G(σc) ∗ I − k · G(σs) ∗ I] / (1 − k) with σc = ${formatNumber(s.dog.sigmaCentre)} px, σs = ${formatNumber(s.dog.sigmaSurround)} px, k = ${formatNumber(s.dog.inhibition)}. Each receptor reports its centre minus a share of its surround, which exaggerates changes of level and of slope.`;
  };

  const drawPlane = (s: MachState): void => {
    planeScene.interp = s.interp;
    planeScene.pan = s.pan;
    planeView.draw();
    planeCaption.textContent =
      s.interp === 'affine'
        ? `Affine (screen-space) interpolation${planeScene.noperspective ? ' with the noperspective qualifier' : ' by interpolating (u·w, w) and dividing'}: the stripes bend where the triangles meet and slide as the camera moves (slides 93–94).`
        : 'Perspective-correct interpolation (slide 94 says it is “hardly ever done” for colours, expensive in 2005: every GPU now does it for every varying, free): straight stripes meeting at the vanishing point, whatever the camera does. Switch interpolation to affine and move the camera.';
  };

  return {
    async update(values, changedNow) {
      // names of an update cut short (a newer state came while a model loaded) count again now
      const changed = new Set([...carried, ...changedNow]);
      carried = new Set();
      const s = stateOf(values);
      const any = (deps: string[]): boolean => first || deps.some((d) => changed.has(d));
      if (meshStale || any(MESH_DEPS)) {
        meshStale = true;
        if (!(await drawMesh(s, values, first || changed.has('mesh')))) {
          carried = changed; // a newer state is waiting: the host updates again
          return;
        }
        meshStale = false;
      }
      if (any(STIMULUS_DEPS)) drawStimulus(s);
      if (any(PLANE_DEPS)) drawPlane(s);
      if (first || changed.has('size')) quadView.draw();
      first = false;
    },
    dispose() {
      turning.dispose();
    },
  };
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['shading', 'mesh', 'slices', 'normals'], mount };
export default panel;
