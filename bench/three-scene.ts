/**
 * The benchmark scene in three.js (a dev dependency: never imported under src/).
 *
 * Diffuse: MeshLambertMaterial. three's lights are physically based: a DirectionalLight of
 * intensity I gives irradiance I (n·l), and Lambert's BRDF is k_d / π, so the reflected value is
 * I k_d (n·l) / π. The light's intensity is set to π, which makes it k_d (n·l): the lecture's
 * formula with I_light = 1, comparable with the same reference. Colour management is off and
 * the output linear without tone mapping, so 0.7 is written as 0.7.
 * Specular: MeshPhongMaterial, timed only: its lobe is a normalised Blinn-Phong with a Fresnel
 * term, not the lecture's (r·v)^n.
 */
import { ColorManagement, DirectionalLight, LinearSRGBColorSpace, Mesh, MeshLambertMaterial, MeshPhongMaterial, NoToneMapping, OrthographicCamera, Scene, SphereGeometry, WebGLRenderer, Color } from 'three';

export interface ThreeSetup {
  renderer: WebGLRenderer;
  scene: Scene;
  camera: OrthographicCamera;
  geometry: SphereGeometry;
}

export interface ThreeOptions {
  scene: 'diffuse' | 'specular';
  seg: number;
  width: number;
  height: number;
  /** view-space half-extent of the view in x and y (the lab's orthographic scale, inverted) */
  halfX: number;
  halfY: number;
  /** toward the light, view space (the camera looks along −z, so view space = world space here) */
  light: readonly [number, number, number];
  kd: number;
  ks: number;
  shininess: number;
}

export function buildThree(canvas: HTMLCanvasElement, o: ThreeOptions): ThreeSetup {
  ColorManagement.enabled = false;
  const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, depth: true });
  renderer.outputColorSpace = LinearSRGBColorSpace;
  renderer.toneMapping = NoToneMapping;
  renderer.setPixelRatio(1);
  renderer.setSize(o.width, o.height, false);
  renderer.setClearColor(0x000000, 0);
  const camera = new OrthographicCamera(-o.halfX, o.halfX, o.halfY, -o.halfY, 0.1, 10);
  camera.position.set(0, 0, 2);
  camera.lookAt(0, 0, 0);
  const scene = new Scene();
  const light = new DirectionalLight(0xffffff, Math.PI); // π: cancels the 1/π of three's Lambert BRDF
  light.position.set(o.light[0], o.light[1], o.light[2]);
  scene.add(light);
  const geometry = new SphereGeometry(1, o.seg, o.seg / 2);
  const grey = (x: number): Color => new Color(x, x, x);
  const material = o.scene === 'diffuse' ? new MeshLambertMaterial({ color: grey(o.kd) }) : new MeshPhongMaterial({ color: grey(o.kd), specular: grey(o.ks), shininess: o.shininess });
  scene.add(new Mesh(geometry, material));
  return { renderer, scene, camera, geometry };
}
