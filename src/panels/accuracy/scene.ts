import { lightProduct } from '../../gl/light-products.ts';
import { GpuMesh } from '../../gl/mesh.ts';
import type { Program, ProgramCache } from '../../gl/program.ts';
import { Target } from '../../gl/target.ts';
import { DrawTimer, summarize, type TimeSource } from '../../gl/timer.ts';
import type { ViewScene } from '../../gl/view.ts';
import { surfaceDefines } from '../../shaderlib/features.ts';
import type { Defines } from '../../shaderlib/assemble.ts';
import { faceted } from './faceted.ts';
import { compareImages, type ErrorStats } from './metrics.ts';
import { ExactSphere } from '../surface-shaders.ts';
import { KD, KS, lightDirView, meshData, meshSpec, projection, referenceImage, triangles, type LightingModel, type Method } from './model.ts';

export interface SceneState {
  model: LightingModel;
  n: number;
  light: number;
}

export interface Measurement extends Omit<ErrorStats, 'image'> {
  method: Method;
  mesh: string;
  triangles: number;
  ms: number;
  msIqr: number;
  msMin: number;
  msMax: number;
  image: Float32Array;
}

export interface Sweep {
  size: number;
  source: TimeSource;
  /** the readback was RGBA32F (false: 8-bit, errors below 1/255 unresolved) */
  float: boolean;
  points: Measurement[];
}

export function defines(model: LightingModel, shading: Method): Defines {
  return surfaceDefines({
    diffuse: true,
    specular: model === 'lambert' ? 'none' : model,
    shading,
    ambient: false,
    lights: { directional: 1, point: 0, spot: 0 },
    attenuation: false,
    clampNdotL: true,
    precision: 'highp',
    gamma: false,
    projection: 'orthographic',
  });
}

/**
 * The measured scene's GL side: meshes (indexed with analytic normals for Gouraud and Phong,
 * de-indexed with facet normals for flat), the surface and exact-sphere programs, an offscreen
 * float target. render() shows the selected point in the view; measure() runs the sweep.
 */
export class AccuracyScene implements ViewScene {
  private gl: WebGL2RenderingContext | null = null;
  private programs: ProgramCache | null = null;
  private meshes = new Map<string, GpuMesh>();
  /** disposed (the panel closed, or the context went): a sweep still in flight draws nothing */
  private closed = true;
  private target: Target | null = null;
  /** no attributes: the exact sphere's vertex shader makes its triangle from gl_VertexID */
  private sphere: ExactSphere | null = null;
  /** measure()'s last reference: its key (size, model, n, light), the GPU's image and the CPU's */
  private reference: [string, Float32Array, ReturnType<typeof referenceImage>] | null = null;
  state: SceneState = { model: 'phong', n: 32, light: 30 };
  selected: { method: Method; mesh: string } = { method: 'phong', mesh: 'uv64' };

  /** the GPU's name for the lesson's sentence (UNMASKED_RENDERER_WEBGL where the browser gives it) */
  renderer = '';

  create(gl: WebGL2RenderingContext, programs: ProgramCache): void {
    this.closed = false;
    this.reference = null;
    this.gl = gl;
    this.programs = programs;
    // Chromium now gives the real name as RENDERER; others mask it and need the debug extension
    const plain = String(gl.getParameter(gl.RENDERER) ?? '');
    const info = /^(WebKit WebGL|Mozilla)?$/.test(plain) ? gl.getExtension('WEBGL_debug_renderer_info') : null;
    this.renderer = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL) ?? plain) : plain;
    this.sphere = new ExactSphere(gl);
  }

  private mesh(id: string, flat: boolean): GpuMesh {
    const key = `${id}:${flat ? 'facets' : 'smooth'}`;
    let m = this.meshes.get(key);
    if (!m) {
      const data = meshData(meshSpec(id));
      m = new GpuMesh(this.gl!, flat ? faceted(data) : data);
      this.meshes.set(key, m);
    }
    return m;
  }

  private lit(p: Program, width: number, height: number): void {
    const s = this.state;
    p.set('u_projection', projection(width, height));
    p.set('u_modelView', [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    p.set('u_normalMatrix', [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    p.set('u_shininess', s.n);
    p.set('u_dirLightDirView[0]', lightDirView(s.light));
    p.set('u_dirLightProduct[0].diffuse', lightProduct([1, 1, 1], [KD, KD, KD]));
    p.set('u_dirLightProduct[0].specular', lightProduct([1, 1, 1], [KS, KS, KS]));
  }

  /**
   * The scene is one closed convex mesh drawn with back faces culled: every pixel is covered by
   * at most one triangle, so it needs no depth test (on SwiftShader the test and the depth
   * buffer's clear cost about 1.3 ms of a 1920×1080 frame, 8 %).
   */
  private begin(gl: WebGL2RenderingContext): void {
    gl.clearColor(0, 0, 0, 0);
    gl.disable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    gl.clear(gl.COLOR_BUFFER_BIT);
  }

  /** One frame of a method and mesh into the bound framebuffer. */
  drawMethod(method: Method, meshId: string, width: number, height: number): void {
    if (this.closed) return; // a timing batch that outlived the panel: nothing to create or draw
    const gl = this.gl!;
    const p = this.programs!.get({ name: 'surface', vertex: 'programs/surface.vert', fragment: 'programs/surface.frag', defines: defines(this.state.model, method) });
    this.begin(gl);
    p.use();
    this.lit(p, width, height);
    this.mesh(meshId, method === 'flat').draw();
  }

  /** The exact sphere into the bound framebuffer. */
  drawReference(width: number, height: number): void {
    const gl = this.gl!;
    const p = this.programs!.get({ name: 'exact-sphere', vertex: 'programs/exact-sphere.vert', fragment: 'programs/exact-sphere.frag', defines: defines(this.state.model, 'phong') });
    this.begin(gl);
    p.use();
    this.lit(p, width, height);
    this.sphere?.draw(p, width, height);
  }

  render(gl: WebGL2RenderingContext, width: number, height: number): void {
    if (!this.programs) return;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    this.drawMethod(this.selected.method, this.selected.mesh, width, height);
  }

  /** The benchmark's floor: the same triangles with a constant colour. */
  drawFill(meshId: string, width: number, height: number): void {
    const gl = this.gl!;
    const p = this.programs!.get({ name: 'fill', vertex: 'programs/fill.vert', fragment: 'programs/fill.frag', defines: {} });
    this.begin(gl);
    p.use();
    p.set('u_projection', projection(width, height));
    p.set('u_modelView', [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    p.set('u_colour', [KD, KD, KD]);
    this.mesh(meshId, false).draw();
  }

  private targetOf(width: number, height: number): Target {
    if (!this.target || this.target.width !== width || this.target.height !== height) {
      this.target?.dispose();
      this.target = new Target(this.gl!, width, height);
    }
    return this.target;
  }

  /** Render the reference or a method offscreen and read it back as floats (rows bottom to top). */
  readFloat(width: number, height: number, what: 'reference' | { method: Method; mesh: string }): Float32Array {
    const t = this.targetOf(width, height);
    t.bind();
    if (what === 'reference') this.drawReference(width, height);
    else this.drawMethod(what.method, what.mesh, width, height);
    const px = t.read();
    t.unbind();
    return px;
  }

  /**
   * Errors of every point against the reference, and their draw times. `times` caches timings
   * by size, model, method and mesh: n and the light change the picture, not the work, so a
   * change of either re-measures errors only. `onProgress` may return false to abandon the
   * sweep (the state changed meanwhile).
   */
  async measure(size: number, meshes: readonly string[], methods: readonly Method[], o: { repeats: number; batch: number; onProgress?: (done: number, total: number) => boolean; times?: Map<string, ReturnType<typeof summarize>> }): Promise<Sweep | null> {
    const gl = this.gl!;
    // the exact sphere read back, and shaded in double precision on the CPU: kept for the next
    // call, since every point of a sweep (one call each) compares with the same reference
    const s = this.state, refKey = `${size}|${s.model}|${s.n}|${s.light}`;
    if (this.reference?.[0] !== refKey) this.reference = [refKey, this.readFloat(size, size, 'reference'), referenceImage(size, size, { model: s.model, n: s.n, l: lightDirView(s.light) })];
    const [, ref, cpuRef] = this.reference;
    const timer = new DrawTimer(gl);
    const t = this.targetOf(size, size);
    const points: Measurement[] = [];
    const total = meshes.length * methods.length;
    for (const mesh of meshes) {
      for (const method of methods) {
        await new Promise((r) => setTimeout(r, 0)); // let the page breathe between points
        // asked after the breath: a change that arrived meanwhile stops it here
        if (gl.isContextLost() || (o.onProgress && !o.onProgress(points.length, total))) return null;
        const img = this.readFloat(size, size, { method, mesh });
        const e = compareImages(img, ref, size, size, cpuRef.highlight);
        const key = `${size}|${this.state.model}|${method}|${mesh}`;
        let s = o.times?.get(key);
        if (!s) {
          t.bind();
          const timing = await timer.time(() => this.drawMethod(method, mesh, size, size), { repeats: o.repeats, batch: o.batch, warmup: 1 });
          t.unbind();
          s = summarize(timing.samples);
          o.times?.set(key, s);
        }
        points.push({ ...e, method, mesh, triangles: triangles(meshSpec(mesh)), ms: s.median, msIqr: s.iqr, msMin: s.min, msMax: s.max });
      }
    }
    return { size, source: timer.source, float: t.float, points };
  }

  /** Time one point offscreen, forcing the CPU fallback when `useGpuTimer` is false. */
  async timeOnce(size: number, what: { method: Method; mesh: string }, useGpuTimer: boolean, repeats: number, batch: number): Promise<{ source: TimeSource; samples: number[] }> {
    const t = this.targetOf(size, size);
    const timer = new DrawTimer(this.gl!, useGpuTimer);
    t.bind();
    const r = await timer.time(() => this.drawMethod(what.method, what.mesh, size, size), { repeats, batch, warmup: 1 });
    t.unbind();
    return { source: r.source, samples: r.samples };
  }

  dispose(): void {
    this.closed = true;
    for (const m of this.meshes.values()) m.dispose();
    this.meshes.clear();
    this.target?.dispose();
    this.target = null;
    this.sphere?.dispose();
    this.sphere = null;
  }
}
