import type { ParamValues, Schema } from '../../params/schema.ts';

// which mesh a control shapes, and which lighting it changes: a control with no effect is hidden
const tessellated = (v: ParamValues): boolean => v.mesh === 'uvsphere' || v.mesh === 'cylinder';
// (a loaded model's "analytic" normals are averaged with crease 180°: its file stores none)
const averaged = (v: ParamValues): boolean => v.normals !== 'analytic' && v.normals !== 'facet';
const specular = (v: ParamValues): boolean => v.model !== 'lambert';
// the compared row draws every shading frequency: the shading control has no effect there
const comparing = (v: ParamValues): boolean => v.compare === 'shading' && v.focus !== 'bands';

export const schema = [
  { name: 'shading', label: 'Shading frequency', type: 'enum', options: ['flat', 'gouraud', 'phong'], default: 'gouraud', help: 'where lighting is computed: once per polygon, at the vertices (colours interpolated), or per pixel (normals interpolated)', when: (v) => !comparing(v) },
  { name: 'compare', label: 'Compare side by side', type: 'enum', options: ['none', 'shading'], default: 'none', help: 'shading: flat | Gouraud | Phong of the same mesh, light and turn in one row', when: (v) => v.focus !== 'bands' },
  { name: 'focus', label: 'Main figure', type: 'enum', options: ['mesh', 'bands'], default: 'mesh', help: 'mesh: the shaded mesh first; bands: the Mach-band stimulus and what the eye reports of it' },
  { name: 'model', label: 'Lighting model', type: 'enum', options: ['lambert', 'phong', 'blinn'], default: 'phong', help: 'what is computed there: diffuse only, or diffuse plus a Phong or Blinn-Phong highlight' },
  { name: 'mesh', label: 'Mesh', type: 'enum', options: ['uvsphere', 'icosphere', 'cube', 'cylinder', 'teapot', 'bunny', 'tjunction'], default: 'uvsphere', help: 'the Utah teapot and the Stanford bunny are loaded when chosen (flat, Gouraud and Phong shading on real models, slides 102–104); tjunction: a curved panel with a vertex on its neighbour’s edge (slide 100)' },
  { name: 'slices', label: 'Slices (around)', type: 'integer', min: 3, max: 256, default: 12, help: 'UV sphere and cylinder: segments around the axis', when: tessellated },
  { name: 'stacks', label: 'Stacks (pole to pole)', type: 'integer', min: 2, max: 128, default: 6, help: 'UV sphere: bands from pole to pole; cylinder: bands along the side', when: tessellated },
  { name: 'subdiv', label: 'Icosphere subdivision level', type: 'integer', min: 0, max: 6, default: 1, help: '20·4^level triangles', when: (v) => v.mesh === 'icosphere' },
  { name: 'normals', label: 'Vertex normals', type: 'enum', options: ['analytic', 'average', 'area', 'angle', 'facet'], default: 'average', help: 'from the shape itself (the loaded models have none: averaged), averaged from the facets (unweighted, by area, by corner angle), or facet: each corner takes its polygon’s normal, so Phong shading lights every pixel with the facet normal (slide 87)' },
  { name: 'crease', label: 'Crease angle', type: 'number', unit: '°', min: 0, max: 180, default: 180, step: 1, help: 'averaged normals: facets meeting at a sharper angle than this keep a hard edge', when: averaged },
  { name: 'n', label: 'Shininess n_shiny', type: 'number', min: 0, max: 1000, default: 30, scale: 'log', logMin: 1, help: 'exponent of the specular lobe', when: specular },
  { name: 'light', label: 'Light', type: 'enum', options: ['directional', 'point'], default: 'directional', help: 'directional: one direction l everywhere (a light at infinity); point: a light at a finite distance, so l changes across a facet (slide 86)' },
  { name: 'light_dist', label: 'Point light’s distance from the mesh centre', type: 'number', min: 1.2, max: 100, default: 2, scale: 'log', logMin: 1.2, help: 'in mesh radii, along the same line as the directional light (60° left, at eye level); no distance attenuation', when: (v) => v.light === 'point' },
  { name: 'camera', label: 'Camera', type: 'enum', options: ['orthographic', 'perspective'], default: 'orthographic', help: 'orthographic: the eye at infinity, one view direction v; perspective: an eye at a finite distance, so v changes across a facet (slide 86)' },
  { name: 'eye_dist', label: 'Eye’s distance from the mesh centre', type: 'number', min: 1.5, max: 100, default: 3, scale: 'log', logMin: 1.5, help: 'in mesh radii; the field of view follows, so the mesh keeps its size', when: (v) => v.camera === 'perspective' },
  { name: 'turn', label: 'Mesh turned about the vertical axis', type: 'number', unit: '°', min: -180, max: 180, default: 0, step: 0.1, help: 'press play to turn it slowly and watch a Gouraud highlight come and go' },
  { name: 'row', label: 'Profile row (height in the view)', type: 'number', min: 0, max: 1, default: 0.5, step: 0.001, help: '0 bottom, 1 top; drag the line in the view' },
  { name: 'wire', label: 'Wireframe overlay', type: 'boolean', default: false },
  { name: 'shownormals', label: 'Draw normals', type: 'enum', options: ['none', 'face', 'vertex'], default: 'none', help: 'short lines: facet normals at the centroids, or the vertex normals used for shading' },
  { name: 'interp', label: 'Interpolation on the grazing plane', type: 'enum', options: ['perspective', 'affine'], default: 'perspective', help: 'perspective-correct (what GPUs do) or linear in screen space' },
  { name: 'pan', label: 'Camera position over the plane', type: 'number', min: -1, max: 1, default: 0, step: 0.01, help: 'move the camera sideways: affine colours swim' },
  { name: 'sigma_c', label: 'Eye model: centre σ', type: 'number', unit: 'px', min: 0.5, max: 20, default: 2, step: 0.1, help: 'difference-of-Gaussians lateral inhibition: width of a receptor’s centre' },
  { name: 'sigma_s', label: 'Eye model: surround σ', type: 'number', unit: 'px', min: 1, max: 60, default: 16, step: 0.1, help: 'width of the inhibiting surround' },
  { name: 'inhibit', label: 'Eye model: surround weight k', type: 'number', min: 0, max: 0.95, default: 0.6, step: 0.01, help: 'how strongly the surround subtracts; 0 = no lateral inhibition' },
] as const satisfies Schema;
