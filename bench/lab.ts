/** The lab's renderer on the benchmark scene: the accuracy panel's scene, no panel around it. */
import { ProgramCache } from '../src/gl/program.ts';
import { provideChunks } from '../src/gl/sources.ts';
import { provideAccuracyShaders } from '../src/panels/accuracy/chunks.ts';
import { AccuracyScene } from '../src/panels/accuracy/scene.ts';
import { KD, meshSpec, projection, triangles } from '../src/panels/accuracy/model.ts';
import FILL_SHADERS from 'virtual:glsl/programs/fill.vert,programs/fill.frag';
import { benchCanvas, configFromQuery, expose, LIGHT_ANGLE, SHININESS } from './common.ts';
import { ShaderFloor } from './shader-floor.ts';

/** The panel's scene with the benchmark's floor: the same triangles with a constant colour. */
class BenchScene extends AccuracyScene {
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
}

const cfg = configFromQuery(location.search);
const canvas = benchCanvas(cfg);
performance.mark('script');
const gl = canvas.getContext('webgl2', { antialias: false, alpha: false, depth: true, preserveDrawingBuffer: false })!;
performance.mark('context');
provideAccuracyShaders();
provideChunks(FILL_SHADERS);
performance.mark('chunks');
const scene = new BenchScene();
scene.create(gl, new ProgramCache(gl));
scene.state = { model: cfg.scene === 'diffuse' ? 'lambert' : 'phong', n: SHININESS, light: LIGHT_ANGLE };
const mesh = `uv${cfg.seg}`;
const { width: w, height: h } = cfg;
// method=bare|guarded: the comparison shaders of shader-floor.ts instead of the lab's program
const floor = cfg.method === 'bare' || cfg.method === 'guarded' ? new ShaderFloor(gl, cfg.method, mesh, LIGHT_ANGLE, SHININESS) : null;
const frame = (): void => {
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, w, h);
  if (floor) floor.draw(w, h);
  else if (cfg.method === 'fill') scene.drawFill(mesh, w, h);
  else scene.drawMethod(cfg.method as 'flat' | 'gouraud' | 'phong', mesh, w, h);
};
frame();
performance.mark('frame');
expose(
  {
    gl,
    triangles: triangles(meshSpec(mesh)),
    frame,
    readFloat: () => (floor ? floor.readFloat(w, h) : cfg.method === 'fill' ? null : scene.readFloat(w, h, { method: cfg.method as 'flat' | 'gouraud' | 'phong', mesh })),
  },
  cfg,
);
