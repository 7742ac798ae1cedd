import { provideChunks } from '../../gl/sources.ts';
import { cmf, WAVELENGTHS, yiqOf } from '../../model/colour.ts';
import { Plot } from '../../plot/plot.ts';
import { sampleUniform } from '../../plot/sample.ts';
import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import { readoutList } from '../../ui/readout.ts';
import './colour.css';
import { CubeDiagram, HexconeDiagram, LuminanceSwatches, MixingDiagram } from './figures.ts';
import { compute, LOCUS, SRGB_PRIMARIES, stateOf, type ColourValues } from './model.ts';
import { MonitorScene } from './scene.ts';
import { schema } from './schema.ts';
/** The colour panel's programs, with the chunks they include (scripts/glsl-closure.ts). */
import COLOUR_SHADERS from 'virtual:glsl/programs/fullscreen.vert,programs/monitor.frag';
import { summary } from './summary.ts';

const f3 = (x: number): string => formatNumber(x, 3);
const css = (c: readonly number[]): string => `rgb(${c.map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255)).join(', ')})`;

/** A colour swatch, coloured through the CSSOM (a style attribute is refused by a strict CSP). */
function swatchOf(background: string): HTMLElement {
  const e = h('span', { class: 'swatch' });
  e.style.background = background;
  return e;
}

function mount(host: PanelHost<ColourValues>): PanelInstance<ColourValues> {
  provideChunks(COLOUR_SHADERS);

  // primary: the RGB cube. Every readout but the monitor's is computed from this one point
  // (CMY is the cube measured from white, HSV the cube seen down its grey diagonal, YIQ a
  // linear map of it): the lecture's RGB cube (slide 23).
  const cube = new CubeDiagram();
  host.figure(h('figure', { class: 'diagram' }, cube.element, h('figcaption', { text: 'The RGB cube (slide 23): your colour is reached by r along red, g along green, b along blue. CMY (slide 24) measures the same point from the white corner: c = 1 − r, m = 1 − g, y = 1 − b.' })), { primary: true });

  const mixing = new MixingDiagram();
  const hexcone = new HexconeDiagram();
  host.figure(h('figure', { class: 'colour-models' }, h('div', { class: 'colour-row' }, mixing.element, hexcone.element), h('figcaption', { text: 'Left: light adds (monitors), ink subtracts (printers); both centres show your colour. Right: HSV’s hexcone (slide 25) is the cube seen down its grey diagonal (dashed: the hexagon of your colour’s v): hue is an angle, value = max(r, g, b), saturation = (max − min)/max. A maximum, a division and a case split by the largest channel: no matrix alone converts RGB to HSV.' })));

  const swatches = new LuminanceSwatches((c) => yiqOf(c)[0]);
  host.figure(h('figure', { class: 'colour-yiq' }, swatches.element, h('figcaption', { text: 'YIQ (slide 26): Y = 0.30 R + 0.59 G + 0.11 B is what a black-and-white television shows. Full red, green and blue (and your colour, right) above the grey of their Y: equal amounts give very different greys: green is much lighter than red, and red lighter than blue.' })));

  // the monitor (slide 27)
  const monitor = new Plot({ name: 'monitor', title: 'The monitor’s response a^γ and gamma correction a^(1/γ)', width: 420, height: 300, x: { domain: [0, 1], label: 'framebuffer value a', ticks: [0, 1] }, y: { domain: [0, 1], label: 'displayed / max', ticks: [0, 0.5, 1] } });
  const monitorCaption = h('figcaption');
  host.figure(h('figure', { class: 'plot-figure' }, monitor.element, monitorCaption));
  const gradient = host.view('gradient', 'A gradient of a from 0 to 1: above as the monitor shows it raw, below gamma-corrected');
  const gradientScene = new MonitorScene(0);
  gradient.setScene(gradientScene);
  gradient.element.append(h('figcaption', { text: 'Framebuffer values a = 0 … 1, left to right, as a monitor of exponent monitor_gamma shows them. Above: raw, a^γ, too dark in the middle. Below: corrected, the frame holds a^(1/γ) and the monitor shows a.' }));
  const falloff = host.view('falloff', 'A Lambertian sphere, cos θ, shown by the monitor raw (left) and gamma-corrected (right)');
  const falloffScene = new MonitorScene(1);
  falloff.setScene(falloffScene);
  falloff.element.append(h('figcaption', { text: 'Back to lighting: a Lambert sphere’s falloff cos θ, sent raw (left: the monitor shows cos^γ θ, the terminator too sharp and dark) and gamma-corrected (right: the monitor shows cos θ, as Lambert’s law says).' }));

  // metamers and gamuts (slides 18, 21–22)
  const spectra = new Plot({ name: 'spectra', title: 'Two reflectance spectra with the same X, Y, Z, and the CIE colour-matching functions', width: 460, height: 280, x: { domain: [380, 780], label: 'λ (nm)', ticks: [400, 500, 700] }, y: { domain: [0, 1.8], label: 'reflectance; x̄, ȳ, z̄', ticks: [0, 0.5, 1, 1.5] } });
  const cmfs = WAVELENGTHS.map((l) => [l, ...cmf(l)] as const);
  spectra.line('xbar', cmfs.map((c) => [c[0], c[1]] as const), { stroke: '#c0392b', 'stroke-width': 1.2, 'stroke-dasharray': '2 3' });
  spectra.line('ybar', cmfs.map((c) => [c[0], c[2]] as const), { stroke: '#1b7f3b', 'stroke-width': 1.2, 'stroke-dasharray': '2 3' });
  spectra.line('zbar', cmfs.map((c) => [c[0], c[3]] as const), { stroke: '#0b5cad', 'stroke-width': 1.2, 'stroke-dasharray': '2 3' });
  const pairLine = h('p', { class: 'note' });
  host.figure(h('figure', { class: 'plot-figure' }, spectra.element, pairLine, h('figcaption', { text: 'Solid: a smooth reflectance; thick dashed: its metamer, the same spectrum plus a “metameric black” that x̄, ȳ, z̄ do not see. Dotted: the CIE 1931 colour-matching functions, by the analytic fit of Wyman, Sloan and Shirley (JCGT 2(2), 2013). Under an equal-energy light both give the same X, Y, Z: they are metamers (slide 18), alike in the CIE basis (slide 21).' })));

  const xy = new Plot({ name: 'chromaticity', title: 'CIE xy chromaticity diagram with the sRGB gamut', width: 360, height: 380, x: { domain: [0, 0.8], label: 'x', ticks: [0, 0.2, 0.6, 0.8] }, y: { domain: [0, 0.9], label: 'y', ticks: [0, 0.2, 0.4, 0.6, 0.8] } });
  xy.line('locus', [...LOCUS.map(([, x, y]) => [x, y] as const), [LOCUS[0]![1], LOCUS[0]![2]] as const], { stroke: '#333', 'stroke-width': 2 });
  xy.line('gamut', [...SRGB_PRIMARIES, SRGB_PRIMARIES[0]!], { stroke: '#b35900', 'stroke-width': 2.5 });
  for (const l of [450, 500, 520, 550, 600, 650]) {
    const q = LOCUS.find((p) => p[0] === l)!;
    xy.point(`nm${l}`, q[1], q[2], `${l}`, { r: 2.5, fill: '#333' });
  }
  host.figure(h('figure', { class: 'plot-figure' }, xy.element, h('figcaption', { text: 'Horseshoe: monochromatic light, 400–700 nm (the fit), closed by the line of purples. Orange: the colours a monitor can show, the sRGB gamut (slide 22). Purple dot: the spectrum pair (one point: metamers); ringed dot: your colour.' })));

  // readouts
  const r = {
    c: host.readout('c', 'C = 1 − R', f3), m: host.readout('m', 'M = 1 − G', f3), y: host.readout('y', 'Y (yellow) = 1 − B', f3),
    h: host.readout('h', 'hue h', (x) => `${formatNumber(x, 4)}°`), s: host.readout('s', 'saturation s', f3), v: host.readout('v', 'value v', f3),
    yy: host.readout('yiq_y', 'Y = 0.30 R + 0.59 G + 0.11 B', f3), yi: host.readout('yiq_i', 'I = 0.60 R − 0.28 G − 0.32 B', f3), yq: host.readout('yiq_q', 'Q = 0.21 R − 0.52 G + 0.31 B', f3),
    displayed: host.readout('displayed', 'displayed = a^γ · max', f3), corrected: host.readout('corrected', 'corrected value a^(1/γ)', f3),
    X: host.readout('cie_x', 'X', f3), Y: host.readout('cie_y', 'Y', f3), Z: host.readout('cie_z', 'Z', f3),
    cx: host.readout('chroma_x', 'x = X / (X + Y + Z)', (x) => formatNumber(x, 4)), cy: host.readout('chroma_y', 'y = Y / (X + Y + Z)', (x) => formatNumber(x, 4)),
    dxyz: host.readout('metamer_dxyz', 'largest |ΔX|, |ΔY|, |ΔZ| of the pair', (x) => x.toExponential(1)),
    diff: host.readout('metamer_diff', 'largest difference of the two spectra', f3),
    gamut: host.readout('in_gamut', 'inside the sRGB gamut', (x) => (x ? '1 (yes)' : '0 (no: clamped to show)')),
  };
  host.side.append(
    h('p', { class: 'note', text: 'This panel’s monitor exponent is monitor_gamma. The parameter gamma, in every panel, is the lab’s own display-correction switch; here it has no effect on the simulated monitor views.' }),
    h('h2', { text: 'CMY, HSV, YIQ of your colour' }),
    readoutList([['c', r.c], ['m', r.m], ['y', r.y], ['h', r.h], ['s', r.s], ['v', r.v], ['Y', r.yy], ['I', r.yi], ['Q', r.yq]]),
    h('h2', { text: 'The monitor (slide 27)' }),
    readoutList([['displayed (max = 1)', r.displayed], ['a^(1/γ)', r.corrected]]),
    h('h2', { text: 'The spectrum (slides 18, 21–22)' }),
    readoutList([['X', r.X], ['Y', r.Y], ['Z', r.Z], ['x', r.cx], ['y', r.cy], ['pair: ΔXYZ', r.dxyz], ['pair: spectra differ by', r.diff], ['in sRGB gamut', r.gamut]]),
  );

  let spoken = '';
  return {
    update(values) {
      const s = stateOf(values);
      const c = compute(s);
      cube.update(s.rgb);
      mixing.update(s.rgb, c.cmy);
      hexcone.update(s.rgb, c.hsv);
      swatches.update(s.rgb, c.yiq[0]);
      r.c.set(c.cmy[0]); r.m.set(c.cmy[1]); r.y.set(c.cmy[2]);
      r.h.set(c.hsv.h); r.s.set(c.hsv.s); r.v.set(c.hsv.v);
      r.yy.set(c.yiq[0]); r.yi.set(c.yiq[1]); r.yq.set(c.yiq[2]);
      r.displayed.set(c.displayed);
      r.corrected.set(c.corrected);
      r.X.set(c.xyz[0]); r.Y.set(c.xyz[1]); r.Z.set(c.xyz[2]);
      r.cx.set(c.xy[0]); r.cy.set(c.xy[1]);
      r.dxyz.set(Math.max(...c.xyz.map((v, i) => Math.abs(v - c.xyzMetamer[i]!))));
      r.diff.set(Math.max(...c.spectrum.map((v, i) => Math.abs(v - c.metamer[i]!))));
      r.gamut.set(c.srgb.inGamut ? 1 : 0);

      const g = s.gamma;
      monitor.line('raw', sampleUniform((a) => Math.pow(a, g), 0, 1, 200), { stroke: '#c0392b', 'stroke-width': 2.5 });
      monitor.line('correction', sampleUniform((a) => Math.pow(a, 1 / g), 0, 1, 200), { stroke: '#0b5cad', 'stroke-width': 2.5 });
      monitor.line('identity', [[0, 0], [1, 1]], { stroke: '#555', 'stroke-width': 1.5, 'stroke-dasharray': '5 4' });
      monitor.vline('a', s.a); // unlabelled: in a narrow column its label left the points' labels no room (a is the x axis, the caption and the control)
      // the values only: a^(1/γ) = … did not fit beside its point in a stage's narrow column (the caption names the colours)
      monitor.point('displayed', s.a, c.displayed, formatNumber(c.displayed, 3), { fill: '#c0392b', r: 6 });
      monitor.point('corrected', s.a, c.corrected, formatNumber(c.corrected, 3), { fill: '#0b5cad', r: 6 });
      monitorCaption.textContent = `Red: the monitor shows a^γ (γ = ${formatNumber(g)}): a = ${formatNumber(s.a)} (the vertical line) is displayed at ${formatNumber(c.displayed * 100, 3)} % of the maximum, the red point. Blue: gamma correction sends a^(1/γ) instead, the blue point. Dashed: the two together, (a^(1/γ))^γ = a.`;
      gradientScene.gamma = g;
      falloffScene.gamma = g;
      // only γ moves them: a colour or a dragged in the cube leaves both as they are
      gradient.drawUnlessShown();
      falloff.drawUnlessShown();

      spectra.line('s1', WAVELENGTHS.map((l, i) => [l, c.spectrum[i]!] as const), { stroke: '#111', 'stroke-width': 2.5 });
      spectra.line('s2', WAVELENGTHS.map((l, i) => [l, c.metamer[i]!] as const), { stroke: '#7b3fa0', 'stroke-width': 3, 'stroke-dasharray': '7 4' });
      pairLine.replaceChildren('Both spectra look like this: ', swatchOf(css(c.srgb.rgb)), ` sRGB (${c.srgb.rgb.map((v) => v.toFixed(3)).join(', ')})${c.srgb.inGamut ? '' : ', clamped: the colour lies outside the sRGB gamut'}.`);
      xy.point('pair', c.xy[0], c.xy[1], '', { fill: '#7b3fa0', r: 6 });
      xy.point('yours', c.xyColour[0], c.xyColour[1], '', { fill: css(s.rgb), stroke: '#111', 'stroke-width': 2, r: 6 });
      spoken = `c ${c.cmy[0].toFixed(2)}, m ${c.cmy[1].toFixed(2)}, y ${c.cmy[2].toFixed(2)}; hue ${c.hsv.h.toFixed(0)} degrees; luminance ${c.yiq[0].toFixed(2)}; displayed ${c.displayed.toFixed(3)}`;
    },
    announce: () => spoken,
    dispose() {
      // the views (and their scenes) are disposed by the host
    },
  };
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['rgb', 'monitor_gamma', 'a'], mount };
export default panel;
