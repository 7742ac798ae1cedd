/**
 * Cost of the robust lobe beside plain pow, on the suite's Chromium (SwiftShader: a CPU
 * renderer, so the ratio says how many more instructions, not what a GPU would time).
 * Variants are interleaved, each timed as draw + a 1-pixel readback (which waits for the draw);
 * the median of the runs is reported. Nothing is asserted about time.
 */
import type { Page } from 'puppeteer';
import { chunkHas, probeDefines, probeSources } from './gpu.ts';

export interface CostResult {
  /** median milliseconds per frame: baseline loop, plain pow, robust */
  baseline: number;
  plain: number;
  robust: number;
  /** robust / plain, whole frame */
  ratio: number;
  /** (robust − baseline) / (plain − baseline): the lobes alone */
  lobeRatio: number;
  /** the shared chunks' USE_ROBUST_LOBE specularTerm, where lobe.glsl has it: ms and ratios */
  chunkRobust?: { ms: number; ratio: number; lobeRatio: number };
  /** the frames of plain and robust at the same n, for a correctness check (first channel) */
  plainValues: number[];
  robustValues: number[];
  size: number;
  iterations: number;
  runs: number;
}

interface Job {
  sources: Array<{ vs: string; fs: string }>;
  size: number;
  runs: number;
  n: number;
}

function inPage(job: Job): { ms: number[][]; values: number[][] } | { error: string } {
  const canvas = document.createElement('canvas');
  const gl = canvas.getContext('webgl2');
  if (!gl || !gl.getExtension('EXT_color_buffer_float')) return { error: 'no WebGL2 float target' };
  const progs = job.sources.map(({ vs, fs }) => {
    const p = gl.createProgram()!;
    for (const [type, src] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]] as const) {
      const s = gl.createShader(type)!;
      gl.shaderSource(s, src);
      gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s) ?? '');
      gl.attachShader(p, s);
      gl.deleteShader(s);
    }
    gl.linkProgram(p);
    return p;
  });
  const tex = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, job.size, job.size);
  const fb = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
  gl.viewport(0, 0, job.size, job.size);
  const px = new Float32Array(4);
  const draw = (p: WebGLProgram): void => {
    gl.useProgram(p);
    gl.uniform1f(gl.getUniformLocation(p, 'u_shininess'), job.n);
    gl.uniform1f(gl.getUniformLocation(p, 'u_sqrtShininess'), Math.sqrt(job.n));
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, px);
  };
  const ms: number[][] = progs.map(() => []);
  for (const p of progs) draw(p); // warm up: compile on first use
  for (let r = 0; r < job.runs; r++) {
    progs.forEach((p, k) => {
      const t0 = performance.now();
      draw(p);
      ms[k]!.push(performance.now() - t0);
    });
  }
  const values: number[][] = [];
  for (const p of progs) {
    draw(p);
    const all = new Float32Array(job.size * job.size * 4);
    gl.readPixels(0, 0, job.size, job.size, gl.RGBA, gl.FLOAT, all);
    values.push(Array.from(all.filter((_, i) => i % 4 === 0)));
  }
  for (const p of progs) gl.deleteProgram(p);
  gl.deleteFramebuffer(fb);
  gl.deleteTexture(tex);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return { ms, values };
}

const median = (xs: number[]): number => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2]! : (s[s.length / 2 - 1]! + s[s.length / 2]!) / 2;
};

export async function measureLobeCost(page: Page, o: { size?: number; iterations?: number; runs?: number; n?: number; precision?: 'highp' | 'fp16' } = {}): Promise<CostResult> {
  const size = o.size ?? 128, iterations = o.iterations ?? 16, runs = o.runs ?? 9, n = o.n ?? 10;
  const sources = [0, 1, 2].map((variant) => probeSources(probeDefines('phong', o.precision ?? 'highp', { LOBE_ITER: iterations, LOBE_VARIANT: variant }), 'programs/lobe-cost.frag'));
  const withChunk = chunkHas('chunks/lobe.glsl', 'USE_ROBUST_LOBE');
  if (withChunk) sources.push(probeSources(probeDefines('phong', o.precision ?? 'highp', { LOBE_ITER: iterations, LOBE_VARIANT: 1, USE_ROBUST_LOBE: 1 }), 'programs/lobe-cost.frag'));
  const r = (await page.evaluate(inPage, { sources, size, runs, n })) as Awaited<ReturnType<typeof inPage>>;
  if ('error' in r) throw new Error(r.error);
  const [b, p, q, c] = r.ms.map(median) as [number, number, number, number | undefined];
  const chunkRobust = c === undefined ? undefined : { ms: c, ratio: c / p, lobeRatio: (c - b) / (p - b) };
  return { baseline: b, plain: p, robust: q, ratio: q / p, lobeRatio: (q - b) / (p - b), ...(chunkRobust ? { chunkRobust } : {}), plainValues: r.values[1]!, robustValues: r.values[2]!, size, iterations, runs };
}
