import { describe, expect, it } from 'vitest';
import { asObject } from '../../src/gl/view.ts';

/** Issue 16: "cannot draw the The lit sphere" — a view's label must read inside a sentence. */
describe('a view label as the object of a sentence', () => {
  it('drops a leading article and lowers a capital that only started the label', () => {
    expect(`the ${asObject('The lit sphere, seen by the camera')}`).toBe('the lit sphere, seen by the camera');
    expect(`the ${asObject('A plane at a grazing angle')}`).toBe('the plane at a grazing angle');
    expect(`the ${asObject('Shiny sphere')}`).toBe('the shiny sphere');
    expect(`the ${asObject('Two quads with the same vertex colours')}`).toBe('the two quads with the same vertex colours');
  });
  it('keeps names and acronyms as they are', () => {
    expect(asObject('Lambertian sphere')).toBe('Lambertian sphere');
    expect(asObject('Mach-band stimulus')).toBe('Mach-band stimulus');
    expect(asObject('3D view of the surface point')).toBe('3D view of the surface point');
    expect(asObject('RGB cube')).toBe('RGB cube');
  });
});
