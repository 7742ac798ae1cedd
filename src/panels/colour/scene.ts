import type { ProgramCache } from '../../gl/program.ts';
import { VertexArray } from '../../gl/vertex-array.ts';
import type { ViewScene } from '../../gl/view.ts';

/** The simulated monitor (shaders/programs/monitor.frag): a gradient (mode 0) or two spheres (mode 1). */
export class MonitorScene implements ViewScene {
  gamma = 2.2;
  private programs: ProgramCache | null = null;
  private vao: VertexArray | null = null;

  constructor(private readonly mode: 0 | 1) {}

  /** Everything render() draws from but the size (ViewScene.stateKey). */
  stateKey(): string {
    return `${this.mode}|${this.gamma}`;
  }

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.programs = programs;
    this.vao = new VertexArray(gl, gl.TRIANGLES, [], 3); // no attributes: fullscreen.vert makes its corners from gl_VertexID
  }

  render(_gl: WebGL2RenderingContext, width: number, height: number): void {
    if (!this.programs || !this.vao) return;
    const p = this.programs.get({ name: 'monitor', vertex: 'programs/fullscreen.vert', fragment: 'programs/monitor.frag', defines: {} });
    p.use();
    p.set('u_size', [width, height]);
    p.set('u_gamma', this.gamma);
    p.set('u_mode', this.mode);
    this.vao.draw();
  }

  dispose(): void {
    this.vao?.dispose();
    this.vao = null;
  }
}
