import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import { Animation } from '../../ui/motion.ts';
import { readoutList } from '../../ui/readout.ts';
import { RasterDiagram } from './diagram.ts';
import { compute, degenerateNotice, stateOf, type RasterResult, type RasterState, type RasterValues } from './model.ts';
import './raster.css';
import { schema } from './schema.ts';
import { summary } from './summary.ts';

const f4 = (x: number): string => formatNumber(x, 4);

function mount(host: PanelHost<RasterValues>): PanelInstance<RasterValues> {
  const diagram = new RasterDiagram((name, at) => host.set({ [name]: at }));
  const loopText = h('span');
  let state: RasterState | null = null;
  let result: RasterResult | null = null;
  let gamma = false;

  // slide 12's bounding-box loop, one pixel at a time: off by default, never started by itself
  let step = 0;
  const loop = new Animation('the bounding-box loop', (dt) => {
    if (!state || !result) return false;
    const n = result.cover.pixels.length;
    step += Math.max(20, n / 8) * dt; // the whole box in about 8 s, at least 20 pixels a second
    const k = Math.min(n, Math.floor(step));
    diagram.showPixels(k);
    const at = result.cover.pixels[k - 1];
    const covered = result.cover.pixels.slice(0, k).filter((q) => q.covered).length;
    loopText.textContent = at ? `Loop at pixel (${at.x}, ${at.y}): ${k} of ${n} tested, ${covered} covered.` : '';
    if (k >= n) {
      diagram.showPixels(null);
      return false;
    }
  });
  loop.button.addEventListener('click', () => {
    if (loop.playing) step = 0;
  });

  host.figure(
    h(
      'figure',
      { class: 'diagram raster-figure' },
      diagram.element,
      h('figcaption', {}, 'Each cell is a pixel, its centre dotted (y grows downward). Orange dashes: the bounding box, the only pixels the loop tests (slide 12); filled: those whose centre is inside under the top-left rule. Tinted: the sub-triangles A_P1, A_P2, A_P3 (slide 16). Blue: the scanline through p and its edge points. Drag p1, p2, p3 and p. ', loop.button, ' ', loopText),
    ),
    { primary: true },
  );

  const r = {
    alpha: host.readout('alpha', 'α = A_P1 / A', f4),
    beta: host.readout('beta', 'β = A_P2 / A', f4),
    gamma: host.readout('gamma', 'γ = A_P3 / A', f4),
    sum: host.readout('sum', 'α + β + γ', (x) => formatNumber(x, 12)),
    area: host.readout('area', 'A, the triangle’s area (px²)', f4),
    inside: host.readout('inside', 'inside: α, β, γ ≥ 0', (x) => (x ? '1 (inside)' : '0 (outside)')),
    red: host.readout('r', 'r = α r1 + β r2 + γ r3', f4),
    green: host.readout('g', 'g', f4),
    blue: host.readout('b', 'b', f4),
    scanR: host.readout('scan_r', 'r along the scanline', f4),
    scanG: host.readout('scan_g', 'g along the scanline', f4),
    scanB: host.readout('scan_b', 'b along the scanline', f4),
    tested: host.readout('tested', 'pixels tested (the bounding box)', (x) => String(x)),
    covered: host.readout('covered', 'pixels covered', (x) => String(x)),
    perspR: host.readout('persp_r', 'r, perspective-correct', f4),
    perspG: host.readout('persp_g', 'g, perspective-correct', f4),
    perspB: host.readout('persp_b', 'b, perspective-correct', f4),
    affineR: host.readout('affine_r', 'r, affine', f4),
    affineG: host.readout('affine_g', 'g, affine', f4),
    affineB: host.readout('affine_b', 'b, affine', f4),
    swim: host.readout('swim', 'largest difference, perspective − affine', f4),
  };
  const scanNote = h('p', { class: 'note' });
  const perspNote = h('p', { class: 'note' });
  host.side.append(
    h('h2', { text: 'Barycentric coordinates (slides 14–16)' }),
    h('p', { class: 'note', text: 'p = α p1 + β p2 + γ p3 with α + β + γ = 1; α is the area of the triangle with p in place of p1, over the whole area. Inside exactly when all three are ≥ 0.' }),
    readoutList([['α', r.alpha], ['β', r.beta], ['γ', r.gamma], ['α + β + γ', r.sum], ['area A', r.area], ['inside', r.inside]]),
    h('h2', { text: 'The colour at p, barycentric and bilinear (slides 13, 15)' }),
    readoutList([['r (barycentric)', r.red], ['g', r.green], ['b', r.blue], ['r (scanline)', r.scanR], ['g', r.scanG], ['b', r.scanB]]),
    scanNote,
    h('h2', { text: 'The bounding-box loop (slide 12)' }),
    readoutList([['tested', r.tested], ['covered', r.covered]]),
    h('h2', { text: 'Perspective against affine (slides 93–94)' }),
    perspNote,
    readoutList([['r, perspective', r.perspR], ['r, affine', r.affineR], ['g, perspective', r.perspG], ['g, affine', r.affineG], ['b, perspective', r.perspB], ['b, affine', r.affineB], ['largest difference', r.swim]]),
  );

  let spoken = '';
  return {
    update(values) {
      loop.pause();
      loopText.textContent = '';
      state = stateOf(values);
      gamma = values.gamma;
      result = compute(state);
      const res = result;
      const b = res.bary;
      host.notify(b.degenerate ? degenerateNotice(state) : null, 'raster-degenerate');
      r.alpha.set(b.alpha);
      r.beta.set(b.beta);
      r.gamma.set(b.gamma);
      r.sum.set(b.alpha + b.beta + b.gamma);
      r.area.set(Math.abs(b.area));
      r.inside.set(b.inside ? 1 : 0);
      r.red.set(res.colour[0]);
      r.green.set(res.colour[1]);
      r.blue.set(res.colour[2]);
      const scan = res.scan?.value ?? res.colour;
      r.scanR.set(scan[0]);
      r.scanG.set(scan[1]);
      r.scanB.set(scan[2]);
      scanNote.textContent = !res.scan
        ? 'No scanline interpolation: the triangle has no area, so its edges do not bound a span. The barycentric value is shown in its place.'
        : `Along the edges at y = ${formatNumber(state.p[1])}: x = ${formatNumber(res.scan.left.x, 3)} and x = ${formatNumber(res.scan.right.x, 3)}; then across to x = ${formatNumber(state.p[0])}. ${res.scan.extrapolated ? 'p is outside the span, so both steps extrapolate along the edge lines: still the same affine function.' : 'The same value as the barycentric one: both are the one affine function of x and y.'}`;
      r.tested.set(res.cover.tested);
      r.covered.set(res.cover.covered);
      r.perspR.set(res.perspColour[0]);
      r.perspG.set(res.perspColour[1]);
      r.perspB.set(res.perspColour[2]);
      r.affineR.set(res.colour[0]);
      r.affineG.set(res.colour[1]);
      r.affineB.set(res.colour[2]);
      r.swim.set(Math.max(...[0, 1, 2].map((c) => Math.abs(res.perspColour[c]! - res.colour[c]!))));
      perspNote.textContent = res.perspective || b.degenerate
        ? `The vertices lie at depths w = ${state.depths.map((w) => formatNumber(w)).join(', ')}. Screen-space (affine) weights are linear on the screen; the perspective-correct ones weight each vertex by 1/w and renormalise. With equal depths they agree; otherwise colours "swim" as the view moves.`
        : 'p lies on the vanishing line of the triangle’s plane (α/w1 + β/w2 + γ/w3 = 0): the perspective-correct value is undefined there, and the affine one is shown.';
      diagram.update(state, res, gamma);
      spoken = `alpha ${b.alpha.toFixed(2)}, beta ${b.beta.toFixed(2)}, gamma ${b.gamma.toFixed(2)}, ${b.inside ? 'inside' : 'outside'}; ${res.cover.covered} of ${res.cover.tested} pixels covered`;
    },
    announce: () => spoken,
    dispose() {
      loop.dispose();
    },
  };
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['p', 'fill', 'w2'], mount };
export default panel;
