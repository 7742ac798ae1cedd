import { cosDeg, lambertRatio } from '../../model/lambert.ts';
import type { Vec3 } from '../../model/vec.ts';
import type { PanelValues } from '../../params/schema.ts';
import type { schema } from './schema.ts';

/** The lecture's table (slide 55, after the Light Measurement Handbook): angle → percentage. */
export const LECTURE_TABLE: ReadonlyArray<readonly [number, number]> = [
  [0, 100],
  [30, 87],
  [60, 50],
  [85, 9],
];

/** The panel's state is its values (the schema's, typed). */
export type LambertState = PanelValues<typeof schema>;

/** Direction toward the light in view space: θ from the view axis +z, toward +x. */
export function lightDirView(thetaDeg: number): Vec3 {
  return [cosDeg(90 - thetaDeg), 0, cosDeg(thetaDeg)];
}

export function readouts(s: LambertState): { ratio: number; diffuse: number } {
  const ratio = lambertRatio(s.theta, s.clamp);
  return { ratio, diffuse: s.kd * s.intensity * ratio };
}
