import { cross, dot, length, sub, type Vec3 } from './vec.ts';

/**
 * Computing and specifying normals, slides 107–111. Points are in one right-handed space;
 * the eye looks along −z (it sits on +z), so a normal with n_z > 0 faces it.
 */

export interface TriangleNormal {
  /** the edge vectors u = p1 − p0 and v = p2 − p0 */
  u: Vec3;
  v: Vec3;
  /** u × v: perpendicular to the plane, length = twice the triangle's area */
  cross: Vec3;
  /** u × v / |u × v|, or (0, 0, 0) for a degenerate triangle (collinear points) */
  unit: Vec3;
  /** |u × v| / 2, in squared units of the points */
  area: number;
}

/**
 * Slides 108–110: three points form two vectors, their cross product is the normal of the plane,
 * and the counter-clockwise order of the points says which side is up. The order given is the
 * order used: swapping two points (clockwise) flips the normal.
 */
export function triangleNormal(p0: Vec3, p1: Vec3, p2: Vec3): TriangleNormal {
  const u = sub(p1, p0), v = sub(p2, p0);
  const c = cross(u, v);
  const len = length(c);
  return { u, v, cross: c, unit: len > 0 ? [c[0] / len, c[1] / len, c[2] / len] : [0, 0, 0], area: len / 2 };
}

/**
 * Which side of the triangle the eye sees, from the normal and the direction toward the eye:
 * 'front' when n·e > 0 (counter-clockwise on screen, kept by back-face culling), 'back' when
 * n·e < 0 (clockwise, culled), 'edge-on' when n·e = 0 or the triangle is degenerate.
 */
export function facing(normal: Vec3, towardEye: Vec3): 'front' | 'back' | 'edge-on' {
  const d = dot(normal, towardEye);
  return d > 0 ? 'front' : d < 0 ? 'back' : 'edge-on';
}

/** One call of a legacy OpenGL listing: glNormal3f(x, y, z) or glVertex3f(x, y, z). */
export interface GlCall {
  fn: 'glNormal3f' | 'glVertex3f';
  args: Vec3;
}

/**
 * OpenGL's state machine for normals (slide 111): glNormal3f sets the current normal, and each
 * glVertex3f takes the current normal with it ("uses last normal specified"). Before any
 * glNormal3f the current normal is OpenGL's initial value (0, 0, 1) (the OpenGL 1.x
 * specification, section 2.7 "Vertex Specification"): with no normals specified at all, every
 * vertex gets the same one ("assumes all identical"). The normal is taken as given, not
 * normalised (GL_NORMALIZE is off by default): the lab normalises it only for shading.
 */
export function normalsOfListing(calls: readonly GlCall[]): Array<{ vertex: Vec3; normal: Vec3; from: number }> {
  let current: Vec3 = [0, 0, 1];
  let from = -1; // which call set the current normal (−1: the initial state)
  const out: Array<{ vertex: Vec3; normal: Vec3; from: number }> = [];
  calls.forEach((c, i) => {
    if (c.fn === 'glNormal3f') {
      current = c.args;
      from = i;
    } else out.push({ vertex: c.args, normal: current, from });
  });
  return out;
}
