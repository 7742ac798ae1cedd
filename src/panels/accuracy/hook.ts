import type { GLView } from '../../gl/view.ts';
import type { AccuracyState, Method } from './model.ts';
import type { AccuracyScene } from './scene.ts';

/**
 * The panel's inspection hook, for the tests and the curious: `await window.__accuracy()` gives
 * float readbacks of the reference and of a point, and one timing of the selected point. A
 * chunk of its own, loaded on the first call: no student's first view downloads it.
 */
export function inspect(scene: AccuracyScene, view: GLView, values: () => AccuracyState, repeats: number, batch: number) {
  return {
    /** the reference or a point drawn offscreen at size × size, RGBA, rows bottom to top */
    read(size: number, what: 'reference' | { method: Method; mesh: string }): number[] | null {
      if (!view.available || !view.draw()) return null;
      const px = scene.readFloat(size, size, what);
      view.draw();
      return Array.from(px);
    },
    /** time the selected point once with the GPU timer (where present) or the CPU fallback */
    async time(useGpuTimer: boolean): Promise<{ source: string; samples: number[] } | null> {
      if (!view.available || !view.draw()) return null;
      const v = values();
      const r = await scene.timeOnce(v.size, { method: v.method, mesh: v.mesh }, useGpuTimer, repeats, batch);
      view.draw();
      return r;
    },
  };
}
