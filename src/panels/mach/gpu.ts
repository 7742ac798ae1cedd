import { countDraw, track } from '../../gl/stats.ts';

export interface Attribute {
  location: number;
  size: number;
  data: ArrayLike<number>;
}

/** Non-indexed geometry (lines, coloured triangles, nothing at all) in one vertex array. */
export class GpuArrays {
  private vao: WebGLVertexArrayObject | null;
  private buffers: WebGLBuffer[] = [];

  constructor(
    private readonly gl: WebGL2RenderingContext,
    attributes: readonly Attribute[],
    private readonly mode: number,
    readonly count: number,
  ) {
    this.vao = gl.createVertexArray();
    track('vertexArray', 1);
    gl.bindVertexArray(this.vao);
    for (const a of attributes) {
      const b = gl.createBuffer()!;
      track('buffer', 1);
      this.buffers.push(b);
      gl.bindBuffer(gl.ARRAY_BUFFER, b);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(a.data), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(a.location);
      gl.vertexAttribPointer(a.location, a.size, gl.FLOAT, false, 0, 0);
    }
    gl.bindVertexArray(null);
  }

  draw(): void {
    if (!this.vao || this.count === 0) return;
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    gl.drawArrays(this.mode, 0, this.count);
    countDraw();
    gl.bindVertexArray(null);
  }

  dispose(): void {
    if (this.vao) {
      this.gl.deleteVertexArray(this.vao);
      track('vertexArray', -1);
      this.vao = null;
    }
    for (const b of this.buffers) {
      this.gl.deleteBuffer(b);
      track('buffer', -1);
    }
    this.buffers = [];
  }
}

/** One row of the current framebuffer (rows counted from the top), RGBA. */
export function readRow(gl: WebGL2RenderingContext, y: number, width: number, height: number): Uint8Array {
  const out = new Uint8Array(width * 4);
  gl.readPixels(0, height - 1 - y, width, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return out;
}

/**
 * An offscreen float colour target with depth, the size of the view: the same draw calls
 * rendered into it keep the lighting unquantised, so a row read back from it shows slopes and
 * their jumps below one 8-bit level. Needs EXT_color_buffer_float; `ok` is false without it.
 */
export class FloatTarget {
  readonly ok: boolean;
  private fb: WebGLFramebuffer | null = null;
  private tex: WebGLTexture | null = null;
  private depth: WebGLRenderbuffer | null = null;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    readonly width: number,
    readonly height: number,
  ) {
    this.ok = !!gl.getExtension('EXT_color_buffer_float');
    if (!this.ok) return;
    this.tex = gl.createTexture();
    track('texture', 1);
    gl.bindTexture(gl.TEXTURE_2D, this.tex);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
    gl.bindTexture(gl.TEXTURE_2D, null);
    this.depth = gl.createRenderbuffer();
    track('renderbuffer', 1);
    gl.bindRenderbuffer(gl.RENDERBUFFER, this.depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, width, height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, null);
    this.fb = gl.createFramebuffer();
    track('framebuffer', 1);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.tex, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, this.depth);
    const complete = gl.checkFramebufferStatus(gl.FRAMEBUFFER) === gl.FRAMEBUFFER_COMPLETE;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    if (!complete) {
      this.dispose();
      (this as { ok: boolean }).ok = false;
    }
  }

  bind(): void {
    this.gl.bindFramebuffer(this.gl.FRAMEBUFFER, this.fb);
  }

  /** Row y (from the top) of the bound target, RGBA floats. */
  readRow(y: number): Float32Array {
    const gl = this.gl;
    const out = new Float32Array(this.width * 4);
    gl.readPixels(0, this.height - 1 - y, this.width, 1, gl.RGBA, gl.FLOAT, out);
    return out;
  }

  dispose(): void {
    const gl = this.gl;
    if (this.fb) {
      gl.deleteFramebuffer(this.fb);
      track('framebuffer', -1);
      this.fb = null;
    }
    if (this.tex) {
      gl.deleteTexture(this.tex);
      track('texture', -1);
      this.tex = null;
    }
    if (this.depth) {
      gl.deleteRenderbuffer(this.depth);
      track('renderbuffer', -1);
      this.depth = null;
    }
  }
}
