import type { Schema } from '../../params/schema.ts';

/** The pixel grid of the diagram: 24 × 16 pixels (vertices may lie off it, up to 24 in y). */
export const GRID = { width: 24, height: 16 } as const;

export const schema = [
  { name: 'p', label: 'Point p (x, y in pixels)', type: 'vector', size: 2, min: 0, max: 24, default: [10.5, 8.25], help: 'the point whose barycentric coordinates are shown; drag it in the diagram' },
  { name: 'p1', label: 'Vertex p1 (x, y in pixels)', type: 'vector', size: 2, min: 0, max: 24, default: [3.25, 2.5], help: 'pixel coordinates, y down; drag the handle in the diagram' },
  { name: 'p2', label: 'Vertex p2 (x, y in pixels)', type: 'vector', size: 2, min: 0, max: 24, default: [21.5, 5.75] },
  { name: 'p3', label: 'Vertex p3 (x, y in pixels)', type: 'vector', size: 2, min: 0, max: 24, default: [8.75, 14.5] },
  { name: 'c1', label: 'Colour c1 at p1', type: 'colour', default: [1, 0, 0] },
  { name: 'c2', label: 'Colour c2 at p2', type: 'colour', default: [0, 1, 0] },
  { name: 'c3', label: 'Colour c3 at p3', type: 'colour', default: [0, 0, 1] },
  { name: 'fill', label: 'Pixel colours interpolated', type: 'enum', options: ['affine', 'perspective'], default: 'affine', help: 'affine: linear in screen space, bilinear interpolation (slide 13); perspective: correct for the depths w (slides 93–94)' },
  { name: 'w1', label: 'Depth w1 of p1 (clip w)', type: 'number', min: 0.5, max: 10, default: 1, step: 0.05, help: 'distance in front of the eye; only perspective-correct interpolation uses it' },
  { name: 'w2', label: 'Depth w2 of p2 (clip w)', type: 'number', min: 0.5, max: 10, default: 4, step: 0.05 },
  { name: 'w3', label: 'Depth w3 of p3 (clip w)', type: 'number', min: 0.5, max: 10, default: 1, step: 0.05 },
] as const satisfies Schema;
