/**
 * What every benchmark page shares: the configuration read from the address, the frame timing
 * loop and the error against the double-precision reference. The lab's page and three.js's
 * page run exactly this code, so their numbers differ only by the renderer.
 */
import { compareImages, maxErrorByEdgeDistance } from '../src/panels/accuracy/metrics.ts';
import { lightDirView, referenceImage } from '../src/panels/accuracy/model.ts';

export type Scene = 'diffuse' | 'specular';

export interface BenchConfig {
  scene: Scene;
  /** flat | gouraud | phong (the lab), phong (three.js: its materials shade per pixel), fill, bare | guarded (shader-floor.ts) */
  method: 'flat' | 'gouraud' | 'phong' | 'fill' | 'bare' | 'guarded';
  /** UV sphere segments (half as many stacks) */
  seg: number;
  width: number;
  height: number;
}

/** The scenes' fixed parameters: shininess and light angle (the lab panel's defaults). */
export const SHININESS = 32;
export const LIGHT_ANGLE = 30;

export function configFromQuery(search: string): BenchConfig {
  const q = new URLSearchParams(search);
  const num = (k: string, d: number): number => {
    const x = Number(q.get(k));
    return Number.isFinite(x) && x > 0 ? x : d;
  };
  const method = q.get('method');
  return {
    scene: q.get('scene') === 'specular' ? 'specular' : 'diffuse',
    method: method === 'flat' || method === 'gouraud' || method === 'fill' || method === 'bare' || method === 'guarded' ? method : 'phong',
    seg: num('seg', 64),
    width: num('w', 800),
    height: num('h', 600),
  };
}

export interface BenchPage {
  gl: WebGL2RenderingContext;
  triangles: number;
  /** one complete frame into the canvas (clear + draw) */
  frame(): void;
  /** the same frame as RGBA floats, rows bottom to top; null where it is timed only */
  readFloat(): Float32Array | null;
}

function sync(gl: WebGL2RenderingContext): void {
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
}

/** Frame times: `warmup` untimed frames, then `repeats` frames each ended by a 1-pixel readPixels. */
function timeFrames(p: BenchPage, repeats: number, warmup: number): number[] {
  for (let i = 0; i < warmup; i++) p.frame();
  sync(p.gl);
  const out: number[] = [];
  for (let i = 0; i < repeats; i++) {
    const t0 = performance.now();
    p.frame();
    sync(p.gl);
    out.push(performance.now() - t0);
  }
  return out;
}

/** How far from the interior's edge the error is followed (px). */
export const EDGE_PX = 20;

/** Error of the frame on the interior, and its largest error at each distance from the silhouette (1..EDGE_PX px). */
export interface FrameError {
  rmse: number;
  maxerr: number;
  interior: number;
  /** maxerr_by_edge_px[d − 1]: largest error among interior pixels at least d px from its edge */
  maxerr_by_edge_px: number[];
}

function errorOf(p: BenchPage, cfg: BenchConfig): FrameError | null {
  if (cfg.method === 'fill') return null;
  const img = p.readFloat();
  if (!img) return null;
  const ref = referenceImage(cfg.width, cfg.height, { model: cfg.scene === 'diffuse' ? 'lambert' : 'phong', n: SHININESS, l: lightDirView(LIGHT_ANGLE) });
  const rgba = new Float32Array(cfg.width * cfg.height * 4);
  for (let k = 0; k < ref.value.length; k++) {
    const v = ref.value[k]!;
    if (Number.isNaN(v)) continue;
    rgba[4 * k] = rgba[4 * k + 1] = rgba[4 * k + 2] = v;
    rgba[4 * k + 3] = 1;
  }
  const e = compareImages(img, rgba, cfg.width, cfg.height, null);
  return { rmse: e.rmse, maxerr: e.maxerr, interior: e.interior, maxerr_by_edge_px: maxErrorByEdgeDistance(e.image, cfg.width, cfg.height, EDGE_PX) };
}

declare global {
  interface Window {
    __firstFrame?: number;
    __bench?: { time(repeats: number, warmup: number): number[]; error(): FrameError | null; triangles: number; renderer(): string };
  }
}

/**
 * Called once the first frame is drawn: records the time since navigation (the first frame
 * waited for with a readPixels) and exposes the page to the benchmark driver.
 */
export function expose(p: BenchPage, cfg: BenchConfig): void {
  sync(p.gl);
  window.__firstFrame = performance.now();
  window.__bench = {
    time: (repeats, warmup) => timeFrames(p, repeats, warmup),
    error: () => errorOf(p, cfg),
    triangles: p.triangles,
    renderer() {
      const ext = p.gl.getExtension('WEBGL_debug_renderer_info');
      return ext ? String(p.gl.getParameter(ext.UNMASKED_RENDERER_WEBGL)) : String(p.gl.getParameter(p.gl.RENDERER));
    },
  };
}

/** A canvas of exactly width × height drawing-buffer pixels. */
export function benchCanvas(cfg: BenchConfig): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.width = cfg.width;
  c.height = cfg.height;
  c.style.width = `${cfg.width}px`;
  c.style.height = `${cfg.height}px`;
  document.body.style.margin = '0';
  document.body.append(c);
  return c;
}
