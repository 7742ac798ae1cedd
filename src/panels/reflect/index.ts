import { chunkSource, provideChunks } from '../../gl/sources.ts';
import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import { readoutList } from '../../ui/readout.ts';
import { project, viewProjection } from './camera.ts';
import { applyStep, ReflectDiagram, StepButtons } from './diagram.ts';
import { Equations, STEP_TITLES } from './equations.ts';
import { checks, derive, GLSL_LINE, shaderLine, stateOf, VIEWER_ANGLE, type ReflectValues, type Step } from './model.ts';
import './reflect.css';
import { ReflectScene } from './scene.ts';
import { schema } from './schema.ts';
/** The reflection panel's programs, with the chunks they include. */
import REFLECT_SHADERS from 'virtual:glsl/programs/reflect.vert,programs/reflect.frag,programs/reflect-arrow.frag,programs/reflect-probe.vert';
import { summary } from './summary.ts';

function mount(host: PanelHost<ReflectValues>): PanelInstance<ReflectValues> {
  provideChunks(REFLECT_SHADERS);
  const current = (): Step => stateOf(host.values()).step;

  // the derivation: step buttons, the construction, the live equations
  const steps = new StepButtons((c) => host.set({ step: applyStep(current(), c) }), STEP_TITLES);
  const diagram = new ReflectDiagram({
    set: (ch) => host.set(ch),
    step: (c) => host.set({ step: applyStep(current(), c) }),
  });
  const equations = new Equations();
  host.figure(
    h(
      'figure',
      { class: 'diagram reflect-derivation' },
      steps.element,
      diagram.element,
      h('figcaption', { text: 'Drag L (orange) or the tip of N (green: its direction and its length). With the diagram or a step button focused, the arrow keys step through the derivation; on a handle they move it.' }),
    ),
    { primary: true },
  );
  // the four steps as equations, with the current numbers: beside the diagram on a stage
  host.figure(h('figure', { class: 'reflect-equations' }, equations.element));

  // the 3D view
  const view = host.view('scene3d', '3D view of the surface point with L, N, R and V');
  const scene = new ReflectScene();
  view.setScene(scene);
  const labels = { L: h('span', { class: 'label3d label-l', text: 'L' }), N: h('span', { class: 'label3d label-n', text: 'N' }), R: h('span', { class: 'label3d label-r', text: 'R' }), V: h('span', { class: 'label3d label-v', text: 'V' }) };
  const labelBox = h('div', { class: 'labels3d', 'aria-hidden': 'true' }, ...Object.values(labels));
  view.element.insertBefore(labelBox, view.canvas.nextSibling);
  const vdotr = host.readout('vdotr', 'v·r at the marked point', (x) => formatNumber(x, 4));
  const spec = host.readout('spec', '(v·r)^n at the marked point', (x) => formatNumber(x, 4));
  const gpuRx = host.readout('gpu_rx', 'R.x from the shader', (x) => formatNumber(x, 6));
  const gpuRy = host.readout('gpu_ry', 'R.y from the shader', (x) => formatNumber(x, 6));
  const gpuRz = host.readout('gpu_rz', 'R.z from the shader', (x) => formatNumber(x, 6));
  const gpuSpec = host.readout('gpu_spec', '(v·r)^n from the shader', (x) => formatNumber(x, 6));
  const gpuFormat = h('span', { class: 'gpu-format' });
  const gpuBox = h('div', { class: 'gpu-readback' }, h('p', { class: 'note' }, 'R = reflect(−L, N) and (v·r)^n, read back from the shader at the dot (', gpuFormat, '):'), readoutList([['R.x', gpuRx], ['R.y', gpuRy], ['R.z', gpuRz], ['(v·r)^n', gpuSpec]]));
  gpuBox.hidden = true;
  view.element.append(
    h('figcaption', { text: `A surface point (black dot) lit along L and seen by an eye (blue ball) ${-VIEWER_ANGLE}° to the right of the untilted normal, at V. The highlight on the surface is where the eye looks along the mirror image of the light; at the marked point its strength is the Phong term (v·r)^n. N goes into the shader as given: with |N| ≠ 1 the highlight and the shading are wrong too.` }),
    readoutList([['v·r at the dot', vdotr], ['(v·r)^n', spec]]),
    gpuBox,
  );

  // readouts of the derivation, with the formula as written
  const r = {
    ndotl: host.readout('ndotl', 'N·L', (x) => formatNumber(x, 4)),
    px: host.readout('px', 'P.x = N(N·L).x', (x) => formatNumber(x, 4)),
    py: host.readout('py', 'P.y = N(N·L).y', (x) => formatNumber(x, 4)),
    rx: host.readout('rx', 'R.x = 2N(N·L) − L', (x) => formatNumber(x, 4)),
    ry: host.readout('ry', 'R.y = 2N(N·L) − L', (x) => formatNumber(x, 4)),
    rlen: host.readout('rlen', '|R|', (x) => formatNumber(x, 4)),
    angleIn: host.readout('angle_in', 'angle between N and L', (x) => `${formatNumber(x, 4)}°`),
    angleOut: host.readout('angle_out', 'angle between N and R', (x) => `${formatNumber(x, 4)}°`),
  };
  host.side.append(
    h('h2', { text: 'The formula as written' }),
    readoutList([
      ['N·L', r.ndotl],
      ['P = N(N·L): x', r.px],
      ['P: y', r.py],
      ['R = 2N(N·L) − L: x', r.rx],
      ['R: y', r.ry],
      ['|R|', r.rlen],
      ['angle in (N, L)', r.angleIn],
      ['angle out (N, R)', r.angleOut],
    ]),
  );

  // live checks
  const checkItems = {
    angles: h('li', { 'data-check': 'angles' }),
    plane: h('li', { 'data-check': 'plane' }),
    length: h('li', { 'data-check': 'length' }),
  };
  const coplanar = host.readout('coplanar', 'R·(N×L)', (x) => formatNumber(x, 3));
  host.side.append(
    h('h2', { text: 'The law of reflection, checked live' }),
    h('ul', { class: 'reflect-checks' }, checkItems.angles, checkItems.plane, checkItems.length),
    h('p', { class: 'note' }, 'R·(N×L) = ', coplanar.element, ' (zero: R is a combination of N and L, so it lies in their plane).'),
    h('p', { class: 'note law-note', text: 'The lecture calls this Snell’s law (slide 61). It is the law of reflection: the angle out equals the angle in, and R lies in the plane of N and L. Snell’s law, n₁ sin θ₁ = n₂ sin θ₂, is about refraction: light bending as it enters glass or water.' }),
  );

  // the normalisation pitfall
  const mirrorX = host.readout('mirror_x', 'true mirror direction, x', (x) => formatNumber(x, 4));
  const mirrorY = host.readout('mirror_y', 'true mirror direction, y', (x) => formatNumber(x, 4));
  const rError = host.readout('r_error', 'angle between R and the mirror direction', (x) => `${formatNumber(x, 4)}°`);
  const pitfall = h('p', { class: 'note pitfall' });
  host.side.append(
    h('h2', { text: 'Always normalise' }),
    pitfall,
    readoutList([
      ['mirror direction: x', mirrorX],
      ['y', mirrorY],
      ['R is off by', rError],
    ]),
  );

  // GLSL's convention
  const code = h('code', { text: GLSL_LINE });
  const glslX = host.readout('glsl_rx', 'reflect(−L, N).x', (x) => formatNumber(x, 4));
  const glslY = host.readout('glsl_ry', 'reflect(−L, N).y', (x) => formatNumber(x, 4));
  host.side.append(
    h('h2', { text: 'In GLSL' }),
    h('pre', { class: 'glsl-line' }, code),
    h('p', { class: 'note', text: 'GLSL’s reflect(I, N) returns I − 2(N·I)N for an incident direction I that points at the surface. L points away from the surface, toward the light, so the shader passes −L: reflect(−L, N) = −L + 2(N·L)N = 2N(N·L) − L = R. reflect(L, N) would give −R. Like the formula, reflect() expects a unit N.' }),
    readoutList([
      ['reflect(−L, N): x', glslX],
      ['y', glslY],
    ]),
  );

  return {
    async update(values) {
      const s = stateOf(values);
      const d = derive(s);
      steps.update(s.step);
      diagram.update(s, d);
      equations.update(s, d);
      r.ndotl.set(d.ndotl);
      r.px.set(d.P[0]);
      r.py.set(d.P[1]);
      r.rx.set(d.R[0]);
      r.ry.set(d.R[1]);
      r.rlen.set(d.rlen);
      r.angleIn.set(d.angleIn);
      r.angleOut.set(d.angleOut);
      const c = checks(d);
      const mark = (ok: boolean): string => (ok ? '✓' : '✗');
      const setCheck = (li: HTMLElement, ok: boolean, textContent: string): void => {
        li.dataset.ok = String(ok);
        li.textContent = `${mark(ok)} ${textContent}`;
      };
      setCheck(checkItems.angles, c.angles, `angle in = angle out: ${formatNumber(d.angleIn, 4)}° and ${formatNumber(d.angleOut, 4)}°`);
      setCheck(checkItems.plane, c.plane, 'R lies in the plane of N and L');
      setCheck(checkItems.length, c.length, `|R| = |L|: ${formatNumber(d.rlen, 4)} and 1`);
      coplanar.set(d.coplanar);
      mirrorX.set(d.mirror[0]);
      mirrorY.set(d.mirror[1]);
      rError.set(d.rError);
      pitfall.textContent =
        Math.abs(s.nlen - 1) < 1e-12
          ? 'N is unit length here, so R is the mirror direction. Change |N| to see what the formula does with a normal that was not normalised (after a non-uniform scale, or interpolated between vertices).'
          : `|N| = ${formatNumber(s.nlen, 3)}: the formula’s R (red) is ${formatNumber(d.rError, 3)}° away from the true mirror direction (dashed) and ${formatNumber(d.rlen, 3)} long instead of 1. The derivation used |N| = 1 in step 2; normalise N before using it.`;
      glslX.set(d.glsl[0]);
      glslY.set(d.glsl[1]);
      vdotr.set(d.vdotr);
      spec.set(d.spec);

      scene.state = s;
      scene.derivation = d;
      code.textContent = shaderLine(chunkSource('programs/reflect.frag'));
      gpuBox.hidden = true; // shown only once the shader has been read back
      if (view.draw()) {
        const p = scene.probe();
        gpuBox.hidden = !p;
        if (p) {
          gpuRx.set(p.R[0]);
          gpuRy.set(p.R[1]);
          gpuRz.set(p.R[2]);
          gpuSpec.set(p.spec);
          gpuFormat.textContent = p.format === 'float' ? 'a 32-bit float target' : `an 8-bit target: ± ${formatNumber(p.tolerance, 2)} per component`;
        }
        const { width: w, height: hgt } = view.cssSize(); // as last laid out: no forced layout
        const vp = viewProjection(w / Math.max(1, hgt));
        const placed: Array<[number, number]> = [];
        for (const t of scene.tips()) {
          const at = project(vp, [t.world[0] * 1.12, t.world[1] * 1.12, t.world[2] * 1.12], w, hgt);
          const el = labels[t.name];
          el.textContent = t.name + (t.cut ? ' (cut short)' : '') + (t.below ? ' (below the surface)' : '');
          el.hidden = !at;
          if (at) {
            // two tips in one place (R = V at the highlight's peak): stack the labels
            while (placed.some(([x, y]) => Math.abs(x - at[0]) < 22 && Math.abs(y - at[1]) < 16)) at[1] += 16;
            placed.push(at);
            const half = el.offsetWidth / 2 + 2; // keep the whole label inside the view
            el.style.left = `${Math.min(w - half, Math.max(half, at[0])).toFixed(1)}px`;
            el.style.top = `${Math.min(hgt - 10, Math.max(10, at[1])).toFixed(1)}px`;
          }
        }
      } else gpuBox.hidden = true;
    },
    dispose() {
      // the view (and its scene) is disposed by the host
    },
  };
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['theta', 'ntilt', 'nlen', 'step'], mount };
export default panel;
