import { multiply, perspective, translate, type Mat4 } from './mat.ts';

/** The grazing plane: y = PLANE_Y below the eye, x from −PLANE_HALF (u = 0) to PLANE_HALF (u = 1), z from near to far. */
export const PLANE_Y = -1;
export const PLANE_HALF = 1.6;
export const PLANE_NEAR = 2.4;
export const PLANE_FAR = 14;
export const PLANE_FOV = 50;

/** Matches planeColour() in shaders/programs/plane.frag. */
export function planeColour(u: number): [number, number, number] {
  return [u, 0.5 + 0.5 * Math.cos(2 * Math.PI * 6 * u), 1 - u];
}

/**
 * Two columns of one quad each, split along mirrored diagonals that meet at the far end of the
 * centre line: the plane and its triangles are symmetric about x = 0, where u = ½.
 * Positions (x, y, z) and uv per vertex: four triangles, 12 vertices.
 */
export function planeGeometry(): { positions: number[]; uvs: number[] } {
  const y = PLANE_Y, n = -PLANE_NEAR, f = -PLANE_FAR;
  const a = PLANE_HALF;
  const NL = [-a, y, n], NC = [0, y, n], NR = [a, y, n], FL = [-a, y, f], FC = [0, y, f], FR = [a, y, f];
  const tris = [NL, NC, FC, NL, FC, FL, NR, FC, NC, NR, FR, FC];
  const positions = tris.flat();
  const uvs = tris.flatMap((p) => [(p[0]! + a) / (2 * a), p[2] === n ? 0 : 1]);
  return { positions, uvs };
}

export function planeCamera(width: number, height: number, pan: number): { modelView: Mat4; projection: Mat4; mvp: Mat4 } {
  const modelView = translate(-pan, 0, 0);
  const projection = perspective(PLANE_FOV, width / height, 0.1, 100);
  return { modelView, projection, mvp: multiply(projection, modelView) };
}

/**
 * The u that pixel (i, j) (j from the top) sees on the plane, by casting the ray through the
 * pixel centre: the perspective-correct value. null where the ray misses the plane.
 */
export function planeUAt(i: number, j: number, width: number, height: number, pan: number): number | null {
  const t = Math.tan((PLANE_FOV * Math.PI) / 360);
  const dx = (((i + 0.5) / width) * 2 - 1) * t * (width / height);
  const dy = (1 - ((j + 0.5) / height) * 2) * t;
  if (!(dy < 0)) return null;
  const s = PLANE_Y / dy; // distance along the ray (dz = −1)
  if (s < PLANE_NEAR || s > PLANE_FAR) return null;
  const x = s * dx + pan;
  if (x < -PLANE_HALF || x > PLANE_HALF) return null;
  return (x + PLANE_HALF) / (2 * PLANE_HALF);
}
