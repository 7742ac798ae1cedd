import { track } from './stats.ts';

/**
 * The colour format of a Target. 'best': RGBA32F where EXT_color_buffer_float allows it, else
 * RGBA8 (`float` tells which; a reading is then quantised to 1/255). 'float': RGBA32F or
 * nothing: without the extension, or where the driver cannot render to it, `ok` is false and the
 * target holds no GL object (the caller goes without). 'float-r': R32F or nothing, as 'float'
 * (also where the driver cannot read it back as RED): one float a pixel, a quarter of RGBA32F's
 * bytes to read. 'rgba8': 8 bits a channel.
 */
export type ColourFormat = 'best' | 'float' | 'float-r' | 'rgba8';

export interface TargetOptions {
  colour?: ColourFormat;
  /** a 24-bit depth buffer (default true) */
  depth?: boolean;
}

/**
 * An offscreen render target: one colour texture and an optional depth buffer in one
 * framebuffer, with whole-frame, row and pixel read-back. One owner; dispose() is idempotent;
 * restore() recreates it after a lost context. A 'best' or 'rgba8' target that the driver
 * reports incomplete throws (unless the context is lost): the caller cannot go without it.
 */
export class Target {
  private fb: WebGLFramebuffer | null = null;
  private tex: WebGLTexture | null = null;
  private depth: WebGLRenderbuffer | null = null;
  readonly float: boolean;
  readonly colour: ColourFormat;
  readonly hasDepth: boolean;
  /** values a pixel in what read(), readRow() and readPixel() return: 1 for 'float-r', else 4 (RGBA) */
  readonly channels: 1 | 4;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    readonly width: number,
    readonly height: number,
    options: TargetOptions = {},
  ) {
    this.colour = options.colour ?? 'best';
    this.hasDepth = options.depth ?? true;
    this.float = this.colour !== 'rgba8' && !!gl.getExtension('EXT_color_buffer_float');
    this.channels = this.colour === 'float-r' ? 1 : 4;
    this.create();
  }

  /** Whether it holds a framebuffer (false: a 'float' target this browser cannot give, or disposed). */
  get ok(): boolean {
    return this.fb !== null;
  }

  private create(): void {
    // 'float' and 'float-r' go without rather than fall back
    const strict = this.colour === 'float' || this.colour === 'float-r';
    if (strict && !this.float) return;
    const gl = this.gl;
    this.tex = gl.createTexture();
    if (this.tex) track('texture', 1);
    gl.bindTexture(gl.TEXTURE_2D, this.tex);
    gl.texStorage2D(gl.TEXTURE_2D, 1, this.channels === 1 ? gl.R32F : this.float ? gl.RGBA32F : gl.RGBA8, this.width, this.height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
    if (this.hasDepth) {
      this.depth = gl.createRenderbuffer();
      if (this.depth) track('renderbuffer', 1);
      gl.bindRenderbuffer(gl.RENDERBUFFER, this.depth);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, this.width, this.height);
      gl.bindRenderbuffer(gl.RENDERBUFFER, null);
    }
    this.fb = gl.createFramebuffer();
    if (this.fb) track('framebuffer', 1);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.tex, 0);
    if (this.depth) gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, this.depth);
    let status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    // WebGL2 reads every float buffer as RGBA/FLOAT; RED/FLOAT is the driver's choice (ANGLE's and Mesa's for R32F)
    if (this.channels === 1 && gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_FORMAT) !== gl.RED) status = 0;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    if (status === gl.FRAMEBUFFER_COMPLETE || gl.isContextLost()) return;
    if (strict) this.dispose();
    else throw new Error(`offscreen target incomplete (0x${status.toString(16)})`);
  }

  /** Draw into this target (viewport set to its size). */
  bind(): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fb);
    gl.viewport(0, 0, this.width, this.height);
  }

  /**
   * Bind the colour texture to texture unit `unit`, for a shader to read with texelFetch (its
   * filters are NEAREST: float textures filter only with an extension). Do not draw into the
   * target while a program that samples it is in use. Leaves `unit` the active unit.
   */
  bindTexture(unit: number): void {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, this.tex);
  }

  /** Draw into the canvas again (viewport set to its drawing buffer). */
  unbind(): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
  }

  /**
   * The whole frame, RGBA in 0..1 (float targets: unclamped floats; 'float-r': one value a
   * pixel), rows bottom to top as GL stores them.
   */
  read(): Float32Array {
    return this.readRect(0, 0, this.width, this.height);
  }

  /** Row y, counted from the top (`channels` values a pixel). */
  readRow(y: number): Float32Array {
    return this.readRect(0, this.height - 1 - y, this.width, 1);
  }

  /** Pixel (x, y), y counted from the top (`channels` values). */
  readPixel(x: number, y: number): Float32Array {
    return this.readRect(x, this.height - 1 - y, 1, 1);
  }

  /** The whole frame of an 8-bit target as its bytes (an encoding decoded exactly), rows bottom to top. */
  readBytes(): Uint8Array {
    if (this.float) throw new Error('readBytes: a float target has no bytes');
    const gl = this.gl;
    const out = new Uint8Array(this.width * this.height * 4);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fb);
    gl.readPixels(0, 0, this.width, this.height, gl.RGBA, gl.UNSIGNED_BYTE, out);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return out;
  }

  /** x, y from the bottom left as GL counts; leaves the canvas bound. */
  private readRect(x: number, y: number, w: number, h: number): Float32Array {
    const gl = this.gl;
    const n = w * h * 4;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fb);
    let out: Float32Array;
    if (this.float) {
      out = new Float32Array(w * h * this.channels);
      gl.readPixels(x, y, w, h, this.channels === 1 ? gl.RED : gl.RGBA, gl.FLOAT, out);
    } else {
      const b = new Uint8Array(n);
      gl.readPixels(x, y, w, h, gl.RGBA, gl.UNSIGNED_BYTE, b);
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

/**
 * Row y (counted from the top) of the framebuffer bound now, `width` × `height`, as RGBA bytes:
 * what the canvas shows, 8 bits a channel.
 */
export function readBoundRow(gl: WebGL2RenderingContext, y: number, width: number, height: number): Uint8Array {
  const out = new Uint8Array(width * 4);
  gl.readPixels(0, height - 1 - y, width, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return out;
}
