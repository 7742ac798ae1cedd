import type { Program, ProgramCache, ProgramSpec } from '../../gl/program.ts';
import { overrideChunk } from '../../gl/sources.ts';
import { Target } from '../../gl/target.ts';
import { ImageTexture } from '../../gl/texture.ts';
import type { ViewScene } from '../../gl/view.ts';
import type { Vec3 } from '../../model/vec.ts';
import { spotCosCutoff } from '../../model/lights.ts';
import { SPHERE_FILL } from './tasks.ts';
import { wrapBody } from './guard.ts';
import { TASK_IDS, lightAt, type Task } from './tasks.ts';

/** The size of the pictures the check reads back (independent of the layout's view sizes). */
export const CHECK_SIZE = 160;

/** What the check reads back from one program: its picture (8-bit, rows top to bottom) and its probes (floats). */
export interface Capture {
  size: number;
  /** RGBA bytes as an 8-bit framebuffer would store them */
  pixels: Uint8Array;
  /** shade() at each probe, unclamped; null where the GL has no float targets */
  probes: Vec3[] | null;
}

/** A 32-bit FNV-1a hash: distinct code gets a distinct program key. */
function hash(s: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) h = Math.imul(h ^ s.charCodeAt(i), 0x01000193);
  return h >>> 0;
}

/**
 * The sphere lit by one shade(): the student's (`compile(code)`) or the lab's (`reference`).
 * A failed compile keeps the last program that compiled, so the last good picture stays.
 */
export class TaskScene implements ViewScene {
  private gl: WebGL2RenderingContext | null = null;
  private programs: ProgramCache | null = null;
  private picture: Target | null = null;
  private probe: Target | null = null;
  private key: number | null = null;
  task: Task | null = null;

  constructor(readonly reference: boolean) {}

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.gl = gl;
    this.programs = programs;
    this.picture = new Target(gl, CHECK_SIZE, CHECK_SIZE);
    this.probe = new Target(gl, 1, 1);
  }

  get ready(): boolean {
    return !!this.gl && !!this.task && (this.reference || this.key !== null);
  }

  private spec(probe: boolean, key: number | null): ProgramSpec {
    const defines: Record<string, number> = { TASK: TASK_IDS.indexOf(this.task!.id) };
    if (this.reference) defines.REFERENCE = 1;
    else defines.STUDENT_KEY = key!;
    if (probe) defines.MODE_PROBE = 1;
    return { name: this.reference ? 'shader-task-reference' : 'shader-task', vertex: 'programs/shader-task.vert', fragment: 'programs/shader-task.frag', defines };
  }

  /**
   * Compile the student's body (both the sphere and the probe program). Throws the compiler's
   * ShaderCompileError; the previous program stays in use.
   */
  compile(code: string): void {
    if (!this.programs || !this.task) return;
    const key = hash(`${this.task.id}\n${code}`);
    overrideChunk('chunks/student.glsl', wrapBody(code));
    this.programs.get(this.spec(false, key));
    this.programs.get(this.spec(true, key));
    this.key = key;
  }

  /** forget the student's program (a new task: the old task's picture must not stay) */
  clear(): void {
    this.key = null;
  }

  private program(probe: boolean): Program | null {
    if (!this.programs || !this.task || (!this.reference && this.key === null)) return null;
    return this.programs.get(this.spec(probe, this.key));
  }

  private setUniforms(p: Program): void {
    const u = this.task!.uniforms;
    p.set('u_light', u.light);
    p.set('u_kd', u.kd);
    p.set('u_ks', u.ks);
    p.set('u_shininess', u.shininess);
    p.set('u_lightDir', u.lightDir);
    p.set('u_lightPos', u.lightPos);
    p.set('u_atten', u.atten);
    p.set('u_spotDir', u.spotDir);
    p.set('u_spotCosCutoff', spotCosCutoff(u.spotCutoffDeg));
    p.set('u_spotExponent', u.spotExponent);
    p.set('u_coolColour', u.cool);
    p.set('u_warmColour', u.warm);
    p.set('u_fill', SPHERE_FILL);
  }

  render(gl: WebGL2RenderingContext, width: number, height: number): void {
    gl.clearColor(0.08, 0.08, 0.1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    const p = this.program(false);
    if (!p) return;
    p.use();
    this.setUniforms(p);
    p.set('u_size', [width, height]);
    gl.disable(gl.DEPTH_TEST);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  /** The check's picture and probes, drawn offscreen at CHECK_SIZE. */
  capture(): Capture | null {
    const gl = this.gl, sphere = this.program(false), probe = this.program(true);
    if (!gl || !sphere || !probe || !this.picture || !this.probe || gl.isContextLost()) return null;
    this.picture.bind();
    this.render(gl, CHECK_SIZE, CHECK_SIZE);
    const f = this.picture.read();
    const n = CHECK_SIZE;
    const pixels = new Uint8Array(n * n * 4);
    for (let y = 0; y < n; y++) {
      for (let x = 0; x < n * 4; x++) pixels[y * n * 4 + x] = Math.round(Math.min(1, Math.max(0, f[(n - 1 - y) * n * 4 + x]!)) * 255);
    }
    let probes: Vec3[] | null = null;
    if (this.probe.float) {
      probes = [];
      probe.use();
      this.setUniforms(probe);
      for (const pr of this.task!.probes) {
        this.probe.bind();
        probe.set('u_size', [1, 1]);
        probe.set('u_probeN', pr.n);
        probe.set('u_probeP', pr.p);
        probe.set('u_probeL', pr.l ?? lightAt(this.task!, pr.p, this.task!.uniforms));
        probe.set('u_shininess', pr.shininess ?? this.task!.uniforms.shininess);
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        const v = this.probe.read();
        probes.push([v[0]!, v[1]!, v[2]!]);
      }
    }
    this.picture.unbind();
    return { size: n, pixels, probes };
  }

  dispose(): void {
    this.picture?.dispose();
    this.probe?.dispose();
    this.picture = this.probe = null;
  }
}

/** The difference image: an RGBA texture drawn to fill the view. */
export class DiffScene implements ViewScene {
  private programs: ProgramCache | null = null;
  private tex: ImageTexture | null = null;
  image: { size: number; data: Uint8Array } | null = null;

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
    this.tex = new ImageTexture(gl);
  }

  render(gl: WebGL2RenderingContext, width: number, height: number): void {
    gl.clearColor(0.08, 0.08, 0.1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    if (!this.image || !this.programs) return;
    const p = this.programs.get({ name: 'shader-diff', vertex: 'programs/shader-task.vert', fragment: 'programs/shader-diff.frag', defines: {} });
    this.tex?.upload(this.image.size, this.image.size, this.image.data, 0);
    p.use();
    p.set('u_size', [width, height]);
    p.set('u_image', 0);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  dispose(): void {
    this.tex?.dispose();
    this.tex = null;
  }
}
