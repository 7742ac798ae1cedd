import { provideChunks } from '../../gl/sources.ts';
import { ShaderCompileError } from '../../shaderlib/assemble.ts';
import type { PanelValues } from '../../params/schema.ts';
import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import { readoutList } from '../../ui/readout.ts';
import { check, differenceImage, DIFF_SCALE, TOLERANCE_LEVELS } from './check.ts';
import { CodeEditor } from './editor.ts';
/**
 * The shader task's programs with the chunks they include: chunks/student.glsl is the placeholder
 * that the student's body replaces (overrideChunk, before each compile), chunks/task-<id>.glsl
 * the lab's own solutions.
 */
import SHADER_TASK_SHADERS from 'virtual:glsl/programs/shader-task.vert,programs/shader-task.frag,programs/shader-diff.frag';
import { refuse, studentPlace } from './guard.ts';
import { DiffScene, TaskScene } from './scene.ts';
import { schema } from './schema.ts';
import { taskOf, type Task } from './tasks.ts';
import './shader.css';
import { summary } from './summary.ts';

/** ms after the last keystroke before the code is compiled (and written to the address) */
const DEBOUNCE_MS = 300;

type ShaderValues = PanelValues<typeof schema>;

function mount(host: PanelHost<ShaderValues>): PanelInstance<ShaderValues> {
  provideChunks(SHADER_TASK_SHADERS);

  const studentView = host.view('student', 'Your sphere: shade() as you wrote it', { primary: true });
  const referenceView = host.view('reference', 'The lab’s sphere: the formula of the slides');
  const diffView = host.view('difference', `Difference |yours − the lab’s| × ${DIFF_SCALE}`);
  studentView.element.append(h('figcaption', { text: 'Yours' }));
  referenceView.element.append(h('figcaption', { text: 'The lab’s (the formula)' }));
  const diffCaption = h('figcaption', { text: `Difference × ${DIFF_SCALE}: black is equal, ${TOLERANCE_LEVELS} levels of 255 show as ${TOLERANCE_LEVELS * DIFF_SCALE}/255` });
  diffView.element.append(diffCaption);
  const student = new TaskScene(false);
  const reference = new TaskScene(true);
  const diff = new DiffScene();
  studentView.setScene(student);
  referenceView.setScene(reference);
  diffView.setScene(diff);

  const title = h('h2', { class: 'task-title' });
  const formula = h('p', { class: 'task-formula' });
  const inputs = h('p', { class: 'task-inputs' });
  const signature = h('code', { class: 'task-signature', text: 'vec3 shade(vec3 n, vec3 l, vec3 v) {' });
  const editorBox = h('div', { class: 'task-editor' });
  const status = h('p', { class: 'task-status', 'data-task-status': '', 'aria-live': 'polite' });
  const sentence = h('p', { class: 'task-sentence', 'data-task-sentence': '' });
  const maxerr = host.readout('maxerr', 'Largest error (levels of 255)', (x) => formatNumber(x, 3));
  const scale = host.readout('diffscale', 'Difference image scale', (x) => `× ${formatNumber(x)}`);
  // the check's numbers: hidden until a check has measured them (never without WebGL2)
  const checked = readoutList([['max error', maxerr], ['difference ×', scale]]);
  checked.hidden = true;
  host.side.append(h('section', { class: 'shader-task', 'aria-label': 'The task' }, title, formula, inputs, signature, editorBox, h('code', { class: 'task-signature', text: '}' }), status, sentence, checked));

  let task: Task | null = null;
  let timer: ReturnType<typeof setTimeout> | undefined;
  const editor = new CodeEditor(editorBox, 'The body of shade(), GLSL ES 3.00', (text) => {
    clearTimeout(timer);
    timer = setTimeout(() => host.set({ code: task && text === task.starter ? '' : text }), DEBOUNCE_MS);
  });

  const showTask = (t: Task): void => {
    title.textContent = t.title;
    formula.textContent = t.formula;
    inputs.textContent = t.inputs;
  };

  const setStatus = (s: 'pass' | 'fail' | 'error', text: string): void => {
    status.textContent = s;
    status.dataset.status = s;
    sentence.textContent = text;
  };

  /** Compile the code into the student's scene; false (with a notice at the student's line) when it cannot be used. */
  const compile = (t: Task, code: string): boolean => {
    const refusal = refuse(code, t.banned);
    if (refusal) {
      host.notify(`Your code, line ${refusal.line}, column ${refusal.column}: ${refusal.message}`, 'code');
      setStatus('error', `Not run: ${refusal.message}`);
      return false;
    }
    try {
      student.compile(code);
    } catch (e) {
      if (!(e instanceof ShaderCompileError)) throw e;
      const mine = e.file === 'chunks/student.glsl';
      const place = mine ? studentPlace(code, e.line, e.detail) : null;
      const where = place ? `line ${place.line}${place.column ? `, column ${place.column}` : ''}` : 'somewhere the lab did not expect';
      host.notify(`Your code does not compile, ${where}: ${e.detail}`, 'code');
      setStatus('error', `Compile error at ${where}: ${e.detail}. The picture shows your last code that compiled.`);
      return false;
    }
    host.notify(null, 'code');
    return true;
  };

  return {
    update(values, changed) {
      const t = taskOf(values.task);
      const code = values.code || t.starter;
      if (t !== task) {
        task = t;
        showTask(t);
        student.task = reference.task = t;
        student.clear();
      }
      if (document.activeElement === null || !editorBox.contains(document.activeElement) || changed.has('task')) editor.set(code);
      // the views create their GL objects on their first draw
      studentView.draw();
      referenceView.draw();
      const ok = changed.has('code') || changed.has('task') || !student.ready ? compile(t, code) : true;
      studentView.draw();
      referenceView.draw();
      scale.set(DIFF_SCALE);
      const mine = student.capture();
      const theirs = reference.capture();
      if (mine && theirs) {
        diff.image = { size: mine.size, data: differenceImage(mine, theirs) };
        if (ok) {
          const r = check(t, mine);
          maxerr.set(r.maxErr);
          checked.hidden = false;
          setStatus(r.status, r.sentence);
        }
      } else if (ok) setStatus('error', 'The lab could not draw your sphere (no WebGL2, or the context is lost).');
      diffView.draw();
    },
    announce: () => `${status.textContent}: ${sentence.textContent}`,
    dispose() {
      clearTimeout(timer);
      editor.dispose();
    },
  };
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['task'], mount };
export default panel;
