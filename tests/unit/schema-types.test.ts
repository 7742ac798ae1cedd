/**
 * The typed schemas, at the type level: `npx tsc --noEmit` checks this file (a line marked
 * @ts-expect-error that is no error fails it), vitest runs the few runtime lines.
 */
import { describe, expectTypeOf, it } from 'vitest';
import type { Colour, PanelValues, ParamValue, ParamValues, Schema, ValuesOf } from '../../src/params/schema.ts';
import { withCommon } from '../../src/params/schema.ts';
import { parseQuery } from '../../src/params/url.ts';
import type { LightsValues } from '../../src/panels/lights/model.ts';
import { schema as lights } from '../../src/panels/lights/schema.ts';
import { schema as phong } from '../../src/panels/phong/schema.ts';
import type { PanelHost, PanelModule } from '../../src/shell/panel.ts';

const demo = [
  { name: 'n', label: 'n', type: 'number', min: 0, max: 1, default: 0.5 },
  { name: 'steps', label: 'steps', type: 'integer', min: 1, max: 4, default: 2 },
  { name: 'on', label: 'on', type: 'boolean', default: false },
  { name: 'model', label: 'model', type: 'enum', options: ['phong', 'blinn'], default: 'phong' },
  { name: 'rgb', label: 'rgb', type: 'colour', default: [1, 0, 0] },
  { name: 'pos', label: 'pos', type: 'vector', size: 3, min: -1, max: 1, default: [0, 0, 1] },
  { name: 'xy', label: 'xy', type: 'vector', size: 2, min: 0, max: 1, default: [0.5, 0.5] },
  { name: 'code', label: 'code', type: 'text', maxLength: 10, default: '' },
] as const satisfies Schema;

describe('a schema declared as const gives each panel typed values', () => {
  it('maps each spec to its value type', () => {
    type V = ValuesOf<typeof demo>;
    expectTypeOf<V['n']>().toEqualTypeOf<number>();
    expectTypeOf<V['steps']>().toEqualTypeOf<number>();
    expectTypeOf<V['on']>().toEqualTypeOf<boolean>();
    expectTypeOf<V['model']>().toEqualTypeOf<'phong' | 'blinn'>();
    expectTypeOf<V['rgb']>().toEqualTypeOf<Colour>();
    expectTypeOf<V['pos']>().toEqualTypeOf<readonly [number, number, number]>();
    expectTypeOf<V['xy']>().toEqualTypeOf<readonly [number, number]>();
    expectTypeOf<V['code']>().toEqualTypeOf<string>();
    // the common parameters come with every panel
    expectTypeOf<PanelValues<typeof demo>['theme']>().toEqualTypeOf<'default' | 'projector'>();
    expectTypeOf<PanelValues<typeof demo>['layout']>().toEqualTypeOf<'document' | 'stage' | 'compact'>();
    // an untyped schema gives the untyped record
    expectTypeOf<ValuesOf<Schema>[string]>().toExtend<ParamValue>();
    expectTypeOf<ParamValue>().toExtend<ValuesOf<Schema>[string]>();
    expectTypeOf<ValuesOf<Schema>>().toExtend<ParamValues>();
  });

  it('parseQuery returns them (it is where they are checked at run time)', () => {
    const v = parseQuery('model=blinn', withCommon(phong)).values;
    expectTypeOf(v.model).toEqualTypeOf<'phong' | 'blinn'>();
    expectTypeOf(v.precision).toEqualTypeOf<'highp' | 'mediump'>();
    expectTypeOf(v.gamma).toEqualTypeOf<boolean>();
  });

  it('a wrong enum literal or a wrong parameter name is a type error', () => {
    const v = parseQuery('', withCommon(phong)).values;
    // @ts-expect-error: 'pong' is no option of model
    const m: typeof v.model = 'pong';
    // @ts-expect-error: phong has no parameter shininess (it is n)
    void v.shininess;
    // @ts-expect-error: a vector of 3 is not 2 numbers
    const p: LightsValues['pos'] = [1, 2];
    void [m, p];
  });

  it('the lights panel’s eight lights are typed by name, and host.set by name and value', () => {
    expectTypeOf<LightsValues['l7_cutoff']>().toEqualTypeOf<number>();
    expectTypeOf<LightsValues['l3_type']>().toEqualTypeOf<'ambient' | 'directional' | 'point' | 'spot'>();
    expectTypeOf<LightsValues['type']>().toEqualTypeOf<'ambient' | 'directional' | 'point' | 'spot'>();
    expectTypeOf<keyof LightsValues>().not.toExtend<'l8_type'>();
    const set = (host: PanelHost<LightsValues>): void => {
      host.set({ l2_type: 'spot', eye: [0, 0, 5] });
      // @ts-expect-error: there is no light 8
      host.set({ l8_type: 'spot' });
      // @ts-expect-error: 'laser' is no light type
      host.set({ type: 'laser' });
      // @ts-expect-error: the eye is 3 numbers
      host.set({ eye: [0, 5] });
    };
    void set;
  });

  it('a panel module’s key group and reconcile are checked against its schema', () => {
    const mount = (): never => {
      throw new Error('not mounted in a type test');
    };
    const ok: PanelModule<typeof lights> = { schema: lights, summary: '', key: ['type', 'shininess'], mount };
    // @ts-expect-error: 'shinyness' is not a parameter of the lights panel
    const typo: PanelModule<typeof lights> = { schema: lights, summary: '', key: ['shinyness'], mount };
    const fixes: PanelModule<typeof lights> = {
      schema: lights,
      summary: '',
      key: [],
      mount,
      // @ts-expect-error: a fix must be a value of its parameter's type
      reconcile: () => ({ fixes: { cutoff: 'ninety' }, notices: [] }),
    };
    void [ok, typo, fixes];
  });
});
