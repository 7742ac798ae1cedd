import { track } from './stats.ts';

/**
 * An RGBA8 picture made on the CPU (the shader panel's difference image), sampled NEAREST so
 * that each texel shows as it is. One owner; dispose() is idempotent; the scene that owns it
 * makes a new one after a lost context (GLView disposes and creates scenes again).
 */
export class ImageTexture {
  private tex: WebGLTexture | null;
  /** the pixels uploaded last: drawing the same image again only binds it */
  private shown: Uint8Array | null = null;

  constructor(private readonly gl: WebGL2RenderingContext) {
    this.tex = gl.createTexture();
    if (this.tex) track('texture', 1);
  }

  /**
   * Bind to texture unit `unit` a width × height RGBA8 image, its first row at the texture's
   * first row. A new array is uploaded; the array uploaded last is only bound again (a caller
   * that changes the pixels makes a new array, as the shader panel's differenceImage() does).
   */
  upload(width: number, height: number, data: Uint8Array, unit = 0): void {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, this.tex);
    if (data === this.shown) return;
    this.shown = data;
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  }

  dispose(): void {
    if (!this.tex) return;
    this.gl.deleteTexture(this.tex);
    track('texture', -1);
    this.tex = null;
    this.shown = null;
  }
}
