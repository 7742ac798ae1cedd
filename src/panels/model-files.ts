import { siteRoot } from '../shell/site.ts';
import type { MeshData } from '../mesh/mesh.ts';
import { decodeModel } from '../mesh/model-file.ts';

/** Shared by the panels that show the loaded models (npr, normals), as surface-shaders.ts is: panels do not import each other. */
const loaded = new Map<string, Promise<MeshData>>();

/**
 * A model file of public/models/ (written by `npm run models`), fetched relative to the page
 * the first time it is asked for, so that it works from any folder of any static host. Each file
 * is fetched once per page. Rejects with an Error in words (the one-file build opened from
 * disk cannot fetch: file:// has no fetch).
 */
export function loadModel(name: 'teapot' | 'bunny'): Promise<MeshData> {
  let p = loaded.get(name);
  if (!p) {
    p = (async () => {
      const url = new URL(`models/${name}.bin`, siteRoot());
      let res: Response;
      try {
        res = await fetch(url);
      } catch {
        throw new Error(`the ${name} model (${url.pathname.split('/').slice(-2).join('/')}) could not be fetched: the one-file build opened from disk has no models beside it`);
      }
      if (!res.ok) throw new Error(`the ${name} model could not be fetched (HTTP ${res.status})`);
      return decodeModel(await res.arrayBuffer());
    })();
    p.catch(() => loaded.delete(name)); // a later choice tries again
    loaded.set(name, p);
  }
  return p;
}
