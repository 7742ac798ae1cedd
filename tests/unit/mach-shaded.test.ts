import { describe, expect, it } from 'vitest';
import { shadedDefines, type LightingModel, type ShadingFrequency } from '../../src/panels/mach/shaded.ts';
import { programKey } from '../../src/shaderlib/assemble.ts';

describe('shading frequency × lighting model', () => {
  it('gives each of the nine combinations its own program', () => {
    const keys = new Set<string>();
    for (const shading of ['flat', 'gouraud', 'phong'] as ShadingFrequency[]) {
      for (const model of ['lambert', 'phong', 'blinn'] as LightingModel[]) {
        const d = shadedDefines({ shading, model, shininess: 30, projection: 'orthographic', gamma: false });
        expect(d.SHADING_FREQUENCY).toBe({ flat: 'SHADING_FLAT', gouraud: 'SHADING_GOURAUD', phong: 'SHADING_PHONG' }[shading]);
        expect(d.SPECULAR_MODEL).toBe({ lambert: 'SPECULAR_NONE', phong: 'SPECULAR_PHONG', blinn: 'SPECULAR_BLINN' }[model]);
        keys.add(programKey('surface', d));
      }
    }
    expect(keys.size).toBe(9);
  });
});
