import type { MeshData } from '../mesh/mesh.ts';
import { countDraw, track } from './stats.ts';

/**
 * A mesh on the GPU: positions (attribute 0) and normals (attribute 1) as float32, indices as
 * uint32, in one vertex array. Keeps its data so that a lost context can be restored.
 */
export class GpuMesh {
  private vao: WebGLVertexArrayObject | null = null;
  private buffers: WebGLBuffer[] = [];
  readonly count: number;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    private readonly data: MeshData,
  ) {
    this.count = data.indices.length;
    this.upload();
  }

  private upload(): void {
    const gl = this.gl;
    this.vao = gl.createVertexArray();
    track('vertexArray', 1);
    gl.bindVertexArray(this.vao);
    const attrib = (loc: number, values: Float64Array): void => {
      const b = gl.createBuffer()!;
      track('buffer', 1);
      this.buffers.push(b);
      gl.bindBuffer(gl.ARRAY_BUFFER, b);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(values), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0);
    };
    attrib(0, this.data.positions);
    attrib(1, this.data.normals);
    const ib = gl.createBuffer()!;
    track('buffer', 1);
    this.buffers.push(ib);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, this.data.indices, gl.STATIC_DRAW);
    gl.bindVertexArray(null);
  }

  restore(): void {
    this.vao = null;
    this.buffers = [];
    this.upload();
  }

  draw(): void {
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    gl.drawElements(gl.TRIANGLES, this.count, gl.UNSIGNED_INT, 0);
    countDraw();
    gl.bindVertexArray(null);
  }

  dispose(): void {
    const gl = this.gl;
    if (this.vao) {
      gl.deleteVertexArray(this.vao);
      track('vertexArray', -1);
      this.vao = null;
    }
    for (const b of this.buffers) {
      gl.deleteBuffer(b);
      track('buffer', -1);
    }
    this.buffers = [];
  }
}
