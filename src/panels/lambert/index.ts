import { provideChunks } from '../../gl/sources.ts';
import { SURFACE_SHADERS } from '../surface-shaders.ts';
import { belowOneLevelNote } from '../../model/honesty.ts';
import { lambertRatio } from '../../model/lambert.ts';
import { Plot } from '../../plot/plot.ts';
import { sampleUniform } from '../../plot/sample.ts';
import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h } from '../../ui/dom.ts';
import { showHonestyNotes } from '../../ui/honesty.ts';
import { formatNumber, formatPercent } from '../../ui/format.ts';
import { ROLE_COLOURS } from '../../ui/palette.ts';
import { readoutList } from '../../ui/readout.ts';
import { BeamDiagram } from './beam.ts';
import { LECTURE_TABLE, readouts, type LambertState } from './model.ts';
import { LambertScene } from './scene.ts';
import { schema } from './schema.ts';
import { summary } from './summary.ts';

function mount(host: PanelHost<LambertState>): PanelInstance<LambertState> {
  provideChunks(SURFACE_SHADERS);
  const beam = new BeamDiagram((theta) => host.set({ theta }));

  const plot = new Plot({
    name: 'cosine',
    title: 'E₀ / E against the angle of incidence θ',
    width: 460,
    height: 260,
    x: { domain: [-180, 180], label: 'θ (degrees from the normal)', ticks: [-180, -135, -90, -45, 0, 45, 90, 135, 180] },
    y: { domain: [-1.05, 1.2], label: 'E₀ / E', ticks: [-1, -0.5, 0, 0.5, 1] },
  });
  plot.hline('zero', 0);
  const plotFigure = h('figure', { class: 'plot-figure' }, plot.element, h('figcaption', { text: 'Slide 55: E₀ = E · cos θ. E is the energy per unit area the beam carries (what a surface facing it receives), E₀ what the surface tilted θ from the beam receives per unit area. Points: the lecture’s table (0° → 100 %, 30° → 87 %, 60° → 50 %, 85° → 9 %).' }));

  const view = host.view('sphere', 'Lambertian sphere', { primary: true });
  host.figure(plotFigure);
  host.figure(beam.element);
  view.element.append(h('div', { class: 'view-mark centre-mark', 'aria-hidden': 'true' }));
  view.element.append(h('figcaption', { text: 'The marked centre faces you; the light makes angle θ with its normal, so it shows k_d · I · cos θ.' }));
  const scene = new LambertScene();
  view.setScene(scene);

  const ratio = host.readout('ratio', 'E₀ / E', (x) => `${formatNumber(x, 4)} (${formatPercent(x, 3)})`);
  const diffuse = host.readout('diffuse', 'I_diffuse = k_d · I_light · E₀/E', (x) => formatNumber(x, 4));
  host.side.append(readoutList([['E₀ / E = cos θ', ratio], ['I_diffuse', diffuse]]));

  const table = h('table', { class: 'lecture-table' }, h('caption', { text: 'The lecture’s table against cos θ' }), h('tr', {}, h('th', { text: 'θ' }), h('th', { text: 'lecture' }), h('th', { text: 'cos θ' })));
  for (const [deg, pct] of LECTURE_TABLE) table.append(h('tr', {}, h('td', { text: `${deg}°` }), h('td', { text: `${pct} %` }), h('td', { text: formatPercent(lambertRatio(deg), 4) })));
  host.side.append(table);
  host.side.append(h('p', { class: 'note', text: 'Why only 0° to 90°? Beyond 90° the light is behind the surface and n·l is negative. Turn the clamp off to see that “negative light”, drawn in blue in the view and below zero in the plot.' }));

  let spoken = '';
  return {
    async update(s) {
      spoken = `n·l = ${readouts(s).ratio.toFixed(2).replace('-', '−')}, ${formatNumber(Math.abs(s.theta))} degrees from the normal${s.theta < 0 ? ' on the other side' : ''}`;
      beam.update(s.theta);
      const r = readouts(s);
      ratio.set(r.ratio);
      diffuse.set(r.diffuse);
      // grazing light the 8-bit frame cannot show: say so next to θ (issue 7)
      const lit = r.diffuse * Math.max(s.light[0] * s.surface[0], s.light[1] * s.surface[1], s.light[2] * s.surface[2]);
      showHonestyNotes(host.root, ['theta'], [belowOneLevelNote('theta', lit, 'The centre', s.gamma)]);
      const curve = sampleUniform((t) => lambertRatio(t, s.clamp), -180, 180, 720);
      plot.line('curve', curve, { stroke: ROLE_COLOURS.curve, 'stroke-width': 2.5 });
      if (!s.clamp) {
        // the negative lobe on its own, in the false colour of the view (NaN breaks the line)
        const neg = sampleUniform((t) => (lambertRatio(t, false) < 0 ? lambertRatio(t, false) : NaN), -180, 180, 720);
        plot.line('negative', neg, { stroke: '#0080ff', 'stroke-width': 4 });
      }
      else plot.remove('negative');
      LECTURE_TABLE.forEach(([deg, pct], i) => plot.point(`table${i}`, deg, pct / 100, `${pct} %`, { fill: '#555' }));
      plot.vline('theta', s.theta, `θ = ${formatNumber(s.theta)}°`);
      plot.point('current', s.theta, r.ratio, '', { fill: ROLE_COLOURS.mark, r: 6 });
      scene.state = s;
      scene.gamma = s.gamma;
      view.draw();
    },
    announce: () => spoken,
    dispose() {
      // the view (and its scene) is disposed by the host
    },
  };
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['theta', 'kd', 'clamp'], mount };
export default panel;
