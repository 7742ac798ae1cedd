import { provideChunks } from '../../gl/sources.ts';
import { buildEdges, classifyEdges, type EdgeAdjacency } from '../../mesh/edges.ts';
import type { MeshData } from '../../mesh/mesh.ts';
import { pickTriangle } from '../../mesh/pick.ts';
import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import { readoutList } from '../../ui/readout.ts';
import { SURFACE_SHADERS } from '../surface-shaders.ts';
import { builtinMesh, camera, goochColours, normalToView, pixelRay, pointToView, shadeStyle, shadingMesh, stateOf, type ModelName, type NprState, type NprValues } from './model.ts';
import { loadModel } from '../model-files.ts';
import './npr.css';
import { BACKGROUND, EDGE_COLOURS, NprScene } from './scene.ts';
import { schema } from './schema.ts';
/** The NPR panel's own programs (beyond the lit surface), with the chunks they include. */
import NPR_SHADERS from 'virtual:glsl/programs/gooch.vert,programs/gooch.frag,programs/edges.vert,programs/edges.frag';
import { summary } from './summary.ts';

interface BuiltModel {
  name: ModelName;
  base: MeshData;
  adjacency: EdgeAdjacency;
}

const css = (c: readonly number[]): string => `rgb(${c.map((x) => Math.round(Math.min(1, Math.max(0, x)) * 255)).join(',')})`;

function mount(host: PanelHost<NprValues>): PanelInstance<NprValues> {
  provideChunks(SURFACE_SHADERS);
  provideChunks(NPR_SHADERS);

  const view = host.view('npr', 'The model, shaded, with its silhouettes, creases and boundary edges', { primary: true });
  const scene = new NprScene();
  view.setScene(scene);
  const mark = h('div', { class: 'npr-probe', 'aria-hidden': 'true' });
  const caption = h('figcaption');
  view.element.append(mark, caption);
  view.canvas.tabIndex = 0;

  // click: probe a pixel; drag: orbit (models other than the sphere)
  let press: { x: number; y: number; lastX: number; lastY: number; moved: boolean } | null = null;
  view.canvas.addEventListener('pointerdown', (e) => {
    press = { x: e.clientX, y: e.clientY, lastX: e.clientX, lastY: e.clientY, moved: false };
    view.canvas.setPointerCapture(e.pointerId);
  });
  view.canvas.addEventListener('pointermove', (e) => {
    if (!press) return;
    if (Math.hypot(e.clientX - press.x, e.clientY - press.y) > 4) press.moved = true;
    const v = host.values();
    if (press.moved && v.model !== 'sphere') {
      const clampDeg = (x: number, lo: number, hi: number): number => Math.round(Math.min(hi, Math.max(lo, x)) * 2) / 2;
      let turn = v.turn + (e.clientX - press.lastX) * 0.5;
      if (turn > 180) turn -= 360;
      if (turn < -180) turn += 360;
      host.set({ turn: clampDeg(turn, -180, 180), tilt: clampDeg(v.tilt + (e.clientY - press.lastY) * 0.5, -90, 90) });
      press.lastX = e.clientX;
      press.lastY = e.clientY;
    }
  });
  view.canvas.addEventListener('pointerup', (e) => {
    if (press && !press.moved) {
      const r = view.canvas.getBoundingClientRect();
      const x = Math.min(1, Math.max(0, (e.clientX - r.left) / r.width));
      const y = Math.min(1, Math.max(0, (e.clientY - r.top) / r.height));
      host.set({ probe: [Number(x.toFixed(4)), Number(y.toFixed(4))] });
    }
    press = null;
  });
  view.canvas.addEventListener('pointercancel', () => {
    press = null;
  });
  view.canvas.addEventListener('keydown', (e) => {
    const dirs: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
    const d = dirs[e.key];
    if (!d) return;
    e.preventDefault();
    const p = host.values().probe;
    const c = (x: number): number => Number(Math.min(1, Math.max(0, x)).toFixed(4));
    host.set({ probe: [c(p[0] + d[0] * 0.02), c(p[1] + d[1] * 0.02)] });
  });

  // readouts
  const sil = host.readout('silhouette_edges', 'Silhouette edges', (x) => String(x));
  const cre = host.readout('crease_edges', 'Crease edges', (x) => String(x));
  const bnd = host.readout('boundary_edges', 'Boundary edges', (x) => String(x));
  const edges = host.readout('edges', 'Edges of the mesh', (x) => String(x));
  const tris = host.readout('triangles', 'Triangles', (x) => String(x));
  const hit = host.readout('hit', 'the probe is on the model (1) or off it (0)', (x) => (x ? 'on the model' : 'off the model: the background'));
  const ndotl = host.readout('ndotl', 'n·l at the probe (unclamped)', (x) => formatNumber(x, 4));
  const kw = host.readout('kw', 'k_w = (1 + n·l) / 2 at the probe', (x) => formatNumber(x, 4));
  const rr = host.readout('r', 'red at the probe (before the clamp)', (x) => formatNumber(x, 4));
  const gg = host.readout('g', 'green at the probe', (x) => formatNumber(x, 4));
  const bb = host.readout('b', 'blue at the probe', (x) => formatNumber(x, 4));
  const swatch = (c: readonly number[]): HTMLElement => {
    const e = h('span', { class: 'npr-swatch' });
    e.style.background = css(c); // CSSOM, not a style attribute: allowed under a strict CSP
    return e;
  };
  host.side.append(
    h('div', { class: 'npr-key' }, h('span', {}, swatch(EDGE_COLOURS.silhouette), 'silhouette'), h('span', {}, swatch(EDGE_COLOURS.crease), 'crease'), h('span', {}, swatch(EDGE_COLOURS.boundary), 'boundary')),
    readoutList([['silhouette edges', sil], ['crease edges', cre], ['boundary edges', bnd], ['edges', edges], ['triangles', tris]]),
    h('p', { class: 'note' }, 'At the probe: ', hit.element),
    readoutList([['n·l', ndotl], ['k_w = (1 + n·l) / 2', kw], ['r', rr], ['g', gg], ['b', bb]]),
  );
  const formula = h('p', { class: 'note' });
  const edgeNote = h('p', { class: 'note', text: 'Each edge is tested on the CPU in double precision with its two faces’ normals n₀, n₁ and e, the vector from the edge to the eye. Exactly edge-on faces: e·n = 0 makes the product 0, and “≤ 0” counts it, so every edge of an edge-on face is a silhouette — the cube seen square-on outlines itself with its side faces’ edges and diagonals too (with “< 0” it would have no outline at all). Two triangles at a silhouette that are both almost parallel to the view have e·n₀ and e·n₁ near 0: the sign of a tiny number decides, so the outline jumps from one edge to the next as the model turns a fraction of a degree, and on a smooth mesh it zig-zags along the triangles rather than following the true contour.' });
  const loadNote = h('p', { class: 'note' });
  host.side.append(formula, edgeNote, loadNote);

  const builtins = new Map<string, BuiltModel>();
  let frames = 0; // the flags are recomputed on every update
  let shaded: { key: string; mesh: MeshData } | null = null;

  const modelOf = async (name: ModelName): Promise<BuiltModel> => {
    const known = builtins.get(name);
    if (known) return known;
    const base = name === 'teapot' || name === 'bunny' ? await loadModel(name) : builtinMesh(name);
    const m = { name, base, adjacency: buildEdges(base) };
    builtins.set(name, m);
    return m;
  };

  let spoken = '';
  return {
    async update(values) {
      let s: NprState = stateOf(values);
      let m: BuiltModel;
      try {
        m = await modelOf(s.model);
        loadNote.textContent = s.model === 'teapot' || s.model === 'bunny' ? `The ${s.model} was loaded from models/${s.model}.bin (made by npm run models).` : '';
        host.notify(null, 'npr-model');
      } catch (err) {
        host.notify(`${(err as Error).message}. Showing the sphere instead.`, 'npr-model');
        s = { ...s, model: 'sphere' };
        m = await modelOf('sphere');
      }
      const key = `${m.name}|${m.name === 'sphere' ? '' : s.creaseAngle}`;
      if (!shaded || shaded.key !== key) shaded = { key, mesh: shadingMesh(m.name, m.base, s.creaseAngle) };

      // edges: slide 106's silhouette and crease tests for the eye of this frame
      const W = view.canvas.width || 360, H = view.canvas.height || 360;
      const cam = camera(s, W, H);
      const { flags, counts } = classifyEdges(m.adjacency, m.base.positions, cam.eye, s.creaseAngle);
      sil.set(counts.silhouette);
      cre.set(counts.crease);
      bnd.set(counts.boundary);
      edges.set(counts.edges);
      tris.set(m.base.indices.length / 3);
      scene.s = {
        state: s,
        mesh: shaded.mesh,
        meshKey: key,
        adjacency: m.adjacency,
        positions: m.base.positions,
        flags,
        flagsKey: String(++frames),
        show: { silhouette: s.silhouette, crease: s.crease, boundary: s.boundary },
      };
      view.draw();

      // the probe: the ray through its pixel, the normal the shader interpolates there
      const W2 = view.canvas.width || W, H2 = view.canvas.height || H;
      const cam2 = W2 === W && H2 === H ? cam : camera(s, W2, H2);
      const px = Math.min(W2 - 1, Math.floor(s.probe[0] * W2)), py = Math.min(H2 - 1, Math.floor(s.probe[1] * H2));
      const ray = pixelRay(cam2, px, py, W2, H2);
      const pick = pickTriangle(shaded.mesh, ray.origin, ray.dir);
      mark.style.left = `${view.canvas.offsetLeft + s.probe[0] * view.canvas.clientWidth}px`;
      mark.style.top = `${view.canvas.offsetTop + s.probe[1] * view.canvas.clientHeight}px`;
      if (pick) {
        const n = normalToView(cam2, pick.normal);
        const p = pointToView(cam2, [ray.origin[0]! + pick.t * ray.dir[0]!, ray.origin[1]! + pick.t * ray.dir[1]!, ray.origin[2]! + pick.t * ray.dir[2]!]);
        const v = cam2.orthographic ? ([0, 0, 1] as const) : ([-p[0], -p[1], -p[2]].map((x) => x / Math.hypot(p[0], p[1], p[2])) as unknown as readonly [number, number, number]);
        const r = shadeStyle(s, n, v);
        hit.set(1);
        ndotl.set(r.nDotL);
        kw.set(r.kw);
        rr.set(r.colour[0]);
        gg.set(r.colour[1]);
        bb.set(r.colour[2]);
        spoken = `n·l = ${r.nDotL.toFixed(2).replace('-', '−')}, k_w = ${r.kw.toFixed(2)}; ${counts.silhouette} silhouette edges`;
      } else {
        hit.set(0);
        ndotl.set(0);
        kw.set(0);
        rr.set(BACKGROUND[0]);
        gg.set(BACKGROUND[1]);
        bb.set(BACKGROUND[2]);
        spoken = `the probe is off the model; ${counts.silhouette} silhouette edges`;
      }

      if (s.style === 'gooch') {
        const { cool, warm } = goochColours(s);
        const f = (c: readonly number[]): string => `(${c.map((x) => formatNumber(x, 3)).join(', ')})`;
        formula.textContent = s.gooch === 'paper'
          ? `Gooch et al. 1998: k_cool = k_blue + α k_d = ${f(cool)}, k_warm = k_yellow + β k_d = ${f(warm)}, blended by k_w = (1 + n·l)/2 with the warm colour toward the light (the paper prints the weights the other way round; its figures are warm toward the light, as slide 105 is). A channel above 1 is clamped in the frame.`
          : `Slide 105: k_w = (1 + n·l)/2, c = k_w c_w + (1 − k_w) c_c with c_c = ${f(cool)} and c_w = ${f(warm)}. n·l is not clamped: the side away from the light still shows its shape, k_w running from 1/2 at the terminator to 0 facing away.`;
      } else formula.textContent = s.style === 'lambert' ? 'Lambert: k_d max(0, n·l), one white light: everything facing away is black, and its shape is lost.' : `Phong: k_d max(0, n·l) + k_s (r·v)^n with k_s = 0.5, n = 32, one white light, no ambient.`;
      caption.textContent = `${m.name === 'sphere' ? 'Orthographic, along −z: the centre faces you.' : `${s.camera === 'perspective' ? 'Perspective' : 'Orthographic'}; drag to turn and tilt.`} Click to probe a pixel (arrow keys move the probe). Back faces are culled.`;
    },
    announce: () => spoken,
    dispose() {
      // the view (and its scene) is disposed by the host
    },
  };
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['theta', 'style', 'model', 'crease_angle'], mount };
export default panel;
