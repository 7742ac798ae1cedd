/** Running the table: the TS model's answer, the probe's uniforms, comparison and the table. */
import { lambertDiffuse, cosIncidence } from '../../src/model/lambert.ts';
import { attenuation, spotFactor } from '../../src/model/lights.ts';
import { shade } from '../../src/model/lighting.ts';
import { blinnSpecular, halfVector, phongSpecular, specularLobe } from '../../src/model/phong.ts';
import { reflectVector } from '../../src/model/reflect.ts';
import { angleLobe, cappedAttenuation, lobeSqrtN, normalMatrix, safeNormalize, softEdge, cosCutoffForShader, type Mat3 } from '../../src/model/robust.ts';
import { encodeColour, toByte } from '../../src/model/encode.ts';
import { dot, normalize, type Vec3 } from '../../src/model/vec.ts';
import { DEFAULT_TOL, type Case, type Place } from './cases.ts';

const mix = (a: Vec3, b: Vec3, t: number): Vec3 => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];

/** The double-precision model's answer, called the way a scene calls it. */
export function modelValue(c: Case): number[] {
  // a scene hands the model unit vectors, normalised in double from its (fp32) inputs
  const i = unitInputs(c.input);
  const blinn = c.model === 'blinn';
  switch (i.op) {
    case 'lobe': return [specularLobe(i.c, i.n)];
    case 'term': return [blinn ? blinnSpecular(1, 1, i.N, i.L, i.V, i.n) : phongSpecular(1, 1, i.V, reflectVector(i.L, i.N), dot(i.N, i.L), i.n)];
    case 'robust': return [blinn ? angleLobe(i.N, halfVector(i.L, i.V), i.n) : angleLobe(reflectVector(i.L, i.N), i.V, i.n)];
    case 'nol': return [lambertDiffuse(1, 1, cosIncidence(i.N, i.L))];
    case 'atten': return [attenuation(i.r, i.kq, i.kl, i.kc)];
    case 'attenCapped': return [cappedAttenuation(i.r, i.kq, i.kl, i.kc)];
    case 'spot': return [spotFactor(i.cosAlpha, i.cutoffDeg, i.e)];
    case 'softEdge': return [softEdge(i.e0, i.e1, i.x)];
    case 'shade': {
      const one: Vec3 = [1, 1, 1], zero: Vec3 = [0, 0, 0];
      const r = shade(i.P, i.N, normalize([-i.P[0], -i.P[1], -i.P[2]]), [{ kind: 'point', ambient: zero, diffuse: one, specular: one, position: i.light, direction: zero, kc: i.kc, kl: i.kl, kq: i.kq, cutoff: 180, exponent: 0 }], { ka: zero, kd: one, ks: one, shininess: i.n, emission: zero }, { specular: blinn ? 'blinn' : 'phong', clampNdotL: true });
      return [...r.total];
    }
    case 'normalize': return [...safeNormalize(i.v)];
    case 'normalizeFp16Plain': return [Number.isFinite(dot(i.v, i.v)) ? 0 : 1];
    case 'interp': {
      const raw = mix(i.n0, i.n1, i.t);
      const N = i.renormalise ? safeNormalize(raw) : raw;
      return [blinnSpecular(1, 1, N, i.L, i.V, i.n), lambertDiffuse(1, 1, dot(N, i.L))];
    }
    case 'normalMatrix': {
      const m = probeMatrix(c);
      const n = safeNormalize(mulMat(m, i.normal));
      const t = safeNormalize([i.tangent[0] * i.scale[0], i.tangent[1] * i.scale[1], i.tangent[2] * i.scale[2]]);
      return [dot(n, t)];
    }
    case 'encode': return [...encodeColour(i.c, { gamma: false })];
  }
}

function unitInputs(i: Case['input']): Case['input'] {
  if (i.op === 'term' || i.op === 'robust') return { ...i, N: normalize(i.N), V: normalize(i.V), L: normalize(i.L) };
  if (i.op === 'nol') return { ...i, N: normalize(i.N), L: normalize(i.L) };
  if (i.op === 'interp') return { ...i, L: normalize(i.L), V: normalize(i.V) };
  return i;
}

function mulMat(m: Mat3, v: Vec3): Vec3 {
  return [m[0] * v[0] + m[3] * v[1] + m[6] * v[2], m[1] * v[0] + m[4] * v[1] + m[7] * v[2], m[2] * v[0] + m[5] * v[1] + m[8] * v[2]];
}

function probeMatrix(c: Case): Mat3 {
  if (c.input.op !== 'normalMatrix') return [1, 0, 0, 0, 1, 0, 0, 0, 1];
  const s = c.input.scale;
  const m: Mat3 = [s[0], 0, 0, 0, s[1], 0, 0, 0, s[2]];
  return c.input.inverseTranspose ? normalMatrix(m) : m;
}

/** Op numbers of shaders/programs/probe.frag. */
export const OPS = { lobe: 0, term: 1, robust: 2, nol: 3, atten: 4, spot: 5, softEdge: 6, shade: 7, normalize: 8, normalizeFp16Plain: 9, interp: 10, normalMatrix: 11, encode: 12, attenCapped: 13 } as const;

export type Uniforms = Array<[string, number[]]>;

/** The probe's uniforms for a case (values computed in double on the CPU where they must be). */
export function probeUniforms(c: Case): Uniforms {
  const i = c.input;
  const u: Uniforms = [['u_op', [OPS[i.op]]]];
  const v4 = (name: string, a: readonly number[], w = 0): void => void u.push([name, [a[0]!, a[1] ?? 0, a[2] ?? 0, w]]);
  switch (i.op) {
    case 'lobe': v4('u_a', [i.c, i.n]); break;
    case 'term': case 'robust':
      v4('u_a', i.N); v4('u_b', i.V); v4('u_c', i.L); u.push(['u_shininess', [i.n]]); v4('u_d', [lobeSqrtN(i.n)]); break;
    case 'nol': v4('u_a', i.N); v4('u_c', i.L); break;
    case 'atten': case 'attenCapped': v4('u_a', [i.r]); v4('u_b', [i.kc, i.kl, i.kq]); break;
    case 'spot': v4('u_a', [i.cosAlpha, cosCutoffForShader(i.cutoffDeg), i.e]); break;
    case 'softEdge': v4('u_a', [i.e0, i.e1, i.x]); break;
    case 'shade':
      v4('u_a', i.N); v4('u_b', i.P);
      u.push(['u_pointLightPosView[0]', [...i.light]], ['u_pointLightAtten[0]', [i.kc, i.kl, i.kq]], ['u_pointLightProduct[0].diffuse', [1, 1, 1]], ['u_pointLightProduct[0].specular', [1, 1, 1]], ['u_shininess', [i.n]]);
      break;
    case 'normalize': case 'normalizeFp16Plain': v4('u_a', i.v); break;
    case 'interp': v4('u_a', i.n0, i.t); v4('u_b', i.n1, i.renormalise ? 1 : 0); v4('u_c', i.L); v4('u_d', i.V); u.push(['u_shininess', [i.n]]); break;
    case 'normalMatrix': v4('u_a', i.normal); v4('u_b', i.tangent); v4('u_d', i.scale); u.push(['u_mat', [...probeMatrix(c)]]); break;
    case 'encode': v4('u_a', i.c); break;
  }
  return u;
}

export function tolerance(c: Case, p: Place) {
  return c.tol?.[p] ?? DEFAULT_TOL[p];
}

/** Whether values agree with the case's expected value in place p (all finite, within tolerance). */
export function agrees(c: Case, p: Place, got: readonly number[]): boolean {
  const t = tolerance(c, p);
  return c.expected.every((e, k) => {
    const g = got[k];
    return g !== undefined && Number.isFinite(g) && Math.abs(g - e) <= t.abs + t.rel * Math.abs(e);
  });
}

export interface Row {
  c: Case;
  values: Partial<Record<Place, number[]>>;
}

/** Verdict of one place: 'ok', 'known' (disagrees as recorded), or a failure text. */
export function verdict(c: Case, p: Place, got: readonly number[]): 'ok' | 'known' | string {
  const ok = agrees(c, p, got);
  const known = c.known?.[p];
  if (known) return ok ? `expected to disagree (${known}) but agrees: the guard has landed, move the case` : 'known';
  return ok ? 'ok' : `disagrees beyond ${tolerance(c, p).abs} + ${tolerance(c, p).rel}·|e|`;
}

const fmt = (xs: readonly number[] | undefined): string => (xs ? xs.map((x) => (Number.isInteger(x) ? String(x) : x.toPrecision(7))).join(', ') : '—');

/** The printed table: case, expected, TS, GLSL highp, GLSL fp16, pass; and the known disagreements. */
export function formatTable(rows: readonly Row[]): string {
  const head = ['case', 'expected', '8-bit', 'TS', 'GLSL highp', 'GLSL fp16', 'pass'];
  const body = rows.map(({ c, values }) => {
    const places: Place[] = ['ts', 'highp', 'fp16'];
    const marks = places.map((p) => (values[p] ? verdict(c, p, values[p]!) : 'ok'));
    const pass = marks.every((m) => m === 'ok') ? 'pass' : marks.every((m) => m === 'ok' || m === 'known') ? 'pass (known: ' + places.filter((_, k) => marks[k] === 'known').join(', ') + ')' : 'FAIL';
    return [c.id, fmt(c.expected), c.expected.map((e) => toByte(e)).join(','), fmt(values.ts), fmt(values.highp), fmt(values.fp16), pass];
  });
  const w = head.map((h, k) => Math.max(h.length, ...body.map((r) => r[k]!.length)));
  const line = (r: string[]): string => r.map((x, k) => x.padEnd(w[k]!)).join(' | ');
  const out = [line(head), w.map((n) => '-'.repeat(n)).join('-|-'), ...body.map(line)];
  const notes = rows.flatMap(({ c }) => Object.entries(c.known ?? {}).map(([p, why]) => `  ${c.id} [${p}]: ${why}`));
  if (notes.length) out.push('', 'Known disagreements (asserted as disagreeing):', ...notes);
  return out.join('\n');
}
