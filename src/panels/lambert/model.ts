import { cosDeg, lambertRatio } from '../../model/lambert.ts';
import type { Vec3 } from '../../model/vec.ts';
import type { ParamValues } from '../../params/schema.ts';

/** The lecture's table (slide 55, after the Light Measurement Handbook): angle → percentage. */
export const LECTURE_TABLE: ReadonlyArray<readonly [number, number]> = [
  [0, 100],
  [30, 87],
  [60, 50],
  [85, 9],
];

export interface LambertState {
  theta: number;
  kd: number;
  intensity: number;
  light: Vec3;
  surface: Vec3;
  clamp: boolean;
}

export function stateOf(v: ParamValues): LambertState {
  return {
    theta: v.theta as number,
    kd: v.kd as number,
    intensity: v.intensity as number,
    light: v.light as unknown as Vec3,
    surface: v.surface as unknown as Vec3,
    clamp: v.clamp as boolean,
  };
}

/** Direction toward the light in view space: θ from the view axis +z, toward +x. */
export function lightDirView(thetaDeg: number): Vec3 {
  return [cosDeg(90 - thetaDeg), 0, cosDeg(thetaDeg)];
}

export function readouts(s: LambertState): { ratio: number; diffuse: number } {
  const ratio = lambertRatio(s.theta, s.clamp);
  return { ratio, diffuse: s.kd * s.intensity * ratio };
}
