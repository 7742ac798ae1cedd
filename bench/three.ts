/** three.js on the benchmark scene, with the shared timing and error code. */
import { FloatType, RGBAFormat, WebGLRenderTarget } from 'three';
import { KD, KS, lightDirView, orthoScale } from '../src/panels/accuracy/model.ts';
import { benchCanvas, configFromQuery, expose, LIGHT_ANGLE, SHININESS } from './common.ts';
import { buildThree } from './three-scene.ts';

performance.mark('script');
const cfg = configFromQuery(location.search);
const canvas = benchCanvas(cfg);
const [sx, sy] = orthoScale(cfg.width, cfg.height);
const t = buildThree(canvas, { scene: cfg.scene, seg: cfg.seg, width: cfg.width, height: cfg.height, halfX: 1 / sx, halfY: 1 / sy, light: lightDirView(LIGHT_ANGLE), kd: KD, ks: KS, shininess: SHININESS });
performance.mark('context');
const frame = (): void => {
  t.renderer.setRenderTarget(null);
  t.renderer.render(t.scene, t.camera);
};
frame();
performance.mark('frame');
expose(
  {
    gl: t.renderer.getContext() as WebGL2RenderingContext,
    triangles: (t.geometry.index ? t.geometry.index.count : t.geometry.attributes.position!.count) / 3,
    frame,
    readFloat: () => {
      if (cfg.scene !== 'diffuse') return null; // MeshPhongMaterial's lobe is not the lecture's: timed only
      const rt = new WebGLRenderTarget(cfg.width, cfg.height, { type: FloatType, format: RGBAFormat, depthBuffer: true });
      t.renderer.setRenderTarget(rt);
      t.renderer.render(t.scene, t.camera);
      const out = new Float32Array(cfg.width * cfg.height * 4);
      t.renderer.readRenderTargetPixels(rt, 0, 0, cfg.width, cfg.height, out);
      t.renderer.setRenderTarget(null);
      rt.dispose();
      return out;
    },
  },
  cfg,
);
