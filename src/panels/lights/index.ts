import { provideChunks } from '../../gl/sources.ts';
import { SURFACE_SHADERS } from '../surface-shaders.ts';
import SPHERE_SHADERS from 'virtual:glsl/programs/exact-sphere.vert,programs/sphere-perspective.frag';
import { attenuation, spotFactor } from '../../model/lights.ts';
import type { Light, ShadeResult } from '../../model/lighting.ts';
import { dot, normalize, type Vec3 } from '../../model/vec.ts';
import { FigureText } from '../../plot/figure-text.ts';
import { Plot } from '../../plot/plot.ts';
import { sampleUniform } from '../../plot/sample.ts';
import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h, svg } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import type { Readout } from '../../ui/readout.ts';
import { CodeListing } from './code.ts';
import { LiveEquation, type EquationNumbers, type LightTerm } from '../equation.ts';
import './lights.css';
import { LIGHT_PRESETS, mainView, modelLights, transformDir, placeLights, probePixel, reconcile, shadePixel, stateOf, type LightsState, type LightsValues } from './model.ts';
import { drawOutside, drawProbe, outsideView, OUTSIDE_FOVY } from './overlay.ts';
import { LightsScene } from './scene.ts';
import { LIGHT_INDICES, lightPrefix, schema } from './schema.ts';
import { summary } from './summary.ts';

/**
 * The distance readout. A directional or ambient light has no position, so there is no distance
 * to show: the readout is hidden (a readout never carries Infinity) and the cell says why.
 */
class DistanceReadout {
  readonly element: HTMLElement;
  private output: HTMLOutputElement;
  private none: HTMLElement;
  constructor(name: string, label: string) {
    this.output = h('output', { 'data-readout': name, 'aria-label': label });
    this.none = h('span', { class: 'no-distance', text: '∞ (no position)' });
    this.element = h('span', {}, this.output, this.none);
  }
  set(x: number): void {
    const finite = Number.isFinite(x);
    this.output.hidden = !finite;
    this.none.hidden = finite;
    if (finite) {
      this.output.dataset.value = String(x);
      this.output.textContent = formatNumber(x, 4);
    } else {
      delete this.output.dataset.value;
      this.output.textContent = '';
    }
  }
}

/** Which parameters of a light of this type matter (the others' controls are hidden). */
function mount(host: PanelHost<LightsValues>): PanelInstance<LightsValues> {
  provideChunks(SURFACE_SHADERS);
  provideChunks(SPHERE_SHADERS); // the sphere in perspective: this panel's alone (scene.ts)

  // ---- the two views ----
  const view = host.view('scene', 'The lit sphere, seen by the camera', { primary: true });
  const outside = host.view('outside', 'Outside view: the camera, its frustum and the lights');
  const scene = new LightsScene();
  const outsideScene = new LightsScene();
  outsideScene.fovy = OUTSIDE_FOVY;
  view.setScene(scene);
  outside.setScene(outsideScene);
  const probeLayer = svg('svg', { class: 'view-overlay', 'data-overlay': 'probe', 'aria-hidden': 'true' });
  const gizmoLayer = svg('svg', { class: 'view-overlay', 'data-overlay': 'gizmos', 'aria-hidden': 'true' });
  const probeText = new FigureText(probeLayer), gizmoText = new FigureText(gizmoLayer);
  view.element.append(probeLayer, h('figcaption', { text: 'Click to probe a pixel; drag to orbit the eye (keys: arrows orbit, Shift+arrows move the probe).' }));
  outside.element.append(gizmoLayer, h('figcaption', { text: 'The same scene from outside: the camera and its frustum (blue), the lights as gizmos. In camera space the lights ride along with the eye.' }));
  view.canvas.tabIndex = 0;

  const orbit = (dAz: number, dEl: number): void => {
    const e = host.values().eye;
    const r = Math.hypot(e[0]!, e[1]!, e[2]!);
    let az = Math.atan2(e[0]!, e[2]!);
    let el = Math.asin(Math.max(-1, Math.min(1, e[1]! / r)));
    az += (dAz * Math.PI) / 180;
    el = Math.max(-1.48, Math.min(1.48, el + (dEl * Math.PI) / 180));
    const round = (x: number): number => Number(x.toFixed(3));
    host.set({ eye: [round(r * Math.cos(el) * Math.sin(az)), round(r * Math.sin(el)), round(r * Math.cos(el) * Math.cos(az))] });
  };
  let press: { x: number; y: number; moved: boolean; lastX: number; lastY: number } | null = null;
  view.canvas.addEventListener('pointerdown', (e) => {
    press = { x: e.clientX, y: e.clientY, moved: false, lastX: e.clientX, lastY: e.clientY };
    view.canvas.setPointerCapture(e.pointerId);
  });
  view.canvas.addEventListener('pointermove', (e) => {
    if (!press) return;
    if (Math.hypot(e.clientX - press.x, e.clientY - press.y) > 4) press.moved = true;
    if (press.moved) {
      orbit(-(e.clientX - press.lastX) * 0.5, (e.clientY - press.lastY) * 0.5);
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
    if (e.shiftKey) {
      const p = host.values().probe;
      const c = (x: number): number => Number(Math.min(1, Math.max(0, x)).toFixed(4));
      host.set({ probe: [c(p[0]! + d[0] * 0.02), c(p[1]! + d[1] * 0.02)] });
    } else orbit(d[0] * 5, -d[1] * 5);
  });

  // ---- falloff plots ----
  const attPlot = new Plot({ name: 'attenuation', title: 'Distance attenuation 1 / (k_q r² + k_l r + k_c), slide 77’s 1 / (a r² + b r + c)', width: 360, height: 220, x: { domain: [0, 10], label: 'distance r from the light' }, y: { domain: [0, 1.05], label: 'attenuation', ticks: [0, 0.25, 0.5, 0.75, 1] } });
  const spotPlot = new Plot({ name: 'spot', title: 'Spot factor cos^e α against the angle α from the axis', width: 360, height: 220, x: { domain: [0, 180], label: 'angle α from the spot axis (°)', ticks: [0, 30, 60, 90, 120, 150, 180] }, y: { domain: [0, 1.05], label: 'spot factor', ticks: [0, 0.25, 0.5, 0.75, 1] } });
  const attCaption = h('figcaption');
  const spotCaption = h('figcaption');
  const attFigure = host.figure(h('figure', { class: 'plot-figure' }, attPlot.element, attCaption));
  const spotFigure = host.figure(h('figure', { class: 'plot-figure' }, spotPlot.element, spotCaption));

  // ---- the code ----
  const code = new CodeListing(schema, (c) => host.set(c), () => host.values());
  host.figure(code.element);

  // ---- side: presets, probe, shader ----
  const presetBox = h('div', { class: 'light-presets', role: 'group', 'aria-label': 'Light-type presets' });
  for (const [key, p] of Object.entries(LIGHT_PRESETS)) {
    const b = h('button', { type: 'button', 'data-preset': key, text: p.title });
    b.addEventListener('click', () => host.set(p.values));
    presetBox.append(b);
  }
  const rg = h('button', { type: 'button', 'data-preset': 'red-green', text: 'Red light × green surface (slide 79)' });
  rg.addEventListener('click', () => host.set({ lights: 1, type: 'directional', pos: [0.5, 0.5, 1], color: [1, 0, 0], ambient: 0.2, preset: 'custom', ka: [0, 1, 0], kd: [0, 1, 0], ks: [0, 1, 0], emission: [0, 0, 0] }));
  presetBox.append(rg);
  host.figures.prepend(h('div', { class: 'preset-bar' }, h('span', { class: 'preset-title', text: 'Light types (slides 44–46):' }), presetBox));

  const num = (x: number): string => formatNumber(x, 4);
  const perLight: Array<{ row: HTMLElement; distance: DistanceReadout; attenuation: Readout; spot: Readout; ndotl: Readout; rdotv: Readout; ndoth: Readout }> = [];
  const probeTable = h('table', { class: 'probe-table' }, h('caption', { text: 'At the probe, per light' }), h('tr', {}, ...['light', 'distance', 'attenuation', 'spot', 'n·l', 'r·v', 'n·h'].map((t) => h('th', { text: t }))));
  for (const k of LIGHT_INDICES) {
    const p = lightPrefix(k);
    const r = {
      distance: new DistanceReadout(`${p}distance`, `light ${k} distance`),
      attenuation: host.readout(`${p}attenuation`, `light ${k} attenuation`, num),
      spot: host.readout(`${p}spot`, `light ${k} spot factor`, num),
      ndotl: host.readout(`${p}ndotl`, `light ${k} n·l`, num),
      rdotv: host.readout(`${p}rdotv`, `light ${k} r·v`, num),
      ndoth: host.readout(`${p}ndoth`, `light ${k} n·h`, num),
    };
    const row = h('tr', {}, h('th', { text: `L${k}` }), ...[r.distance, r.attenuation, r.spot, r.ndotl, r.rdotv, r.ndoth].map((x) => h('td', {}, x.element)));
    probeTable.append(row);
    perLight.push({ row, ...r });
  }
  const termNames = ['emission', 'ambient', 'diffuse', 'specular'] as const;
  const termReadouts = termNames.map((t) => ['r', 'g', 'b'].map((c) => host.readout(`${t}_${c}`, `${t} ${c}`, num)));
  const total = ['r', 'g', 'b'].map((c) => host.readout(c, `total ${c} before clamping`, num));
  const hit = host.readout('hit', 'the probe is on the sphere (1) or off it (0)', (x) => (x ? 'on the sphere' : 'off the sphere: nothing to probe'));
  const termTable = h('table', { class: 'probe-table' }, h('caption', { text: 'Each term’s RGB at the probe (before clamping)' }), h('tr', {}, ...['term', 'r', 'g', 'b'].map((t) => h('th', { text: t }))));
  termNames.forEach((t, i) => termTable.append(h('tr', {}, h('th', { text: t }), ...termReadouts[i]!.map((r) => h('td', {}, r.element)))));
  termTable.append(h('tr', { class: 'total-row' }, h('th', { text: 'total' }), ...total.map((r) => h('td', {}, r.element))));
  const clampNote = h('p', { class: 'note' });
  host.figures.insertBefore(h('section', { class: 'probe-box', 'aria-label': 'The probe' }, h('h2', { text: 'The probe' }), h('p', {}, hit.element), h('div', { class: 'table-scroll', tabindex: 0, role: 'region', 'aria-label': 'At the probe, per light' }, probeTable), h('div', { class: 'table-scroll', tabindex: 0, role: 'region', 'aria-label': 'Each term at the probe' }, termTable), clampNote), code.element);

  // the full model of slide 73 at the probe, the numbers in (red channel: the slide's model is one channel)
  const equation = new LiveEquation('The full model of slide 73 at the probe point, red channel, with the numbers in: L0, L1, … are the lights; a number before a bracket is that light’s attenuation × spot factor. The first term is written k_s·I_ambient on slide 73; k_a·I_ambient is meant, and this lab uses k_a. A term shown alone (Show terms) is marked.');
  host.figure(equation.element);

  const shaderSummary = h('summary', { text: 'Compiled fragment shader' }); // named before the first frame fills in its size
  const shaderPre = h('pre', { class: 'gl-code', 'data-shader': 'fragment' });
  host.figures.append(h('details', { class: 'shader-source' }, shaderSummary, shaderPre));
  host.side.append(h('p', { class: 'note', text: 'Red light (1,0,0) on a green surface (0,1,0) is black: light and material multiply channel by channel (slide 79). Try light colour 1,0,0 with the emerald preset.' }));
  let shownKey = '';

  return {
    async update(values) {
      const s = stateOf(values);
      const placed = placeLights(s);
      const gamma = values.gamma;
      scene.state = s;
      scene.view = mainView(s);
      scene.gamma = gamma;
      scene.saturation = s.saturation;
      outsideScene.state = { ...s, terms: 'all' };
      outsideScene.view = outsideView(s, placed);
      outsideScene.gamma = gamma;
      // a probe moved (a click, Shift+arrows) changes the overlays only: the views keep their frames
      view.drawUnlessShown();
      outside.drawUnlessShown();

      // probe
      const W = view.canvas.width, H = view.canvas.height;
      const px = probePixel(s, W, H);
      const ph = shadePixel(s, W, H, px[0], px[1]);
      hit.set(ph ? 1 : 0);
      perLight.forEach((r, k) => {
        r.row.hidden = k >= s.lights.length;
        const ls = ph?.result.lights[k];
        r.distance.set(ls ? ls.distance : 0);
        r.attenuation.set(ls ? ls.attenuation : 0);
        r.spot.set(ls ? ls.spot : 0);
        r.ndotl.set(ls ? ls.nDotL : 0);
        r.rdotv.set(ls ? ls.rDotV : 0);
        r.ndoth.set(ls ? ls.nDotH : 0);
      });
      const terms: Vec3[] = ph ? [ph.result.emission, ph.result.ambient, ph.result.diffuse, ph.result.specular] : [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]];
      terms.forEach((t, i) => termReadouts[i]!.forEach((r, c) => r.set(t[c]!)));
      const tot = ph ? ph.result.total : ([0, 0, 0] as Vec3);
      total.forEach((r, c) => r.set(tot[c]!));
      const over = Math.max(tot[0], tot[1], tot[2]);
      clampNote.textContent = !ph ? '' : over > 1 ? `The total exceeds 1 (largest channel ${formatNumber(over, 4)}): the framebuffer clamps it to 1, and detail there is lost. Turn on “Mark clamped pixels” to see where.` : 'The total is within 0..1: the pixel shows it as computed.';
      const firstDirect = s.lights.find((l) => l.type !== 'ambient');
      const lvec = ph && firstDirect ? ph.result.lights[firstDirect.index]!.l : null;
      const inView = modelLights(placed, scene.view).map((l, index) => ({ index, position: l.kind === 'point' || l.kind === 'spot' ? l.position : null }));
      // the views' sizes and the text scale as last laid out: no forced layout between the draws
      const vs = view.cssSize(), os = outside.cssSize();
      drawProbe(probeLayer, ph ? { p: ph.p, n: ph.n, v: ph.v, l: lvec } : null, px, vs.width || W, vs.height || H, inView);
      drawOutside(gizmoLayer, s, placed, outsideScene.view, os.width || W, os.height || H, gizmoText.textSizes().tick);
      probeText.refresh();
      gizmoText.refresh();

      // falloff plots: the first point or spot light, the first spot light
      const att = s.lights.find((l) => l.type === 'point' || l.type === 'spot');
      const spot = s.lights.find((l) => l.type === 'spot');
      const aL = att ?? s.lights[0]!;
      attPlot.line('curve', sampleUniform((r) => attenuation(r, aL.kq, aL.kl, aL.kc), 0, 10, 400), { stroke: '#0b5cad', 'stroke-width': 2.5 });
      const aDist = att && ph ? ph.result.lights[att.index]!.distance : NaN;
      if (Number.isFinite(aDist)) {
        attPlot.vline('probe', aDist, `probe r = ${formatNumber(aDist, 3)}`);
        attPlot.point('at', aDist, attenuation(aDist, aL.kq, aL.kl, aL.kc), '', { fill: '#b35900', r: 5 });
      } else {
        attPlot.remove('probe');
        attPlot.remove('at');
      }
      // a curve flat at 1 shows nothing: one line says why until the coefficients change
      host.collapse(attFigure, !att ? 'Distance falloff: no point or spot light is on, and directional and ambient lights do not fall off.' : att.kl === 0 && att.kq === 0 ? `Distance falloff is off: 1 / (0·r² + 0·r + ${att.kc}) is the same at every distance r. Raise k_l or k_q (b or a on slide 77, where a = k_q, b = k_l, c = k_c) to see it.` : null);
      host.collapse(spotFigure, spot ? null : 'Spot factor: no spot light is on (a point light’s factor is 1 in every direction). Set a light’s type to spot to see its cone.');
      attCaption.textContent = att ? `Light ${att.index}: 1 / (${att.kq} r² + ${att.kl} r + ${att.kc}), slide 77’s 1 / (a r² + b r + c) with a = k_q, b = k_l, c = k_c. The mark is the probe point's distance from it.` : 'No point or spot light: directional and ambient lights do not fall off.';
      const sL = spot ?? { cutoff: 180, exponent: 0, index: -1 };
      spotPlot.line('curve', sampleUniform((a) => spotFactor(Math.cos((a * Math.PI) / 180), sL.cutoff, sL.exponent), 0, 180, 720), { stroke: '#0b5cad', 'stroke-width': 2.5 });
      if (sL.cutoff < 180) spotPlot.vline('cutoff', sL.cutoff, `cutoff ${formatNumber(sL.cutoff)}°`, { stroke: '#a00' });
      else spotPlot.remove('cutoff');
      if (spot && ph) {
        const ls = ph.result.lights[spot.index]!;
        const axis = spotAxisView(spot.index, s);
        const alpha = (Math.acos(Math.max(-1, Math.min(1, -dot(ls.l, axis)))) * 180) / Math.PI;
        spotPlot.vline('probe', alpha, '', { stroke: '#b35900' });
        spotPlot.point('at', alpha, ls.spot, '', { fill: '#b35900', r: 5 });
      } else {
        spotPlot.remove('probe');
        spotPlot.remove('at');
      }
      const probeAlpha = spot && ph ? ` The dot is the probe point, α = ${formatNumber((Math.acos(Math.max(-1, Math.min(1, -dot(ph.result.lights[spot.index]!.l, spotAxisView(spot.index, s))))) * 180) / Math.PI, 3)}°.` : '';
      spotCaption.textContent = spot ? `Light ${spot.index}: cos^${spot.exponent} α inside the ${spot.cutoff >= 180 ? 'whole sphere (cutoff 180: no cone)' : `cone of ${spot.cutoff}°`}, 0 beyond.${probeAlpha}` : 'No spot light in the scene: this is a point light’s factor (1 everywhere). Set a light’s type to spot.';

      equation.update(ph ? equationNumbers(s, ph.result, modelLights(placed, mainView(s))) : null, s.terms === 'all' ? null : s.terms, s.specular === 'phong' ? 'v·r' : 'n·h');
      code.update(s, host.values(), scene.uniforms);
      const prog = scene.program;
      if (prog && prog.key !== shownKey) {
        shownKey = prog.key;
        const src = prog.fragmentSource.source;
        shaderSummary.textContent = `Compiled fragment shader (${src.split('\n').length - 1} lines): only what this scene uses`;
        shaderPre.textContent = src;
      }
      // after the views: their first frame does not wait for KaTeX's chunk; data-ready does
      await equation.typeset();
    },
    dispose() {
      // the views (and their scenes) are disposed by the host
    },
  };
}

/** The numbers of the full model (slide 73) at the probe, red channel (c = 0), term by term. */
function equationNumbers(s: LightsState, r: ShadeResult, lights: readonly Light[], c = 0): EquationNumbers {
  const m = s.material;
  let ambientLight = 0;
  const terms: LightTerm[] = [];
  r.lights.forEach((ls, k) => {
    const L = lights[k]!;
    ambientLight += ls.attenuation * ls.spot * L.ambient[c]!;
    if (L.kind === 'ambient') return;
    terms.push({
      index: k,
      factor: ls.attenuation * ls.spot,
      diffuseLight: L.diffuse[c]!,
      specularLight: L.specular[c]!,
      kd: m.kd[c]!,
      ks: m.ks[c]!,
      nDotL: Math.max(0, ls.nDotL),
      base: Math.max(0, s.specular === 'phong' ? ls.rDotV : ls.nDotH),
      baseName: s.specular === 'phong' ? 'v·r' : 'n·h',
      shininess: m.shininess,
      masked: !(ls.nDotL > 0),
      diffuse: ls.diffuse[c]!,
      specular: ls.specular[c]!,
    });
  });
  return { ambientLight, ka: m.ka[c]!, ambient: r.ambient[c]!, emission: r.emission[c]!, lights: terms, total: r.total[c]! };
}

/** The spot axis of light k in the main camera's space. */
function spotAxisView(k: number, s: LightsState): Vec3 {
  return normalize(transformDir(mainView(s), placeLights(s)[k]!.dirWorld));
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['type', 'pos', 'shininess', 'terms'], reconcile, mount };
export default panel;
