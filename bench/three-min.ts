/** three.js's minimal scene, built only to count its JavaScript bytes: one lit sphere, one frame. */
import { buildThree } from './three-scene.ts';

const c = document.createElement('canvas');
document.body.append(c);
const t = buildThree(c, { scene: 'diffuse', seg: 64, width: 800, height: 600, halfX: 1, halfY: 1, light: [0, 0, 1], kd: 0.7, ks: 0.3, shininess: 32 });
t.renderer.render(t.scene, t.camera);
// the frame is on screen once a pixel of it can be read: the benchmark counts what loaded until then
const gl = t.renderer.getContext();
gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
window.__firstFrame = performance.now();
