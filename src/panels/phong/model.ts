import { cosDeg } from '../../model/lambert.ts';
import { blinnLobeAngle, blinnMatchingExponent, blinnNormalization, halfMaxAngleOf, phongLobeAngle, phongNormalization } from '../../model/phong.ts';
import type { Vec3 } from '../../model/vec.ts';
import type { PanelValues } from '../../params/schema.ts';
import type { schema } from './schema.ts';

export type Model = 'phong' | 'blinn';

/** The panel's state is its values (the schema's, typed). */
export type PhongState = PanelValues<typeof schema>;

/** The normalisation factor of the model's lobe. */
export function normalizationOf(model: Model, n: number): number {
  return model === 'phong' ? phongNormalization(n) : blinnNormalization(n);
}

/** The model's in-plane lobe at φ (degrees between v and r). */
export function lobeOf(model: Model, phiDeg: number, n: number): number {
  return model === 'phong' ? phongLobeAngle(phiDeg, n) : blinnLobeAngle(phiDeg, n);
}

/**
 * n from which `lobe=auto` evaluates the lobe robustly: there pow's float steps near the peak,
 * n · 6e-8, pass a quarter of one 8-bit level (4096 · 6e-8 ≈ 2.4e-4 ≈ 0.06/255).
 */
export const ROBUST_FROM = 4096;

export function useRobust(s: Pick<PhongState, 'lobe' | 'n'>): boolean {
  return s.lobe === 'robust' || (s.lobe === 'auto' && s.n >= ROBUST_FROM);
}

export interface Readouts {
  phong: number;
  blinn: number;
  halfmax: number;
  specular: number;
  blinnmatch: number;
  normalization: number;
}

/**
 * The panel's readouts for the in-plane configuration: l at −θ, r at +θ, v at θ + φ from n.
 * phong and blinn are the lobes' values; specular is what reaches the viewer, masked by n·l > 0
 * (θ = 90° is grazing: no light, no highlight) and by v·n > 0 (a viewer below the surface sees
 * nothing of it: |θ + φ| ≥ 90°).
 */
export function readouts(s: PhongState): Readouts {
  const phong = phongLobeAngle(s.phi, s.n);
  const blinn = blinnInPlane(s.theta, s.phi, s.n);
  const lobe = s.model === 'phong' ? phong : blinn;
  const normalization = normalizationOf(s.model, s.n);
  const lit = cosDeg(s.theta) > 0 && viewerAbove(s.theta, s.phi) ? 1 : 0;
  return {
    phong,
    blinn,
    halfmax: halfMaxAngleOf(s.model, s.n),
    specular: lit * s.ks * lobe * (s.normalized ? normalization : 1),
    blinnmatch: blinnMatchingExponent(s.n),
    normalization,
  };
}

/**
 * Blinn-Phong's lobe in the plane for l at −θ and v at θ + φ: h sits φ/2 from n while l and v
 * are less than 180° apart (2θ + φ < 180°). At 180° v = −l and h does not exist; beyond it
 * l + v points into the surface. Both give 0.
 */
export function blinnInPlane(thetaDeg: number, phiDeg: number, n: number): number {
  if (2 * thetaDeg + phiDeg >= 180 || 2 * thetaDeg + phiDeg <= -180) return 0;
  return blinnLobeAngle(phiDeg, n);
}

/** Unit vector in the plane of incidence at angle a (degrees) from the normal, toward +x. */
export function planeDir(aDeg: number): Vec3 {
  return [cosDeg(90 - aDeg), cosDeg(aDeg), 0];
}

/*
 * The sphere view is the diagram's plane of incidence in 3D. θ and φ mean there what they mean
 * in the diagram and on the sliders: at the diagram's point (normal n) the light is θ from n on
 * the left, r is θ on the right and the viewer v is θ + φ from n, φ beyond r. The light is fixed
 * to the sphere; φ moves the eye, an orthographic camera looking along −v. In view space v = +z
 * for every pixel, the diagram's normal lies θ + φ from the view axis and l lies 2θ + φ from it,
 * both toward −x: the light is on the left of the picture, as in the diagram.
 */

/** A unit vector in the view's x–z plane, a degrees from the view axis +z, toward −x (left). */
function leftOfViewAxis(aDeg: number): Vec3 {
  return [-Math.sin((aDeg * Math.PI) / 180), 0, cosDeg(aDeg)];
}

/** Direction toward the light in the sphere's view space: 2θ + φ from the view axis, on the left. */
export function lightDirView(thetaDeg: number, phiDeg: number): Vec3 {
  return leftOfViewAxis(2 * thetaDeg + phiDeg);
}

/**
 * Whether the viewer stands above the diagram's surface (v·n > 0, i.e. |θ + φ| < 90°). Below
 * it the point faces away from the eye: it is on the far side of the sphere, and no highlight
 * from it can be seen.
 */
export function viewerAbove(thetaDeg: number, phiDeg: number): boolean {
  return Math.abs(thetaDeg + phiDeg) < 90;
}

/**
 * Where the sphere view is centred (view-space x, y on the unit sphere) when magnified M times:
 * moving from the sphere's centre (M = 1) toward the highlight, the point whose normal bisects
 * l and v = +z, (2θ + φ)/2 from the view axis on the left (kept on the visible half), as
 * (1 − 1/M²) of the way: continuous from M = 1, and within a third of a pixel of the highlight
 * at M = 200.
 */
export function viewCentre(thetaDeg: number, phiDeg: number, magnify: number): [number, number] {
  const m = Math.max(1, magnify);
  const k = 1 - 1 / (m * m);
  const half = Math.max(-90, Math.min(90, (2 * thetaDeg + phiDeg) / 2));
  return [k * leftOfViewAxis(half)[0], 0];
}

/**
 * Where the highlight's peak shows in the sphere view at magnify 1, in view units (from the
 * view's centre, x right, y up, 1 = half the view's shorter side; src/shell/where.ts): the point
 * whose normal bisects l and v = +z, (2θ + φ)/2 from the view axis on the left, on a sphere of
 * radius `fill` (scene.ts's SPHERE_FILL). Beyond 90° it is on the far side, at the silhouette.
 */
export function highlightInView(thetaDeg: number, phiDeg: number, fill: number): [number, number] {
  const half = Math.max(-90, Math.min(90, (2 * thetaDeg + phiDeg) / 2));
  return [fill * leftOfViewAxis(half)[0], 0];
}

/** The incidence angles of slide 74's intensity plots. */
export const SLIDE74_INCIDENCE = [60, 25, 0] as const;

export interface IntensityParts {
  ambient: number;
  diffuse: number;
  specular: number;
  total: number;
}

/**
 * Slide 74: what is reflected toward a viewer at angle α (degrees from n, in the plane) for
 * light at incidence θi: ambient k_a, diffuse k_d cos θi (the same for every viewer), specular
 * k_s · lobe(α − θi) (the viewer's angle from r), scaled when normalised.
 */
export function intensityParts(s: PhongState, thetaI: number, alpha: number): IntensityParts {
  const ambient = s.ka;
  const diffuse = s.kd * Math.max(0, cosDeg(thetaI));
  const scale = s.normalized ? normalizationOf(s.model, s.n) : 1;
  const specular = cosDeg(thetaI) > 0 ? s.ks * scale * (s.model === 'phong' ? phongLobeAngle(alpha - thetaI, s.n) : blinnInPlane(thetaI, alpha - thetaI, s.n)) : 0;
  return { ambient, diffuse, specular, total: ambient + diffuse + specular };
}
