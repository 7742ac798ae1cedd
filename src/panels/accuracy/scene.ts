import { lightProduct } from '../../gl/light-products.ts';
import { GpuMesh } from '../../gl/mesh.ts';
import type { Program, ProgramCache } from '../../gl/program.ts';
import { Target, type TargetOptions } from '../../gl/target.ts';
import { DrawTimer, type TimeSource } from '../../gl/timer.ts';
import type { ViewScene } from '../../gl/view.ts';
import { surfaceDefines } from '../../shaderlib/features.ts';
import type { Defines } from '../../shaderlib/assemble.ts';
import { faceted } from './faceted.ts';
import { errorCodes, errorStats, type ErrorStats } from './metrics.ts';
import { ExactSphere } from '../surface-shaders.ts';
import { highlightMask, KD, KS, lightDirView, meshData, meshSpec, projection, type LightingModel, type Method } from './model.ts';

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

/** `t` where it is width × height, else a new target of that size (`t` disposed). */
function sized(gl: WebGL2RenderingContext, t: Target | null, width: number, height: number, o?: TargetOptions): Target {
  if (t && t.width === width && t.height === height) return t;
  t?.dispose();
  return new Target(gl, width, height, o);
}

/**
 * The measured scene's GL side: meshes (indexed with analytic normals for Gouraud and Phong,
 * de-indexed with facet normals for flat), the surface and exact-sphere programs, an offscreen
 * float target. render() shows the selected point in the view; errors() measures a point.
 * Protected members are for the benchmark's page (bench/lab.ts), which adds its floor.
 */
export class AccuracyScene implements ViewScene {
  protected gl: WebGL2RenderingContext | null = null;
  protected programs: ProgramCache | null = null;
  private meshes = new Map<string, GpuMesh>();
  /** disposed (the panel closed, or the context went): a sweep still in flight draws nothing */
  private closed = true;
  private target: Target | null = null;
  /** the error pass's R32F target (null until needed; `ok` false where R32F cannot be drawn to) */
  private errorTarget: Target | null = null;
  /** no attributes: the exact sphere's vertex shader makes its triangle from gl_VertexID */
  private sphere: ExactSphere | null = null;
  /**
   * errors()' last reference: its key (size, model, n, light), the highlight mask, and the
   * exact sphere's read-back picture where the errors are computed on the CPU (no R32F target)
   */
  private reference: { key: string; highlight: Uint8Array; picture: Float32Array | null } | null = null;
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

  protected mesh(id: string, flat: boolean): GpuMesh {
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
  protected begin(gl: WebGL2RenderingContext): void {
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

  private targetOf(width: number, height: number): Target {
    return (this.target = sized(this.gl!, this.target, width, height));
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

  /** The error pass's target at this size: R32F, or one whose `ok` is false where the browser cannot draw to R32F. */
  private errorTargetOf(size: number): Target {
    return (this.errorTarget = sized(this.gl!, this.errorTarget, size, size, { colour: 'float-r', depth: false }));
  }

  /**
   * The error image of a method against the exact sphere, on the GPU: the method drawn into the
   * RGBA32F target, then the exact sphere's error pass (programs/error-image.frag) into
   * the R32F one, read back as one float a pixel. `meanwhile` runs on the CPU while the GPU
   * draws. Null where there is no R32F target (the CPU compares two read-back pictures instead).
   */
  private gpuErrors(size: number, method: Method, mesh: string, meanwhile: () => void): Float32Array | null {
    const errors = this.errorTargetOf(size);
    if (!errors.ok) return null;
    const gl = this.gl!;
    const picture = this.targetOf(size, size);
    picture.bind();
    this.drawMethod(method, mesh, size, size);
    errors.bind();
    const p = this.programs!.get({ name: 'error-image', vertex: 'programs/exact-sphere.vert', fragment: 'programs/error-image.frag', defines: defines(this.state.model, 'phong') });
    p.use();
    this.lit(p, size, size);
    picture.bindTexture(0);
    p.set('u_method', 0);
    this.sphere?.draw(p, size, size); // every pixel written: no clear
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.flush(); // the GPU starts now, while the CPU does its part
    meanwhile();
    const codes = errors.read();
    errors.unbind();
    return codes;
  }

  /**
   * The errors of one method and mesh against the exact sphere of this state, at size × size.
   * The highlight mask (double precision, on the CPU) is kept for the next call: every point of
   * a sweep compares with the same reference. The panel times points itself (timeOnce).
   */
  errors(size: number, method: Method, mesh: string): ErrorStats {
    const s = this.state, key = `${size}|${s.model}|${s.n}|${s.light}`;
    if (this.reference?.key !== key) this.reference = null;
    const reference = (): { key: string; highlight: Uint8Array; picture: Float32Array | null } =>
      (this.reference ??= { key, highlight: highlightMask(size, size, { model: s.model, n: s.n, l: lightDirView(s.light) }), picture: null });
    const codes = this.gpuErrors(size, method, mesh, reference);
    if (codes) return errorStats(codes, reference().highlight);
    // no R32F target: both pictures read back whole, compared here (8-bit without EXT_color_buffer_float)
    const ref = reference();
    ref.picture ??= this.readFloat(size, size, 'reference');
    return errorStats(errorCodes(this.readFloat(size, size, { method, mesh }), ref.picture, size, size), ref.highlight);
  }

  /** How points are timed here, and whether the last errors() read floats back (else 8 bits). */
  get readback(): { source: TimeSource; float: boolean } {
    return { source: new DrawTimer(this.gl!).source, float: this.target?.float ?? false };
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
    this.errorTarget?.dispose();
    this.errorTarget = null;
    this.sphere?.dispose();
    this.sphere = null;
  }
}
