import './accuracy.css';
import { Plot } from '../../plot/plot.ts';
import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h, svg } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import { readoutList } from '../../ui/readout.ts';
import { provideAccuracyShaders } from './chunks.ts';
import type * as Hook from './hook.ts';
import type * as Lesson from './lesson.ts';
import type { TimedPoint } from './lesson.ts';
import { NARROW, paretoFront, relativeSpread, timeUntilNarrow, type Spread } from './metrics.ts';
import { MESH_IDS, METHODS, meshSpec, triangles, type AccuracyState, type Method } from './model.ts';
import { AccuracyScene, type Measurement, type Sweep } from './scene.ts';
import { schema } from './schema.ts';
import { ErrorImage } from './view.ts';
import { summary } from './summary.ts';

const COLOURS: Record<Method, string> = { flat: '#c0392b', gouraud: '#b35900', phong: '#0b5cad' };
const METRIC_LABEL = { rmse: 'RMSE', max: 'max error', p99: '99th percentile error' } as const;
/**
 * Samples per round, draws per CPU sample, and the most rounds per point: a point is timed in
 * rounds until the IQR of its samples is at most NARROW of their median, or ROUNDS rounds are
 * taken (then it is marked as not narrow).
 */
export const REPEATS = 5;
export const BATCH = 2;
export const ROUNDS = 4;

/** A measured point with the quartiles of its draw time. */
type Point = Measurement & Spread & TimedPoint;
type TimedSweep = Omit<Sweep, 'points'> & { points: Point[] };

export function errorOf(p: Measurement, metric: AccuracyState['metric']): number {
  return metric === 'rmse' ? p.rmse : metric === 'max' ? p.maxerr : p.p99;
}

function shortCount(t: number): string {
  return t >= 1000 ? `${formatNumber(t / 1000, 2)}k` : String(t);
}

/** Decade tick labels: 0.01 … 100 as decimals, smaller and larger as powers of ten. */
function decade(x: number): string {
  const k = Math.round(Math.log10(x));
  return k >= -2 && k <= 3 ? String(Number(x.toPrecision(1))) : `1e${k}`;
}

function decadeDomain(values: number[], floor: number): [number, number] {
  const v = values.map((x) => Math.max(x, floor));
  const lo = Math.pow(10, Math.floor(Math.log10(Math.min(...v))));
  const hi = Math.pow(10, Math.ceil(Math.log10(Math.max(...v) * 1.0001)));
  return [lo, hi > lo ? hi : lo * 10];
}

/**
 * How long the controls must rest before the other points are measured: while a slider is
 * dragged (a change a frame) or a key held, each change shows its own point and nothing else
 * competes for the main thread or the GPU.
 */
const QUIET_MS = 150;

function mount(host: PanelHost<AccuracyState>): PanelInstance<AccuracyState> {
  provideAccuracyShaders();

  const plot = new Plot({
    name: 'error-time',
    title: 'Error against draw time, one curve per shading method',
    width: 560,
    height: 380,
    x: { domain: [0.01, 100], label: 'draw time (ms, log)', log: true, format: decade },
    y: { domain: [1e-4, 1], label: 'error (log)', log: true, format: decade },
  });
  plot.element.setAttribute('role', 'group'); // its points are buttons: not a flat image
  const plotCaption = h('figcaption');
  const legend = h('p', { class: 'legend' });
  for (const m of METHODS) {
    const item = h('span', { class: 'legend-item', text: `● ${m}` });
    item.style.color = COLOURS[m]; // CSSOM, not a style attribute: allowed under a strict CSP
    legend.append(item, ' ');
  }
  legend.append(h('span', { class: 'legend-item', text: '○ icosphere · ● UV sphere · wide band: the Pareto front' }));
  host.figure(h('figure', { class: 'plot-figure' }, plot.element, legend, plotCaption), { primary: true });

  const view = host.view('shaded', 'Selected shading method and tessellation');
  const viewCaption = h('figcaption');
  view.element.append(viewCaption);
  const scene = new AccuracyScene();
  view.setScene(scene);

  const errorImage = new ErrorImage();
  host.figure(errorImage.element);

  /** an error, and the same in 8-bit levels */
  const levels = (x: number): string => `${formatNumber(x)} (${formatNumber(x * 255, 3)}/255)`;
  const rmse = host.readout('rmse', 'RMSE of the selected point', levels);
  const maxerr = host.readout('maxerr', 'Largest interior error of the selected point', levels);
  const ms = host.readout('ms', 'Median draw time of the selected point', (x) => `${formatNumber(x)} ms`);
  const tris = host.readout('triangles', 'Triangles of the selected point', (x) => String(x));
  const p99 = host.readout('p99', '99th percentile error', (x) => formatNumber(x));
  const hl = host.readout('highlight', 'Largest error in the highlight', (x) => formatNumber(x));
  const sil = host.readout('silhouette', 'Silhouette difference', (x) => `${x} px`);
  const q1 = host.readout('ms-q1', 'Draw time, lower quartile', (x) => formatNumber(x));
  const q3 = host.readout('ms-q3', 'Draw time, upper quartile', (x) => `${formatNumber(x)} ms`);
  /** the selected point's spread, for the words of its readout */
  let selSpread: Spread | null = null;
  /** the error image on show */
  let shownImage: Float32Array | null = null;
  const spread = host.readout('spread', 'Draw time, IQR / median', (x) => `${formatNumber(100 * x, 2)} %${selSpread?.narrow ? ', narrow' : ': not narrow'}`);
  const samples = host.readout('samples', 'Timing samples', (x) => `${x} samples`);
  /** where the median is 0 (draws under the clock's resolution) IQR / median has no value */
  const spreadNone = h('span', { text: 'none (median 0)' });
  spreadNone.hidden = true;
  // measured numbers: hidden until a sweep has measured them (never without WebGL2)
  const measured = readoutList([['RMSE', rmse], ['max error', maxerr], ['draw time (median)', ms], ['quartiles', q1], ['IQR / median', spread], ['triangles', tris], ['99th percentile', p99], ['highlight peak error', hl], ['silhouette area', sil]]);
  // one line each: the quartiles as a range, the spread with its sample count
  q1.element.after(' – ', q3.element);
  spread.element.after(spreadNone, ' (', samples.element, ')');
  measured.hidden = true;
  host.side.append(measured);
  const lesson = h('p', { class: 'note lesson', 'data-lesson': '' });
  host.side.append(lesson);
  const rendererText = h('p', { class: 'note', 'data-renderer': '' });
  rendererText.hidden = true;
  host.side.append(rendererText);
  const status = h('p', { class: 'note', 'data-status': '' });
  host.side.append(status);
  host.side.append(
    h('p', {
      class: 'note',
      text: 'The reference is not a mesh: each pixel intersects its view ray with the true sphere and lights the exact normal. Errors are measured where both cover the pixel; the silhouette difference is counted apart, and so is the highlight (where the reference highlight is above 1 % of its peak).',
    }),
  );

  const table = h('table', { class: 'accuracy-table', 'data-table': 'points' });
  const tableBox = h('div', { class: 'table-box' }, table);
  host.figure(tableBox);

  let generation = 0;
  /** the sentences under the plot: loaded with the first finished sweep */
  let sentences: typeof Lesson | null = null;

  const select = (method: Method, mesh: string): void => host.set({ method, mesh });

  function drawTable(sw: TimedSweep, s: AccuracyState): void {
    const head = h('tr', {}, ...['method', 'mesh', 'triangles', 'time q1 (ms)', 'time median (ms)', 'time q3 (ms)', 'spread', 'RMSE', 'max', 'p99', 'highlight peak', 'silhouette (px)'].map((t) => h('th', { scope: 'col', text: t })));
    const rows = sw.points.map((p) => {
      const tr = h(
        'tr',
        { 'data-method': p.method, 'data-mesh': p.mesh, class: p.method === s.method && p.mesh === s.mesh ? 'selected' : '', tabindex: 0 },
        h('td', { text: p.method }),
        h('td', { text: p.mesh }),
        h('td', { text: String(p.triangles) }),
        h('td', { text: formatNumber(p.q1) }),
        h('td', { text: formatNumber(p.median) }),
        h('td', { text: formatNumber(p.q3) }),
        h('td', { text: p.narrow ? 'narrow' : 'wide', class: p.narrow ? '' : 'wide' }),
        h('td', { text: formatNumber(p.rmse) }),
        h('td', { text: formatNumber(p.maxerr) }),
        h('td', { text: formatNumber(p.p99) }),
        h('td', { text: formatNumber(p.highlightMax) }),
        h('td', { text: String(p.silhouette) }),
      );
      const pick = (): void => select(p.method, p.mesh);
      tr.addEventListener('click', pick);
      tr.addEventListener('keydown', (e) => {
        if (e.key === 'Enter' || e.key === ' ') {
          e.preventDefault();
          pick();
        }
      });
      return tr;
    });
    table.replaceChildren(h('caption', { text: `Every point at ${sw.size} × ${sw.size} px. Click a row or a point to select it.` }), head, ...rows);
  }

  function drawPlot(sw: TimedSweep, s: AccuracyState): void {
    const err = (p: Measurement): number => Math.max(errorOf(p, s.metric), 1e-5);
    const t = (p: Measurement): number => Math.max(p.ms, 1e-3);
    plot.setAxis('x', { domain: decadeDomain(sw.points.map(t), 1e-3), label: `draw time at ${sw.size}² px (ms, log; ${sw.source === 'gpu-timer' ? 'GPU timer' : 'CPU time to a 1-pixel readPixels'})`, log: true, format: decade });
    plot.setAxis('y', { domain: decadeDomain(sw.points.map(err), 1e-5), label: `${METRIC_LABEL[s.metric]} (log)`, log: true, format: decade });
    for (const id of [...plot.element.querySelectorAll('[data-layer]')].map((e) => e.getAttribute('data-layer')!)) plot.remove(id);
    const front = paretoFront(sw.points.map((p) => ({ ms: t(p), err: err(p) })));
    plot.line('pareto', front.map((i) => [t(sw.points[i]!), err(sw.points[i]!)] as const), { stroke: '#2e8b57', 'stroke-width': 9, 'stroke-opacity': 0.25, 'stroke-linejoin': 'round' });
    for (const m of METHODS) {
      const pts = sw.points.filter((p) => p.method === m).sort((a, b) => a.triangles - b.triangles);
      plot.line(`curve-${m}`, pts.map((p) => [t(p), err(p)] as const), { stroke: COLOURS[m], 'stroke-width': 1.5 });
    }
    // interquartile bars on the time axis (x), under the points; dashed where not narrow
    for (const p of sw.points) {
      const selected = p.method === s.method && p.mesh === s.mesh;
      const id = `iqr-${p.method}-${p.mesh}`;
      plot.xInterval(id, Math.max(p.q1, 1e-3), Math.max(p.q3, 1e-3), err(p), { stroke: COLOURS[p.method], 'stroke-width': selected ? 2.5 : 1.5, ...(p.narrow ? {} : { 'stroke-dasharray': '4 2' }) }, selected ? 20 : 12);
      const g = plot.element.querySelector(`[data-layer="${id}"]`);
      g?.setAttribute('data-iqr', `${p.method}:${p.mesh}`);
      g?.setAttribute('data-q1', String(p.q1));
      g?.setAttribute('data-q3', String(p.q3));
      g?.setAttribute('data-spread', p.narrow ? 'narrow' : 'wide');
    }
    sw.points.forEach((p, i) => {
      const id = `pt-${p.method}-${p.mesh}`;
      const ico = meshSpec(p.mesh).kind === 'ico';
      const selected = p.method === s.method && p.mesh === s.mesh;
      plot.point(id, t(p), err(p), p.method === 'phong' ? shortCount(p.triangles) : '', { fill: ico ? '#fff' : COLOURS[p.method], stroke: COLOURS[p.method], 'stroke-width': 2, r: selected ? 7 : 4, ...(p.narrow ? {} : { 'stroke-dasharray': '2 1.5' }) });
      const g = plot.element.querySelector(`[data-layer="${id}"]`);
      if (!g) return;
      g.setAttribute('data-point', `${p.method}:${p.mesh}`);
      g.setAttribute('data-spread', p.narrow ? 'narrow' : 'wide');
      g.append(svg('title', {}, `${p.method === 'phong' ? `${shortCount(p.triangles)}: ` : ''}${p.method}, ${p.mesh}: ${p.triangles} triangles, ${formatNumber(p.q1)}–${formatNumber(p.median)}–${formatNumber(p.q3)} ms${p.narrow ? '' : ' (wide)'}, ${METRIC_LABEL[s.metric]} ${formatNumber(errorOf(p, s.metric))}`));
      g.setAttribute('data-pareto', front.includes(i) ? '1' : '0');
      g.setAttribute('tabindex', '0');
      g.setAttribute('role', 'button');
      (g as SVGElement).style.cursor = 'pointer';
      g.addEventListener('click', () => select(p.method, p.mesh));
      g.addEventListener('keydown', (e) => {
        if ((e as KeyboardEvent).key === 'Enter' || (e as KeyboardEvent).key === ' ') {
          e.preventDefault();
          select(p.method, p.mesh);
        }
      });
    });
    const sel = sw.points.find((p) => p.method === s.method && p.mesh === s.mesh);
    if (sel) plot.point('selected-ring', t(sel), err(sel), '', { fill: 'none', stroke: '#111', 'stroke-width': 2, r: 11 });
    plotCaption.textContent = `Lower left is better. The wide green band is the Pareto front: the points that no other point beats on both time and ${METRIC_LABEL[s.metric]}. Bars: interquartile range of the draw time; dashed where wide (${sw.points.filter((p) => !p.narrow).length} of ${sw.points.length}).`;
    lesson.textContent = sentences?.lessonOf(sw.points, front.map((i) => sw.points[i]!)) ?? '';
    rendererText.textContent = sentences?.rendererNote(scene.renderer) ?? `Renderer: ${scene.renderer || 'not named by this browser'}.`;
  }

  /**
   * The panel never blocks on its sweep (39 points, seconds at large sizes on a software GPU):
   * a change measures the selected point first, shows its picture and readouts (data-ready),
   * and measures the other points afterwards, one at a time, drawing each into the plot and the
   * table as it lands (data-sweep="running", then "done"). A newer state cancels the rest; each
   * state's finished sweep is kept, so going back to it is immediate.
   *
   * GL work is one thing at a time (`exclusive`): a point's timing never interleaves with a draw.
   */
  let gate: Promise<unknown> = Promise.resolve();
  const exclusive = <T>(f: () => Promise<T>): Promise<T> => {
    const r = gate.then(f);
    gate = r.catch(() => undefined);
    return r;
  };
  /** finished sweeps by state (the most recent few: a point's image is size² floats) */
  const finished = new Map<string, TimedSweep>();
  const KEEP = 8;
  /** the state being swept now, and the points it has so far */
  let partial: { key: string; sweep: TimedSweep } | null = null;
  let background = '';
  const keyOf = (s: AccuracyState): string => `${s.model}|${s.n}|${s.light}|${s.size}`;
  const has = (sw: TimedSweep, method: Method, mesh: string): boolean => sw.points.some((p) => p.method === method && p.mesh === mesh);
  /** the sweep with these points added (a point measured twice, in the foreground and behind, counts once) */
  const merged = (sw: TimedSweep, more: TimedSweep): TimedSweep => ({ ...sw, points: [...sw.points, ...more.points.filter((p) => !has(sw, p.method, p.mesh))] });
  /** the sweep's points in the table's order (mesh by mesh, method by method) */
  const ordered = (sw: TimedSweep): TimedSweep => ({ ...sw, points: MESH_IDS.flatMap((m) => METHODS.flatMap((t) => sw.points.filter((p) => p.mesh === m && p.method === t))) });

  /** each point's timing, by size, model, method and mesh (n and the light change the picture, not the work) */
  const spreads = new Map<string, Spread>();
  const spreadKey = (s: AccuracyState, method: Method, mesh: string): string => `${s.size}|${s.model}|${method}|${mesh}`;
  /**
   * Work for `gen` is still wanted. A background point is also dropped as soon as the controls
   * ask for another state (not at the next frame's update, which bumps the generation), so a
   * change's own first point never waits behind the old state's points.
   */
  const live = (gen: number): boolean => gen === generation && view.available && (!partial || partial.key === keyOf(host.values()));
  /** rounds of REPEATS samples until narrow or ROUNDS rounds; the page breathes between rounds */
  const timeSpread = (s: AccuracyState, method: Method, mesh: string, gen: number): Promise<Spread | null> =>
    timeUntilNarrow(
      async () => {
        await new Promise((r) => setTimeout(r, 0));
        if (!live(gen)) return null; // checked just before the GL work: a closed panel creates nothing
        return (await scene.timeOnce(s.size, { method, mesh }, true, REPEATS, BATCH)).samples;
      },
      { maxRounds: ROUNDS, limit: NARROW },
    );

  const measureOne = (s: AccuracyState, method: Method, mesh: string, gen: number): Promise<TimedSweep | null> =>
    exclusive(async () => {
      if (!live(gen)) return null;
      scene.state = { model: s.model, n: s.n, light: s.light };
      const key = spreadKey(s, method, mesh);
      let sp = spreads.get(key);
      if (!sp) {
        const t = await timeSpread(s, method, mesh, gen);
        if (!t || !live(gen)) return null;
        spreads.set(key, (sp = t));
      }
      const e = scene.errors(s.size, method, mesh);
      const point: Point = { ...e, ...sp, method, mesh, triangles: triangles(meshSpec(mesh)), ms: sp.median, msIqr: sp.q3 - sp.q1, msMin: sp.min, msMax: sp.max };
      return { size: s.size, ...scene.readback, points: [point] };
    });

  const update = async (s: AccuracyState): Promise<void> => {
    const key = keyOf(s);
    if (partial && partial.key !== key) {
      generation++; // abandon the sweep of an older state
      partial = null;
    }
    const gen = generation;
    scene.state = { model: s.model, n: s.n, light: s.light };
    scene.selected = { method: s.method, mesh: s.mesh };
    // the view cannot draw (no WebGL2, a shader error): nothing is measured
    const unavailable = (): false => {
      status.textContent = 'Nothing can be measured without WebGL2.';
      host.root.dataset.sweep = 'none';
      return false;
    };
    const draw = async (): Promise<boolean> => (await exclusive(async () => view.available && view.draw())) || unavailable();
    if (!view.available) {
      unavailable();
      return;
    }
    rendererText.hidden = false;
    let sw = finished.get(key) ?? (partial?.key === key ? partial.sweep : null);
    const known = !!sw && has(sw, s.method, s.mesh);
    // The view is drawn first where the point is known or must still be timed (rounds of draws,
    // with breaths between), so the picture shows at once. Where only its errors are new (n or
    // the light changed), it is drawn after they are read back: the GPU then draws it while the
    // CPU makes the readouts, instead of the readback waiting for it (at 1280×720 on this
    // machine's SwiftShader, a 1-pixel readback after each draw gave the 360² view 9 ms, the
    // 256² method 5 ms and the error pass 3 ms).
    const viewFirst = known || !spreads.has(spreadKey(s, s.method, s.mesh));
    if (viewFirst && !(await draw())) return;
    if (!sw || !has(sw, s.method, s.mesh)) {
      status.textContent = 'Measuring the selected point…';
      const first = await measureOne(s, s.method, s.mesh, gen);
      if (!first || gen !== generation) return; // a newer state is on its way
      sw = sw ? merged(sw, first) : first;
      partial = { key, sweep: sw };
    }
    if (!viewFirst && !(await draw())) return;
    const shown = sw;
    await exclusive(async () => show(shown, s));
    if (!finished.has(key)) void sweepRest(key, gen);
  };

  /** The other points of this state, one at a time, each shown as it lands. */
  async function sweepRest(key: string, gen: number): Promise<void> {
    if (background === key) return;
    background = key;
    let first = true;
    try {
      for (const mesh of MESH_IDS) {
        for (const method of METHODS) {
          if (gen !== generation || partial?.key !== key) return;
          if (has(partial.sweep, method, mesh)) continue;
          // one point a task, the first once the controls have rested: a change that comes
          // meanwhile cancels the sweep, and one that comes later waits for one point at most
          await new Promise((r) => setTimeout(r, first ? QUIET_MS : 0));
          first = false;
          if (gen !== generation || partial?.key !== key) return;
          const r = await measureOne(host.values(), method, mesh, gen);
          if (!r || gen !== generation || partial?.key !== key) return;
          const part = (partial.sweep = merged(partial.sweep, r));
          await exclusive(async () => show(part, host.values()));
        }
      }
      // not needed before the sweep is done; a failed load leaves the sentence out, nothing else
      sentences ??= await import('./lesson.ts').catch(() => null);
      if (gen !== generation || partial?.key !== key) return;
      const done = ordered(partial!.sweep);
      finished.set(key, done);
      while (finished.size > KEEP) finished.delete(finished.keys().next().value!);
      partial = null;
      await exclusive(async () => show(done, host.values()));
    } finally {
      if (background === key) background = '';
    }
  }

  // (update() has drawn the view for this state; the measurements draw offscreen only)
  function show(part: TimedSweep, s: AccuracyState): void {
    const total = MESH_IDS.length * METHODS.length;
    const complete = part.points.length >= total;
    const sw = complete ? part : ordered(part);
    host.root.dataset.sweep = complete ? 'done' : 'running';
    status.textContent =
      (complete ? '' : `Measured ${sw.points.length} of ${total} points; the rest follow (the controls stay live). `) +
      (sw.source === 'gpu-timer' ? 'Times: GPU time of one draw (EXT_disjoint_timer_query_webgl2), disjoint frames discarded.' : 'Times: CPU time around a batch of draws ended by a 1-pixel readPixels (this browser has no GPU timer), so they include driver overhead.') +
      (sw.float ? ' Errors from a 32-bit float readback.' : ' Errors from an 8-bit readback (no EXT_color_buffer_float): steps below 1/255 are not resolved.') +
      ` Each point is timed until its IQR is within ${100 * NARROW} % of its median (plotted), or for ${REPEATS * ROUNDS} samples (then wide). Times are measured once per size and model: n and the light change the picture, not the work.`;
    const sel = sw.points.find((p) => p.method === s.method && p.mesh === s.mesh);
    if (sel) {
      measured.hidden = false;
      rmse.set(sel.rmse);
      maxerr.set(sel.maxerr);
      ms.set(sel.ms);
      tris.set(sel.triangles);
      p99.set(sel.p99);
      hl.set(sel.highlightMax);
      sil.set(sel.silhouette);
      q1.set(sel.q1);
      q3.set(sel.q3);
      samples.set(sel.n);
      selSpread = sel;
      const rel = relativeSpread(sel);
      spread.element.hidden = rel === null;
      spreadNone.hidden = rel !== null;
      if (rel !== null) spread.set(rel);
      spread.element.dataset.narrow = sel.narrow ? '1' : '0';
      // a point that landed behind it leaves the selected point's image as it is
      if (sel.image !== shownImage) errorImage.show(sel.image, sw.size, sel.p99 > 0 ? sel.p99 : sel.maxerr, sel.maxerr, `${sel.method} shading, ${sel.mesh} (${sel.triangles} triangles)`);
      shownImage = sel.image;
      viewCaption.textContent = `${sel.method} shading of ${sel.mesh}, ${sel.triangles} triangles (${s.model} lighting${s.model === 'lambert' ? '' : `, n = ${s.n}`}).`;
    }
    drawTable(sw, s);
    drawPlot(sw, s);
    if (!complete) lesson.textContent = 'Who wins where is said once every point is measured.';
  }

  // the inspection hook for tests and the curious (./hook.ts), loaded on its first call
  const hook = (): Promise<ReturnType<typeof Hook.inspect>> => import('./hook.ts').then((m) => m.inspect(scene, view, host.values, REPEATS, BATCH));
  (window as unknown as { __accuracy?: typeof hook }).__accuracy = hook;

  return {
    update,
    dispose() {
      generation++;
      const w = window as unknown as { __accuracy?: typeof hook };
      if (w.__accuracy === hook) delete w.__accuracy;
    },
  };
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['model', 'method', 'mesh', 'metric'], mount };
export default panel;
