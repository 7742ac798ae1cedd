import { ShaderCompileError } from '../shaderlib/assemble.ts';
import { ProgramCache } from './program.ts';

/** Names that keep their capital in mid-sentence. */
const PROPER = /^(Mach|Lambert|Phong|Gouraud|Blinn|Gooch|OpenGL|CIE|RGB|HSV|YIQ|CMY|[0-9])/;

/**
 * A view's label as the object of a sentence ("cannot draw the lit sphere, seen by the
 * camera"): a leading article goes, and a capital that only started the label is lowered.
 */
export function asObject(label: string): string {
  const t = label.trim().replace(/^(the|a|an)\s+/i, '');
  return /^[A-Z][a-z]/.test(t) && !PROPER.test(t) ? t[0]!.toLowerCase() + t.slice(1) : t;
}

/** What a view draws. The view owns the context; the scene owns its GL objects. */
export interface ViewScene {
  /** create GL objects (again, after a lost context was restored) */
  create(gl: WebGL2RenderingContext, programs: ProgramCache): void;
  /** draw one frame at this drawing-buffer size */
  render(gl: WebGL2RenderingContext, width: number, height: number): void;
  /** delete GL objects (not the programs: the view's cache owns those) */
  dispose(): void;
  /**
   * Everything render() draws from but the size, as a string ('' when it cannot say): a scene
   * that has one lets GLView.drawUnlessShown() keep a frame that already shows it.
   */
  stateKey?(): string;
}

export interface ViewEvents {
  /** a user-facing message for the notice area; null clears this view's message */
  notify(message: string | null): void;
  /** the view needs a new frame (context restored, size changed) */
  invalidate(): void;
}

export interface Pixels {
  width: number;
  height: number;
  /** RGBA, rows top to bottom */
  data: Uint8Array;
}

/**
 * One WebGL2 canvas, `<canvas data-view="name">`, drawn on demand. Without WebGL2 it shows one
 * plain sentence instead; a shader error is shown in the view, and the rest of the panel works.
 */
export class GLView {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly gl: WebGL2RenderingContext | null;
  private programs: ProgramCache | null = null;
  private scene: ViewScene | null = null;
  private message: HTMLElement;
  private created = false;
  private lost = false;
  private failed = false;
  private lastSize = '';
  /** the size key at the canvas's last layout, from the resize observer (see sizeKey) */
  private observedSize: [dpr: number, key: string] | null = null;
  /** the canvas's CSS size when the observer last saw it */
  private observedCss: { width: number; height: number } | null = null;
  private resizeObserver: ResizeObserver | null = null;
  private disposed = false;
  private loseExt: WEBGL_lose_context | null = null;
  private snapshot: HTMLCanvasElement | null = null;
  /** suspend()/resume(): 'resuming' waits for the browser's webglcontextrestored */
  private hold: 'live' | 'suspended' | 'resuming' = 'live';
  private restoreInFlight = false;
  /** a frame has been drawn since the scene was created (the panel's shaders are loaded) */
  private drawn = false;
  /** suspend() before the first frame: suspend right after it, so the picture shows something */
  private suspendAfterDraw = false;
  /** renderAt(): the drawing-buffer size to draw at instead of the on-screen one */
  private exportSize: [number, number] | null = null;
  /** what the frame on screen shows, as drawUnlessShown() was told; '' after any other draw */
  private shownKey = '';

  constructor(
    parent: HTMLElement,
    readonly name: string,
    readonly label: string,
    private readonly events: ViewEvents,
  ) {
    this.element = document.createElement('figure');
    this.element.className = 'view';
    this.canvas = document.createElement('canvas');
    this.canvas.dataset.view = name;
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', label);
    this.message = document.createElement('p');
    this.message.className = 'view-message';
    this.message.hidden = true;
    this.element.append(this.canvas, this.message);
    parent.append(this.element);
    this.gl = this.canvas.getContext('webgl2', { antialias: false, alpha: false, depth: true, preserveDrawingBuffer: false, powerPreference: 'default' });
    if (!this.gl) {
      this.showMessage(`This browser cannot draw the ${asObject(label)}: it has no WebGL2. The diagrams and plots still work.`);
      this.canvas.hidden = true;
      return;
    }
    this.programs = new ProgramCache(this.gl);
    this.loseExt = this.gl.getExtension('WEBGL_lose_context'); // kept: a lost context returns null
    this.canvas.addEventListener('webglcontextlost', this.onLost);
    this.canvas.addEventListener('webglcontextrestored', this.onRestored);
    this.resizeObserver = new ResizeObserver(() => {
      // layout is clean here: reading the canvas's size costs nothing
      this.observedSize = null;
      const key = this.sizeKey();
      this.observedSize = [window.devicePixelRatio || 1, key];
      this.observedCss = { width: this.canvas.clientWidth, height: this.canvas.clientHeight };
      if (key !== this.lastSize) this.events.invalidate();
    });
    this.resizeObserver.observe(this.canvas);
  }

  get available(): boolean {
    return !!this.gl && !this.lost && !this.failed;
  }

  get programCache(): ProgramCache | null {
    return this.programs;
  }

  setScene(scene: ViewScene): void {
    this.scene = scene;
    this.created = false;
  }

  private showMessage(text: string | null): void {
    this.message.textContent = text ?? '';
    this.message.hidden = text === null;
    this.events.notify(text);
  }

  private onLost = (e: Event): void => {
    e.preventDefault(); // allow restoration
    this.lost = true;
    this.created = false;
    if (this.hold !== 'live') return; // on purpose: the snapshot shows the frame meanwhile
    this.showMessage(`The graphics context of the ${asObject(this.label)} was lost (the GPU was reset or is busy). The lab will redraw it when the browser gives it back.`);
    // the view no longer shows the current state: the panel is not ready until it is redrawn
    this.events.invalidate();
  };

  private onRestored = (): void => {
    this.lost = false;
    this.restoreInFlight = false;
    if (this.disposed || this.hold === 'suspended') {
      this.loseExt?.loseContext(); // suspended again while the restore was on its way
      return;
    }
    this.hold = 'live'; // the snapshot stays until the next frame is drawn
    this.programs?.restore();
    this.showMessage(null);
    this.events.invalidate();
  };

  /**
   * The drawing-buffer size the canvas asks for, as "WxH". The observer's value where it has
   * one: reading clientWidth in draw() would force a layout after every DOM change of the
   * frame (a panel writes its readouts between the draws of its views). A size changed since
   * then is observed after this frame's layout, and the observer asks for a new frame.
   */
  private sizeKey(): string {
    const dpr = window.devicePixelRatio || 1;
    if (this.observedSize?.[0] === dpr) return this.observedSize[1];
    const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
    return `${w}x${h}`;
  }

  /**
   * The canvas's CSS size, as the observer last saw it (measured before it has seen one): for a
   * panel's overlay on the view, without a forced layout after the frame's DOM writes.
   */
  cssSize(): { width: number; height: number } {
    return this.observedCss ?? { width: this.canvas.clientWidth, height: this.canvas.clientHeight };
  }

  /**
   * Draw, unless the frame on screen already shows what the scene would draw now (its
   * stateKey(), at this size). A panel that updates all its views on every change calls this
   * for each: a view whose inputs did not change keeps its frame (a canvas not drawn to keeps
   * its picture), and saves its draw and, where the page is composited on the CPU, the read-back
   * of its canvas at the next commit. #/normals's crease slider redrew both teapots and the
   * listing's triangle on every move, for one teapot that changed. A scene with no stateKey()
   * is drawn every time.
   */
  drawUnlessShown(): boolean {
    const key = this.scene?.stateKey?.() ?? '';
    if (key && key === this.shownKey && this.created && this.drawn && !this.lost && this.hold === 'live' && !this.snapshot && this.lastSize === this.sizeKey()) return true;
    const ok = this.draw();
    this.shownKey = ok ? key : '';
    return ok;
  }

  /** Draw one frame now. Returns false when nothing could be drawn. */
  draw(): boolean {
    this.shownKey = '';
    const gl = this.gl;
    if (!gl || this.lost || this.disposed || !this.scene || this.failed) return false;
    if (gl.isContextLost()) return false;
    const key = this.sizeKey();
    const [w, h] = this.exportSize ?? (key.split('x').map(Number) as [number, number]);
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    if (!this.exportSize) this.lastSize = key;
    try {
      if (!this.created) {
        this.scene.dispose();
        this.scene.create(gl, this.programs!);
        this.created = true;
      }
      // the browser may grant a smaller buffer than asked (memory): draw what it granted
      const bw = gl.drawingBufferWidth, bh = gl.drawingBufferHeight;
      gl.viewport(0, 0, bw, bh);
      this.scene.render(gl, bw, bh);
      this.drawn = true;
      if (this.snapshot) {
        this.snapshot.remove();
        this.snapshot = null;
      }
      if (this.suspendAfterDraw) {
        this.suspendAfterDraw = false;
        queueMicrotask(() => this.suspend());
      }
      return true;
    } catch (e) {
      if (e instanceof ShaderCompileError) {
        this.failed = true;
        this.showMessage(`The ${asObject(this.label)} could not be drawn: its shader did not compile. ${e.message}`);
        this.message.classList.add('view-error');
        console.warn(e.message);
        return false;
      }
      throw e;
    }
  }

  /** Draw and read the frame back (rows top to bottom). */
  readPixels(): Pixels | null {
    const gl = this.gl;
    if (!gl || !this.draw()) return null;
    return this.readBack(gl);
  }

  /**
   * The largest drawing buffer side this GPU can render (the smaller of the renderbuffer and
   * viewport limits); 0 without a context.
   */
  maxRenderSize(): number {
    const gl = this.gl;
    if (!gl || gl.isContextLost()) return 0;
    const dims = gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array | null;
    const rb = gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number | null;
    return Math.min(rb ?? 0, dims?.[0] ?? 0, dims?.[1] ?? 0);
  }

  /**
   * Render the scene at another drawing-buffer size (a slide: 1920×1080), read it back, then
   * restore the on-screen size and redraw. Really rendered at that size, not scaled. A size
   * beyond maxRenderSize() is scaled down, keeping the aspect; the browser may still grant less
   * (drawingBufferWidth), so callers compare the returned size with what they asked for.
   * Null when the view cannot draw (no WebGL2, context lost or suspended, shader error).
   */
  renderAt(width: number, height: number): Pixels | null {
    const gl = this.gl;
    if (!gl || this.hold !== 'live' || !Number.isFinite(width) || !Number.isFinite(height)) return null;
    const max = this.maxRenderSize();
    let w = Math.max(1, Math.round(width)), h = Math.max(1, Math.round(height));
    if (max > 0 && (w > max || h > max)) {
      const k = max / Math.max(w, h);
      w = Math.max(1, Math.floor(w * k));
      h = Math.max(1, Math.floor(h * k));
    }
    this.exportSize = [w, h];
    let px: Pixels | null = null;
    try {
      if (this.draw()) px = this.readBack(gl);
    } finally {
      this.exportSize = null;
      this.draw(); // back to the on-screen size, showing the same frame
    }
    return px;
  }

  private readBack(gl: WebGL2RenderingContext): Pixels {
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const raw = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, raw);
    const data = new Uint8Array(w * h * 4);
    for (let y = 0; y < h; y++) data.set(raw.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
    return { width: w, height: h, data };
  }

  /** The context is released (suspend) and a picture of the last frame is shown instead. */
  get suspended(): boolean {
    return this.hold !== 'live' || this.suspendAfterDraw;
  }

  /**
   * Release the GL context but keep the current frame on screen as a 2D picture, for pages with
   * more views than the browser has contexts (~16). resume() gets the context back and redraws.
   * Returns false when there was nothing to suspend.
   */
  suspend(): boolean {
    if (!this.gl || !this.loseExt || this.disposed || this.failed || this.hold === 'suspended') return false;
    if (this.hold === 'resuming') {
      this.hold = 'suspended'; // not drawn since: the snapshot is still there
      return true;
    }
    if (this.lost) return false;
    if (!this.drawn) {
      // nothing to keep yet (its panel may still be loading shaders): after the first frame
      this.suspendAfterDraw = true;
      return true;
    }
    const px = this.readPixels();
    if (px) {
      const c = document.createElement('canvas');
      c.width = px.width;
      c.height = px.height;
      c.className = 'view-snapshot';
      c.dataset.snapshot = this.name;
      c.setAttribute('role', 'img');
      c.setAttribute('aria-label', this.label);
      c.getContext('2d')?.putImageData(new ImageData(new Uint8ClampedArray(px.data.buffer as ArrayBuffer, px.data.byteOffset, px.data.byteLength), px.width, px.height), 0, 0);
      this.snapshot = c;
      this.canvas.after(c); // laid over the canvas (.view-snapshot), which keeps its size
    }
    // delete GL objects while the context is valid; draw() creates them again after resume()
    this.scene?.dispose();
    this.programs?.dispose();
    this.created = false;
    this.hold = 'suspended';
    this.loseExt.loseContext();
    return true;
  }

  /** Get the context back after suspend(); the view redraws when the browser restores it. */
  resume(): void {
    this.suspendAfterDraw = false;
    if (this.hold !== 'suspended' || this.disposed) return;
    this.hold = 'resuming';
    if (!this.restoreInFlight) {
      this.restoreInFlight = true;
      this.loseExt?.restoreContext();
    }
    this.events.invalidate(); // not showing the current state until the context is back
  }

  /**
   * Waiting for the browser to give the context back: after resume(), or after a loss the lab did
   * not ask for. Meanwhile the view does not show the current state, so its panel is not ready.
   */
  get restoring(): boolean {
    return this.hold === 'resuming' || (this.lost && this.hold === 'live' && !this.disposed);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.resizeObserver?.disconnect();
    this.scene?.dispose();
    this.programs?.dispose();
    this.canvas.removeEventListener('webglcontextlost', this.onLost);
    // a restore on its way (resume()) must still be answered with loseContext: keep listening
    if (!this.restoreInFlight) this.canvas.removeEventListener('webglcontextrestored', this.onRestored);
    // release the context now rather than at garbage collection: browsers keep only ~16
    if (this.gl && !this.gl.isContextLost()) (this.loseExt ?? this.gl.getExtension('WEBGL_lose_context'))?.loseContext();
    this.element.remove();
  }
}
