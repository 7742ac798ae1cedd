import { honestyNotes } from '../../model/honesty.ts';
import { showHonestyNotes } from '../../ui/honesty.ts';
import { provideChunks } from '../../gl/sources.ts';
import type { GLView } from '../../gl/view.ts';
import { SURFACE_SHADERS } from '../surface-shaders.ts';
import { halfLobeFirstStep } from '../../model/phong.ts';
import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import { readoutList } from '../../ui/readout.ts';
import { ReflectionDiagram } from './diagram.ts';
import { FalloffPlot, FAMILY } from './falloff.ts';
import { IntensityPlots } from './intensity.ts';
import { LiveEquation } from '../equation.ts';
import { cosDeg } from '../../model/lambert.ts';
import { readouts, ROBUST_FROM, useRobust, viewerAbove, type PhongState } from './model.ts';
import { PhongScene, SPHERE_FILL } from './scene.ts';
import './phong.css';
import { COMPARED_N, MAIN_COMPARED_N, schema } from './schema.ts';
import { summary } from './summary.ts';

/** Three significant digits: an exponent people can read and type back. */
const sig3 = (x: number): number => Number(x.toPrecision(3));

function mount(host: PanelHost<PhongState>): PanelInstance<PhongState> {
  provideChunks(SURFACE_SHADERS);
  const diagram = new ReflectionDiagram((phi) => host.set({ phi }));
  const falloff = new FalloffPlot();
  const falloffCaption = h('figcaption');
  const intensity = new IntensityPlots();
  // the sphere view sits in a row that compare=n fills with four more (made the first time, and kept)
  const row = h('div', { class: 'phong-row' });
  const view = host.view('sphere', 'Shiny sphere', { parent: row });
  host.figure(row, { primary: true }); // marks the sphere view's canvas
  host.figure(diagram.element);
  host.figure(h('figure', { class: 'plot-figure' }, falloff.plot.element, falloffCaption));
  const mainLabel = h('figcaption', { class: 'phong-compare-label', text: `n = ${MAIN_COMPARED_N}`, hidden: true });
  const viewCaption = h('figcaption');
  view.element.append(mainLabel, viewCaption);
  const scene = new PhongScene();
  view.setScene(scene);
  /** compare=n: the row's other spheres, by n */
  const compared = new Map<number, { view: GLView; scene: PhongScene }>();
  let comparing = false;
  const setComparing = (on: boolean): void => {
    if (on === comparing) return;
    comparing = on;
    if (on && !compared.size) {
      for (const n of COMPARED_N) {
        if (n === MAIN_COMPARED_N) continue;
        const v = host.view(`sphere-n${n}`, `Shiny sphere, n = ${n}`, { parent: row });
        v.element.append(h('figcaption', { class: 'phong-compare-label', text: `n = ${n}` }));
        const sc = new PhongScene();
        v.setScene(sc);
        compared.set(n, { view: v, scene: sc });
      }
      for (const n of COMPARED_N) row.append(n === MAIN_COMPARED_N ? view.element : compared.get(n)!.view.element);
    }
    for (const c of compared.values()) c.view.element.hidden = !on;
    mainLabel.hidden = !on;
    row.classList.toggle('view-row', on);
    if (on) row.dataset.views = String(COMPARED_N.length);
    else delete row.dataset.views;
    host.setPrimary(on ? row : view.canvas);
  };
  host.figure(h('figure', { class: 'plot-figure' }, intensity.element, h('figcaption', { text: 'Slide 74: reflected intensity against the viewing direction for three angles of incidence. The rows are labelled φi as on the slide: there φi is the angle of incidence, l from n (the θ of the other figures), not the φ between v and r. Ambient and diffuse are the same for every viewer; only the specular lobe depends on where you stand. Dashed: l and r.' })));

  // the full model of slide 73 at the diagram's point, with this panel's numbers (one white light, I = 1)
  const equation = new LiveEquation('The full model of slide 73 at the diagram’s point: one white light (I_a = I_l = 1), n·l = cos θ, and the lobe’s base v·r = cos φ (Phong) or n·h = cos(φ/2) (Blinn-Phong). The first term is written k_s·I_ambient on slide 73; k_a·I_ambient is meant. The specular term is 0 when the light or the viewer is below the surface.');
  host.figure(equation.element);

  const rPhong = host.readout('phong', '(cos φ)^n', (x) => formatNumber(x, 4));
  const rBlinn = host.readout('blinn', '(n·h)^n', (x) => formatNumber(x, 4));
  const rHalf = host.readout('halfmax', 'half-maximum angle', (x) => `${formatNumber(x, 4)}°`);
  const rSpec = host.readout('specular', 'I_specular / I_light', (x) => formatNumber(x, 4));
  const rMatch = host.readout('blinnmatch', 'Blinn-Phong exponent matching this Phong lobe', (x) => formatNumber(x, 4));
  const rNorm = host.readout('normalization', 'normalisation factor', (x) => formatNumber(x, 4));
  host.side.append(readoutList([
    ['Phong (cos φ)^n', rPhong],
    ['Blinn-Phong (n·h)^n, h φ/2 from n', rBlinn],
    ['half maximum at φ =', rHalf],
    ['I_specular = k_s · lobe', rSpec],
    ['Blinn-Phong n′ ≈ 4n matching it', rMatch],
    ['normalisation factor', rNorm],
  ]));
  const matchButton = h('button', { type: 'button', class: 'match' });
  matchButton.addEventListener('click', () => {
    const s = host.values();
    host.set({ model: 'blinn', n: Math.min(1e6, sig3(readouts(s).blinnmatch)) });
  });
  host.side.append(h('p', {}, matchButton));
  // why I_specular reads 0 while the lobe does not: the viewer stands below the surface
  const belowNote = h('p', { class: 'note', 'data-note': 'viewer-below', hidden: true });
  host.side.append(belowNote);
  const precisionNote = h('p', { class: 'note' });
  host.side.append(precisionNote);

  return {
    async update(values) {
      setComparing(values.compare === 'n');
      // in the compared row the n control has no effect: the panel shows its middle sphere
      const s = comparing ? { ...values, n: MAIN_COMPARED_N } : values;
      const r = readouts(s);
      rPhong.set(r.phong);
      rBlinn.set(r.blinn);
      rHalf.set(r.halfmax);
      rSpec.set(r.specular);
      rMatch.set(r.blinnmatch);
      rNorm.set(r.normalization);
      diagram.update(s);
      const nDotL = Math.max(0, cosDeg(s.theta));
      const masked = !(cosDeg(s.theta) > 0) || !viewerAbove(s.theta, s.phi) || (s.model === 'blinn' && r.blinn === 0 && s.n > 0);
      const base = Math.max(0, cosDeg(s.model === 'phong' ? s.phi : s.phi / 2));
      equation.update({
        ambientLight: 1, ka: s.ka, ambient: s.ka, emission: 0,
        lights: [{ index: 0, factor: 1, diffuseLight: 1, specularLight: 1, kd: s.kd, ks: s.ks, nDotL, base, baseName: s.model === 'phong' ? 'v·r' : 'n·h', shininess: s.n, lobeScale: s.normalized ? r.normalization : 1, masked, diffuse: s.kd * nDotL, specular: r.specular }],
        total: s.ka + s.kd * nDotL + r.specular,
      }, null, s.model === 'phong' ? 'v·r' : 'n·h');
      falloff.update(s);
      intensity.update(s);
      const reachable = sig3(r.blinnmatch) <= 1e6;
      matchButton.textContent = s.model !== 'phong' ? 'Blinn-Phong is on: compare the dashed Phong curve of the same n' : reachable ? `Show Blinn-Phong with n′ = ${formatNumber(sig3(r.blinnmatch))} (same half width)` : `Blinn-Phong would need n′ = ${formatNumber(sig3(r.blinnmatch))}, beyond the largest n, 10⁶`;
      matchButton.disabled = s.model !== 'phong' || !reachable;
      falloffCaption.textContent = `Bold: the ${s.model === 'phong' ? 'Phong' : 'Blinn-Phong'} lobe for n = ${formatNumber(s.n)}; grey: n = ${FAMILY.join(', ')}; dashed: ${s.model === 'phong' ? `Blinn-Phong with n′ = ${formatNumber(r.blinnmatch, 4)}, equal near the peak, wider in the tails (thin orange: Blinn-Phong minus Phong)` : `Phong with the same n, about four times narrower`}.${falloff.horizonShown ? ` The vertical dashed line (horizon) is at φ = 90° − θ = ${formatNumber(90 - s.theta)}°: beyond it the viewer is below the surface, and nothing of the lobe reaches it.` : ''}${s.precision === 'mediump' ? ' Red: what a half-float (mediump) shader computes with pow.' : ''}`;
      const step = halfLobeFirstStep(s.n);
      const robust = useRobust(s);
      const powNote = `with exp2(n · log2 c) the lobe base near the peak is 1 or at most 1 − 2⁻¹¹, so the highlight is flat on top and falls in steps; the first step is ${formatNumber(step * 100, 3)} % of the peak${step * 255 > 1 ? ', more than one level of 255: visible' : ', under one level of 255: invisible'}`;
      const robustNote = 'the robust form takes 1 − c from the cross product, whose small components a half float keeps to 11 bits, so the highlight keeps its shape (set the lobe to pow to see it collapse)';
      precisionNote.textContent = s.precision === 'mediump'
        ? `mediump (fp16, 11 significant bits): ${robust ? robustNote : powNote}.${s.n > 65504 ? ` n = ${formatNumber(s.n)} is not even a half float (the largest is 65504); the shader keeps n in float and rounds n · log c.` : ''}`
        : `highp (fp32): the lobe is evaluated ${robust ? 'robustly, from 1 − c = |a × b|² / (1 + c) and log1p' : 'as exp2(n · log2 c)'}${s.lobe === 'auto' ? ` (auto: robust from n = ${ROBUST_FROM})` : ''}. Plain pow steps by about n · 6·10⁻⁸ near the peak: ${formatNumber(s.n * 6e-8 * 100, 2)} % here.`;
      const vFromN = s.theta + s.phi;
      const above = viewerAbove(s.theta, s.phi);
      const highlightAt = (2 * s.theta + s.phi) / 2; // from the view axis: where the normal bisects l and v
      belowNote.hidden = above;
      belowNote.textContent = above ? '' : `I_specular = 0: v is θ + φ = ${formatNumber(vFromN)}° from n, below the surface. The lobe's value (${formatNumber(s.model === 'phong' ? r.phong : r.blinn, 4)}) is what a viewer there would get, if one could stand there.`;
      viewCaption.textContent = `One white light, fixed to the sphere, on the left. At the diagram's point (normal n, ${formatNumber(vFromN)}° left of the view axis) l is θ = ${formatNumber(s.theta)}° from n and the eye is θ + φ = ${formatNumber(vFromN)}° from n: φ moves the eye around the sphere. The highlight sits where the normal bisects l and v, ${formatNumber(highlightAt)}° from the view axis${Math.abs(highlightAt) >= 90 ? ': on the far side, this eye cannot see it' : ''}.${above ? '' : ' The diagram\'s point faces away from this eye (v is below its surface): its specular reaches no one.'}${s.magnify > 1 ? ` Magnified ${formatNumber(s.magnify)}× about the highlight.` : ''}${s.n > 3e4 && s.magnify < 30 ? ' At this n the highlight is narrower than a pixel: magnify the view to see it.' : ''}`;
      // next to the n control: what this view cannot show honestly at this n (src/model/honesty.ts)
      const radiusPx = (Math.min(view.canvas.width, view.canvas.height) / 2) * SPHERE_FILL * s.magnify;
      showHonestyNotes(host.root, ['n'], honestyNotes({ model: s.model, n: s.n, radiusPx, precision: s.precision, robust, peak: s.ks * (s.normalized ? r.normalization : 1), gamma: values.gamma }));
      scene.state = s;
      scene.gamma = values.gamma;
      view.draw();
      if (comparing) {
        for (const [n, c] of compared) {
          c.scene.state = { ...s, n };
          c.scene.gamma = scene.gamma;
          c.view.draw();
        }
      }
      // after the views: their first frame does not wait for KaTeX's chunk; data-ready does
      await equation.typeset();
    },
    dispose() {
      // the view (and its scene) is disposed by the host
    },
  };
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['n', 'phi', 'theta', 'model'], mount };
export default panel;
