import type { Schema } from '../../params/schema.ts';

export const schema = [
  { name: 'p0', label: 'Vertex p0 (x,y,z)', type: 'vector', size: 3, min: -12, max: 12, default: [3, 4, 5], help: 'drag it in the diagram (x and y; z stays)' },
  { name: 'p1', label: 'Vertex p1 (x,y,z)', type: 'vector', size: 3, min: -12, max: 12, default: [10, 5, 2] },
  { name: 'p2', label: 'Vertex p2 (x,y,z)', type: 'vector', size: 3, min: -12, max: 12, default: [4, 9, 3] },
  { name: 'winding', label: 'Point order', type: 'enum', options: ['ccw', 'cw'], default: 'ccw', help: 'ccw: p0, p1, p2 as given; cw: p0, p2, p1 — the cross product flips, and back-face culling drops the triangle' },
  { name: 'spec', label: 'Normals specified', type: 'enum', options: ['vertex', 'face', 'none'], default: 'vertex', help: 'per vertex: a glNormal3f before each glVertex3f; per face: one before the first; none: OpenGL’s initial normal (0, 0, 1) for all' },
  { name: 'n0', label: 'glNormal3f before p0', type: 'vector', size: 3, min: -2, max: 2, default: [1, 1, 1], when: (v) => v.spec !== 'none' },
  { name: 'n1', label: 'glNormal3f before p1', type: 'vector', size: 3, min: -2, max: 2, default: [1, 1, 0], when: (v) => v.spec === 'vertex' },
  { name: 'n2', label: 'glNormal3f before p2', type: 'vector', size: 3, min: -2, max: 2, default: [0, 1, 1], when: (v) => v.spec === 'vertex' },
  { name: 'model', label: 'Model (facet against averaged)', type: 'enum', options: ['teapot', 'bunny', 'cube'], default: 'teapot' },
  { name: 'crease', label: 'Crease angle of the averaged normals', type: 'number', unit: '°', min: 0, max: 180, default: 180, step: 1, help: 'facets meeting at a sharper angle than this are not averaged together: 180 averages all, 0 is the facets’ own normals' },
  { name: 'turn', label: 'Model turned about the vertical axis', type: 'number', unit: '°', min: -180, max: 180, default: 30, step: 0.5 },
] as const satisfies Schema;
