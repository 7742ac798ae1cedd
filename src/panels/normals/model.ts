import { multiply, normalMatrix, orthographic, perspective, rotationX, rotationY, translation } from '../../model/camera.ts';
import { normalsOfListing, triangleNormal, facing, type GlCall } from '../../model/normals.ts';
import type { Vec3 } from '../../model/vec.ts';
import type { PanelValues } from '../../params/schema.ts';
import type { schema } from './schema.ts';

export interface NormalsState {
  p: [Vec3, Vec3, Vec3];
  winding: 'ccw' | 'cw';
  spec: 'vertex' | 'face' | 'none';
  n: [Vec3, Vec3, Vec3];
  model: 'teapot' | 'bunny' | 'cube';
  crease: number;
  turn: number;
  gamma: boolean;
}

export type NormalsValues = PanelValues<typeof schema>;

/** The state: the values, with the vertices and the normals given before them as triples. */
export function stateOf(v: NormalsValues): NormalsState {
  return { p: [v.p0, v.p1, v.p2], winding: v.winding, spec: v.spec, n: [v.n0, v.n1, v.n2], model: v.model, crease: v.crease, turn: v.turn, gamma: v.gamma };
}

/** The vertices in the order the triangle is sent: as given (ccw), or p1 and p2 swapped (cw); with their parameter names. */
export function order(s: NormalsState): Array<{ name: 'p0' | 'p1' | 'p2'; index: 0 | 1 | 2 }> {
  return s.winding === 'ccw' ? [{ name: 'p0', index: 0 }, { name: 'p1', index: 1 }, { name: 'p2', index: 2 }] : [{ name: 'p0', index: 0 }, { name: 'p2', index: 2 }, { name: 'p1', index: 1 }];
}

/** The triangle's normal from the points in the order sent (slides 108–110); the eye is on +z. */
export function computed(s: NormalsState): ReturnType<typeof triangleNormal> & { facing: 'front' | 'back' | 'edge-on' } {
  const o = order(s);
  const t = triangleNormal(s.p[o[0]!.index], s.p[o[1]!.index], s.p[o[2]!.index]);
  return { ...t, facing: facing(t.unit, [0, 0, 1]) };
}

/** The glBegin(GL_TRIANGLES) … glEnd() listing of slide 111 for this state. */
export function listing(s: NormalsState): GlCall[] {
  const calls: GlCall[] = [];
  order(s).forEach(({ index }, k) => {
    if (s.spec === 'vertex' || (s.spec === 'face' && k === 0)) calls.push({ fn: 'glNormal3f', args: s.n[index] });
    calls.push({ fn: 'glVertex3f', args: s.p[index] });
  });
  return calls;
}

export { normalsOfListing };

/**
 * The listing view's camera: orthographic along −z (the eye on +z, as the facing test
 * assumes), the triangle's x–y extent fitted in the view with a margin.
 */
export function listingCamera(s: NormalsState, width: number, height: number): { modelView: number[]; projection: number[] } {
  const xs = s.p.map((p) => p[0]), ys = s.p.map((p) => p[1]);
  const cx = (Math.min(...xs) + Math.max(...xs)) / 2, cy = (Math.min(...ys) + Math.max(...ys)) / 2;
  const half = Math.max(1e-3, Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)) * 0.6;
  const aspect = width / height;
  const hx = aspect >= 1 ? half * aspect : half, hy = aspect >= 1 ? half : half / aspect;
  return { modelView: translation(-cx, -cy, 0), projection: orthographic(-hx, hx, -hy, hy, -40, 40) };
}

/** The model views' camera: perspective, turned about y and tilted 20° toward the viewer. */
export function modelCamera(turnDeg: number, width: number, height: number): { modelView: number[]; projection: number[]; normalMatrix: number[] } {
  const mv = multiply(translation(0, 0, -4.3), rotationX(20), rotationY(turnDeg));
  return { modelView: mv, projection: perspective(30, width / height, 2.5, 6.5), normalMatrix: normalMatrix(mv) };
}
