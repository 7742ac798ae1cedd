/**
 * The GPU places of the table: shaders/programs/probe.frag assembled from the real chunks
 * (as the lab assembles them), run in the suite's headless Chromium (SwiftShader), one pixel
 * per case, into an RGBA32F target (EXT_color_buffer_float), floats read back.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'puppeteer';
import { assembleStage, type Defines } from '../../src/shaderlib/assemble.ts';
import { surfaceDefines } from '../../src/shaderlib/features.ts';
import type { Case } from './cases.ts';
import { probeUniforms } from './evaluate.ts';

const SHADERS = resolve(import.meta.dirname, '../../shaders');
/** NUMERICS_SHADERS=<dir>: read chunks from there first (to preview a merge with another branch). */
const DIRS = [process.env.NUMERICS_SHADERS, SHADERS].filter((d): d is string => !!d);
export const lookup = (name: string): string | undefined => {
  for (const dir of DIRS) {
    try {
      return readFileSync(resolve(dir, name), 'utf8');
    } catch {
      // next
    }
  }
  return undefined;
};

/** Whether the chunks in use have a feature (e.g. USE_ROBUST_LOBE in chunks/lobe.glsl). */
export function chunkHas(chunk: string, text: string): boolean {
  return lookup(chunk)?.includes(text) ?? false;
}

export type ProbeModel = 'phong' | 'blinn';
export type ProbePrecision = 'highp' | 'fp16';

export function probeDefines(model: ProbeModel, precision: ProbePrecision, extra: Defines = {}): Defines {
  return {
    ...surfaceDefines({ diffuse: true, specular: model, shading: 'phong', ambient: false, lights: { directional: 0, point: 1, spot: 0 }, attenuation: true, clampNdotL: true, precision: precision === 'fp16' ? 'mediump' : 'highp', gamma: false, projection: 'perspective' }),
    ...extra,
  };
}

export function probeSources(defines: Defines, fragment = 'programs/probe.frag'): { vs: string; fs: string } {
  return {
    vs: assembleStage({ name: 'probe', entry: 'programs/probe.vert', defines, lookup }).source,
    fs: assembleStage({ name: 'probe', entry: fragment, defines, lookup }).source,
  };
}

/** What the page function receives: JSON only, floats as base64 of a Float32Array (NaN survives). */
interface PageJob {
  vs: string;
  fs: string;
  names: string[][];
  sizes: number[][];
  floats: string;
}

interface PageResult {
  error?: string;
  floats?: string;
  extension?: boolean;
}

/** Runs in the page: one pixel per case, RGBA32F, returns every float of the target. */
function runInPage(job: PageJob): PageResult {
  const canvas = document.createElement('canvas');
  const gl = canvas.getContext('webgl2');
  if (!gl) return { error: 'no WebGL2' };
  const ext = gl.getExtension('EXT_color_buffer_float');
  if (!ext) return { error: 'no EXT_color_buffer_float', extension: false };
  const compile = (type: number, src: string): WebGLShader => {
    const s = gl.createShader(type)!;
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s) ?? 'compile failed');
    return s;
  };
  const bin = atob(job.floats);
  const bytes = new Uint8Array(bin.length);
  for (let k = 0; k < bin.length; k++) bytes[k] = bin.charCodeAt(k);
  const all = new Float32Array(bytes.buffer);
  const n = job.names.length;
  const tex = gl.createTexture();
  const fb = gl.createFramebuffer();
  let prog: WebGLProgram | null = null;
  try {
    const vs = compile(gl.VERTEX_SHADER, job.vs), fs = compile(gl.FRAGMENT_SHADER, job.fs);
    prog = gl.createProgram()!;
    gl.attachShader(prog, vs);
    gl.attachShader(prog, fs);
    gl.linkProgram(prog);
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(prog) ?? 'link failed');
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, n, 1);
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error('RGBA32F target incomplete');
    gl.useProgram(prog);
    const types = new Map<string, number>();
    const count = gl.getProgramParameter(prog, gl.ACTIVE_UNIFORMS) as number;
    for (let k = 0; k < count; k++) {
      const info = gl.getActiveUniform(prog, k)!;
      types.set(info.name.replace(/\[0\]$/, ''), info.type);
      types.set(info.name, info.type);
    }
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT);
    let at = 0;
    for (let i = 0; i < n; i++) {
      // every uniform is reset per case so that no case sees another's inputs
      for (const [name, type] of types) {
        if (name.endsWith('[0]')) continue;
        const loc = gl.getUniformLocation(prog, name);
        if (!loc) continue;
        if (type === gl.INT) gl.uniform1i(loc, 0);
        else if (type === gl.FLOAT) gl.uniform1f(loc, 0);
        else if (type === gl.FLOAT_VEC3) gl.uniform3f(loc, 0, 0, 0);
        else if (type === gl.FLOAT_VEC4) gl.uniform4f(loc, 0, 0, 0, 0);
        else if (type === gl.FLOAT_MAT3) gl.uniformMatrix3fv(loc, false, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
      }
      job.names[i]!.forEach((name, k) => {
        const size = job.sizes[i]![k]!;
        const v = all.subarray(at, at + size);
        at += size;
        const loc = gl.getUniformLocation(prog!, name);
        if (!loc) throw new Error(`case ${i}: the probe has no uniform ${name}`);
        const type = types.get(name);
        if (type === gl.INT) gl.uniform1i(loc, v[0]!);
        else if (size === 1) gl.uniform1f(loc, v[0]!);
        else if (size === 3) gl.uniform3fv(loc, v);
        else if (size === 4) gl.uniform4fv(loc, v);
        else if (size === 9) gl.uniformMatrix3fv(loc, false, v);
      });
      gl.viewport(i, 0, 1, 1);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    }
    const out = new Float32Array(n * 4);
    gl.readPixels(0, 0, n, 1, gl.RGBA, gl.FLOAT, out);
    const ob = new Uint8Array(out.buffer);
    let s = '';
    for (let k = 0; k < ob.length; k++) s += String.fromCharCode(ob[k]!);
    return { floats: btoa(s) };
  } catch (e) {
    return { error: e instanceof Error ? e.message : String(e) };
  } finally {
    gl.deleteProgram(prog);
    gl.deleteFramebuffer(fb);
    gl.deleteTexture(tex);
    gl.getExtension('WEBGL_lose_context')?.loseContext();
  }
}

/** Every float of the target (4 per case), in case order. */
export async function runProbe(page: Page, model: ProbeModel, precision: ProbePrecision, cases: readonly Case[], extra: Defines = {}): Promise<Float32Array> {
  const { vs, fs } = probeSources(probeDefines(model, precision, extra));
  const names: string[][] = [], sizes: number[][] = [], values: number[] = [];
  for (const c of cases) {
    const u = probeUniforms(c);
    names.push(u.map(([n]) => n));
    sizes.push(u.map(([, v]) => v.length));
    for (const [, v] of u) values.push(...v);
  }
  const floats = Buffer.from(new Float32Array(values).buffer).toString('base64');
  const r = (await page.evaluate(runInPage, { vs, fs, names, sizes, floats })) as PageResult;
  if (r.error) throw new Error(`probe (${model}, ${precision}): ${r.error}`);
  const b = Buffer.from(r.floats!, 'base64');
  return new Float32Array(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength));
}
