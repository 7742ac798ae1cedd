import { track } from './stats.ts';

/**
 * An offscreen colour + depth target. With EXT_color_buffer_float the colour is RGBA32F and
 * reads back at full float precision; without it, RGBA8 (`float` is then false and a reading
 * is quantised to 1/255). One owner; dispose() is idempotent.
 */
export class Target {
  private fb: WebGLFramebuffer | null = null;
  private tex: WebGLTexture | null = null;
  private depth: WebGLRenderbuffer | null = null;
  readonly float: boolean;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    readonly width: number,
    readonly height: number,
  ) {
    this.float = !!gl.getExtension('EXT_color_buffer_float');
    this.create();
  }

  private create(): void {
    const gl = this.gl;
    this.tex = gl.createTexture();
    track('texture', 1);
    gl.bindTexture(gl.TEXTURE_2D, this.tex);
    gl.texStorage2D(gl.TEXTURE_2D, 1, this.float ? gl.RGBA32F : gl.RGBA8, this.width, this.height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
    this.depth = gl.createRenderbuffer();
    track('renderbuffer', 1);
    gl.bindRenderbuffer(gl.RENDERBUFFER, this.depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, this.width, this.height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, null);
    this.fb = gl.createFramebuffer();
    track('framebuffer', 1);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.tex, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, this.depth);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) throw new Error(`offscreen target incomplete (0x${status.toString(16)})`);
  }

  /** Draw into this target (viewport set to its size). */
  bind(): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fb);
    gl.viewport(0, 0, this.width, this.height);
  }

  unbind(): void {
    this.gl.bindFramebuffer(this.gl.FRAMEBUFFER, null);
  }

  /** RGBA in 0..1 (float targets: unclamped floats), rows bottom to top as GL stores them. */
  read(): Float32Array {
    const gl = this.gl;
    const n = this.width * this.height * 4;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fb);
    let out: Float32Array;
    if (this.float) {
      out = new Float32Array(n);
      gl.readPixels(0, 0, this.width, this.height, gl.RGBA, gl.FLOAT, out);
    } else {
      const b = new Uint8Array(n);
      gl.readPixels(0, 0, this.width, this.height, gl.RGBA, gl.UNSIGNED_BYTE, b);
      out = new Float32Array(n);
      for (let i = 0; i < n; i++) out[i] = b[i]! / 255;
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return out;
  }

  /** Recreate after a lost context was restored. */
  restore(): void {
    this.fb = this.tex = this.depth = null;
    this.create();
  }

  dispose(): void {
    const gl = this.gl;
    if (this.fb) {
      gl.deleteFramebuffer(this.fb);
      track('framebuffer', -1);
      this.fb = null;
    }
    if (this.depth) {
      gl.deleteRenderbuffer(this.depth);
      track('renderbuffer', -1);
      this.depth = null;
    }
    if (this.tex) {
      gl.deleteTexture(this.tex);
      track('texture', -1);
      this.tex = null;
    }
  }
}
