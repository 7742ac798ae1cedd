/**
 * The check of a shader task: the student's picture against the task's formula in double
 * precision, pixel by pixel, and the probes at stiff states; when it fails, the usual mistake
 * whose predictions fit the student's probes names what to fix. Pure TS (unit-tested).
 */
import { encodeColour } from '../../model/encode.ts';
import { normalize, type Vec3 } from '../../model/vec.ts';
import { SPHERE_FILL } from './tasks.ts';
import type { Capture } from './scene.ts';
import { lightAt, shadeModel, type Flaws, type Task } from './tasks.ts';

/** An interior pixel may differ from the model by at most this many levels of 255. */
export const TOLERANCE_LEVELS = 2;
/** Only pixels within this fraction of the radius count: the silhouette's pixels are cut by the edge. */
export const INTERIOR = 0.97;
/** The difference image shows |Δ| times this (the tolerance of 2 levels is a dark grey: 32/255). */
export const DIFF_SCALE = 16;

export interface CheckResult {
  status: 'pass' | 'fail';
  /** the largest error of an interior pixel, in levels of 255 */
  maxErr: number;
  /** where it sits: the pixel (in the check's picture) and its normal */
  where: { x: number; y: number; n: Vec3 } | null;
  /** the probes that disagree, by their words */
  failedProbes: string[];
  /** one sentence for the student */
  sentence: string;
}

const V: Vec3 = [0, 0, 1];

/** The normal of pixel (x, y) of a size × size picture, rows top to bottom, or null off the sphere's interior. */
export function pixelNormal(size: number, x: number, y: number): Vec3 | null {
  const half = size / 2;
  const qx = (x + 0.5 - half) / (half * SPHERE_FILL);
  const qy = -(y + 0.5 - half) / (half * SPHERE_FILL);
  const r2 = qx * qx + qy * qy;
  if (r2 > INTERIOR * INTERIOR) return null;
  return [qx, qy, Math.sqrt(1 - r2)];
}

/** The 0..1 colour the framebuffer shows for the model (or a flawed model) at one pixel. */
function modelColour(task: Task, n: Vec3, f: Flaws = {}): Vec3 {
  const c = shadeModel(task, n, lightAt(task, n, task.uniforms), V, n, task.uniforms, f);
  // the task program writes each channel clamped to 0..1 (no false colour for negative light:
  // a flawed solution's negative values are black, as the GPU shows them)
  return encodeColour(c.map((x) => Math.max(0, x)) as unknown as Vec3, { gamma: false });
}

/** The largest error of an interior pixel against a (flawed) model, in levels, and where. */
export function pictureError(task: Task, c: Capture, f: Flaws = {}): { maxErr: number; where: CheckResult['where'] } {
  let maxErr = 0;
  let where: CheckResult['where'] = null;
  for (let y = 0; y < c.size; y++) {
    for (let x = 0; x < c.size; x++) {
      const n = pixelNormal(c.size, x, y);
      if (!n) continue;
      const m = modelColour(task, n, f);
      for (let k = 0; k < 3; k++) {
        const e = Math.abs(c.pixels[(y * c.size + x) * 4 + k]! - m[k]! * 255);
        if (e > maxErr) {
          maxErr = e;
          where = { x, y, n };
        }
      }
    }
  }
  return { maxErr, where };
}

/** The model at each probe (unclamped: what shade() returns). */
export function probeValues(task: Task, f: Flaws = {}): Vec3[] {
  return task.probes.map((p) => shadeModel(task, p.n, p.l ?? lightAt(task, p.p, task.uniforms), V, p.p, { ...task.uniforms, shininess: p.shininess ?? task.uniforms.shininess }, f));
}

function probeAgrees(a: Vec3, b: Vec3): boolean {
  // NaN from the GPU (pow of a negative base) never agrees
  return [0, 1, 2].every((k) => Math.abs(a[k]! - b[k]!) <= TOLERANCE_LEVELS / 255);
}

/** The exponent m that a lobe value fits, (c)^m = value, or null where it cannot be told. */
function fittedExponent(value: number, base: number): number | null {
  if (!(value > 0 && value < 1 && base > 0 && base < 1)) return null;
  return Math.log(value) / Math.log(base);
}

/** Check the student's capture. */
export function check(task: Task, c: Capture): CheckResult {
  const pic = pictureError(task, c);
  const expected = probeValues(task);
  const failedProbes = c.probes ? task.probes.filter((_, i) => !probeAgrees(c.probes![i]!, expected[i]!)).map((p) => p.words) : [];
  const maxErr = Math.round(pic.maxErr * 100) / 100;
  if (pic.maxErr <= TOLERANCE_LEVELS && failedProbes.length === 0) {
    return { status: 'pass', maxErr, where: pic.where, failedProbes, sentence: `Every pixel of the sphere is within ${TOLERANCE_LEVELS}/255 of the formula, and every probe agrees: well done.` };
  }
  return { status: 'fail', maxErr, where: pic.where, failedProbes, sentence: diagnose(task, c, pic, failedProbes) };
}

function diagnose(task: Task, c: Capture, pic: { maxErr: number; where: CheckResult['where'] }, failedProbes: string[]): string {
  // a usual mistake whose predictions fit: its own sentence
  for (const m of task.mistakes) {
    const fitsProbes = c.probes ? probeValues(task, m.flaws).every((v, i) => probeAgrees(c.probes![i]!, v)) : true;
    if (fitsProbes && pictureError(task, c, m.flaws).maxErr <= TOLERANCE_LEVELS) return m.sentence;
  }
  // a wrong exponent: the large-exponent probe tells which one
  const exp = wrongExponent(task, c);
  if (exp) return exp;
  const at = pic.where ? ` The largest error, ${Math.round(pic.maxErr)} levels of 255, is at pixel (${pic.where.x}, ${pic.where.y}) of the check, where n = (${pic.where.n.map((x) => x.toFixed(2)).join(', ')}).` : '';
  if (failedProbes.length) return `Your shade() differs from the formula ${failedProbes.slice(0, 2).join(' and ')}.${at}`;
  return `Your picture differs from the formula.${at}`;
}

function wrongExponent(task: Task, c: Capture): string | null {
  if (!c.probes || !['phong', 'blinn', 'reflect'].includes(task.id)) return null;
  const i = task.probes.findIndex((p) => (p.shininess ?? 0) >= 100);
  if (i < 0) return null;
  const p = task.probes[i]!;
  const u = { ...task.uniforms, shininess: p.shininess! };
  const l = p.l ?? lightAt(task, p.p, u);
  // the lobe alone: take away the diffuse part the student's value also holds, then divide by k_s·I_light
  const diffuse = Math.max(0, p.n[0] * l[0] + p.n[1] * l[1] + p.n[2] * l[2]) * u.kd[0] * u.light[0];
  const lobe = (c.probes[i]![0] - diffuse) / (u.ks[0] * u.light[0]);
  const base = task.id === 'blinn' ? dotv(p.n, normalize([l[0], l[1], l[2] + 1])) : dotv(sub2(scale2(p.n, 2 * dotv(p.n, l)), l), V);
  const m = fittedExponent(lobe, base);
  if (m === null || Math.abs(m - p.shininess!) / p.shininess! < 0.05) return null;
  return `Your highlight falls off as (cos)^${m < 10 ? m.toFixed(1) : Math.round(m)} where n_shiny = ${p.shininess}: the exponent must be u_shininess itself (slide 65).`;
}

const dotv = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const scale2 = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const sub2 = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];

/** |student − reference| × DIFF_SCALE per channel, for the difference view (rows top to bottom). */
export function differenceImage(a: Capture, b: Capture): Uint8Array {
  const out = new Uint8Array(a.pixels.length);
  for (let i = 0; i < out.length; i += 4) {
    for (let k = 0; k < 3; k++) out[i + k] = Math.min(255, Math.abs(a.pixels[i + k]! - b.pixels[i + k]!) * DIFF_SCALE);
    out[i + 3] = 255;
  }
  return out;
}
