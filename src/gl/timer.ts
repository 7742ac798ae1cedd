import { track } from './stats.ts';

/** How a time was measured: the GPU's own clock, or the CPU's around a batch of draws. */
export type TimeSource = 'gpu-timer' | 'cpu-readpixels';

export interface Timing {
  /** milliseconds per draw, one entry per kept sample */
  samples: number[];
  source: TimeSource;
  /** GPU samples thrown away because the GPU reported a disjoint frame */
  discarded: number;
}

export interface TimingOptions {
  /** samples to keep */
  repeats: number;
  /** draws per CPU sample (the GPU timer times one draw per sample) */
  batch: number;
  /** untimed draws first: shader compile, buffer upload, caches */
  warmup: number;
}

interface TimerQueryExt {
  TIME_ELAPSED_EXT: number;
  GPU_DISJOINT_EXT: number;
}

const wait = (): Promise<void> => new Promise((r) => setTimeout(r, 0));

/**
 * Draw timing. With EXT_disjoint_timer_query_webgl2: a TIME_ELAPSED query around each draw,
 * samples from disjoint frames discarded. Otherwise (SwiftShader, most phones): CPU time around
 * `batch` draws ended by a 1-pixel readPixels, which waits for them, divided by `batch`; that
 * includes the driver's overhead and is labelled 'cpu-readpixels'.
 */
export class DrawTimer {
  private readonly ext: TimerQueryExt | null;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    useGpuTimer = true,
  ) {
    this.ext = useGpuTimer ? (gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQueryExt | null) : null;
  }

  get source(): TimeSource {
    return this.ext ? 'gpu-timer' : 'cpu-readpixels';
  }

  private readFormat = 0;
  private readType = 0;

  /** Wait for the GPU: read one pixel of the bound framebuffer in a format it accepts. */
  private sync(): void {
    const gl = this.gl;
    const px = this.readType === gl.FLOAT ? new Float32Array(4) : new Uint8Array(4);
    gl.readPixels(0, 0, 1, 1, this.readFormat, this.readType, px);
  }

  async time(draw: () => void, o: TimingOptions): Promise<Timing> {
    const gl = this.gl;
    // RGBA32F targets read as RGBA/FLOAT, the default framebuffer as RGBA/UNSIGNED_BYTE
    const attachment = gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.getParameter(gl.FRAMEBUFFER_BINDING) ? gl.COLOR_ATTACHMENT0 : gl.BACK, gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) as number;
    this.readFormat = gl.RGBA;
    this.readType = attachment === gl.FLOAT ? gl.FLOAT : gl.UNSIGNED_BYTE;
    for (let i = 0; i < o.warmup; i++) draw();
    this.sync();
    return this.ext ? this.gpu(draw, o, this.ext) : this.cpu(draw, o);
  }

  private cpu(draw: () => void, o: TimingOptions): Timing {
    const samples: number[] = [];
    for (let r = 0; r < o.repeats; r++) {
      const t0 = performance.now();
      for (let i = 0; i < o.batch; i++) draw();
      this.sync();
      samples.push((performance.now() - t0) / o.batch);
    }
    return { samples, source: 'cpu-readpixels', discarded: 0 };
  }

  /**
   * The queries of one batch (one per sample still wanted) are issued back to back and polled
   * together: a query's result arrives only after the page returns to its event loop, so polling
   * each before the next draw cost one wait per sample. On SwiftShader here the accuracy sweep
   * took 9.2 s that way and 8.0 s this way, its first point 1.47 → 1.29 s (medians of 3,
   * `npm run build && node tests/tools/sweep-time.mjs`). A disjoint frame during the batch
   * discards all its samples, since any of them may span it.
   */
  private async gpu(draw: () => void, o: TimingOptions, ext: TimerQueryExt): Promise<Timing> {
    const gl = this.gl;
    const samples: number[] = [];
    const ready = (q: WebGLQuery): boolean => gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE) as boolean;
    let tries = 0;
    // at most 4× the wanted samples: a GPU that is always disjoint must not loop for ever
    while (samples.length < o.repeats && tries < 4 * o.repeats) {
      gl.getParameter(ext.GPU_DISJOINT_EXT); // reading clears the flag
      const queries: WebGLQuery[] = [];
      while (queries.length + samples.length < o.repeats) {
        const q = gl.createQuery()!;
        track('query', 1);
        queries.push(q);
        gl.beginQuery(ext.TIME_ELAPSED_EXT, q);
        draw();
        gl.endQuery(ext.TIME_ELAPSED_EXT);
      }
      tries += queries.length;
      gl.flush();
      for (let polls = 0; !queries.every(ready) && !gl.isContextLost() && polls++ < 2000; ) await wait();
      const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT) as boolean;
      for (const q of queries) {
        if (ready(q) && !disjoint) samples.push((gl.getQueryParameter(q, gl.QUERY_RESULT) as number) / 1e6);
        gl.deleteQuery(q);
        track('query', -1);
      }
    }
    return { samples, source: 'gpu-timer', discarded: tries - samples.length };
  }
}

/**
 * The p-quantile of ascending values by linear interpolation between order statistics (R's
 * type 7): the one rule for every draw-time spread in the lab (summarize here, quartiles in the
 * accuracy panel's metrics).
 */
export function quantile(sorted: ArrayLike<number>, p: number): number {
  const i = p * (sorted.length - 1);
  const lo = Math.floor(i), hi = Math.ceil(i);
  return sorted[lo]! + (sorted[hi]! - sorted[lo]!) * (i - lo);
}

/** Median and interquartile range (linear interpolation between order statistics). */
export function summarize(samples: readonly number[]): { median: number; iqr: number; min: number; max: number } {
  if (!samples.length) return { median: 0, iqr: 0, min: 0, max: 0 };
  const s = [...samples].sort((a, b) => a - b);
  return { median: quantile(s, 0.5), iqr: quantile(s, 0.75) - quantile(s, 0.25), min: s[0]!, max: s[s.length - 1]! };
}
