/**
 * Two comparison shaders for the benchmark, never shipped: per-pixel Phong of the same mesh with
 * no guards (`bare`) and with the lab's guards (`guarded`), both with a grey material as scalars.
 * Timed beside the lab's own program, they show where its time goes: the fragment's work, its
 * guards, its RGB arithmetic. They draw the same picture (the smoke test checks their error).
 */
import { GpuMesh } from '../src/gl/mesh.ts';
import { Program } from '../src/gl/program.ts';
import { provideChunks } from '../src/gl/sources.ts';
import { Target } from '../src/gl/target.ts';
import { KD, KS, lightDirView, meshData, meshSpec, projection } from '../src/panels/accuracy/model.ts';
import { defines } from '../src/panels/accuracy/scene.ts';
import SOURCES from 'virtual:glsl/programs/bench-bare.frag,programs/bench-guarded.frag';


export type FloorShader = 'bare' | 'guarded';

export class ShaderFloor {
  private readonly program: Program;
  private readonly mesh: GpuMesh;
  private target: Target | null = null;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    kind: FloorShader,
    meshId: string,
    private readonly light: number,
    private readonly shininess: number,
  ) {
    provideChunks(SOURCES);
    // the lab's own vertex stage for per-pixel shading, so that only the fragment differs
    this.program = new Program(gl, { name: `bench-${kind}`, vertex: 'programs/surface.vert', fragment: `programs/bench-${kind}.frag`, defines: defines('phong', 'phong') });
    this.mesh = new GpuMesh(gl, meshData(meshSpec(meshId)));
  }

  /** One frame into the bound framebuffer, in the accuracy scene's state (no depth test: one convex mesh). */
  draw(width: number, height: number): void {
    const gl = this.gl, p = this.program;
    gl.clearColor(0, 0, 0, 0);
    gl.disable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    gl.clear(gl.COLOR_BUFFER_BIT);
    p.use();
    p.set('u_projection', projection(width, height));
    p.set('u_modelView', [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    p.set('u_normalMatrix', [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    p.set('u_lightDir', lightDirView(this.light));
    p.set('u_kd', KD);
    p.set('u_ks', KS);
    p.set('u_shininess', this.shininess);
    this.mesh.draw();
  }

  /** The same frame as RGBA floats (rows bottom to top). */
  readFloat(width: number, height: number): Float32Array {
    this.target ??= new Target(this.gl, width, height);
    this.target.bind();
    this.draw(width, height);
    const px = this.target.read();
    this.target.unbind();
    return px;
  }
}
