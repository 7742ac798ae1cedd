import { withCommon, type PanelValues, type Schema } from '../../src/params/schema.ts';
import { parseQuery } from '../../src/params/url.ts';

/** Every parameter of a panel's schema (and the common ones) at its default, typed. */
export function defaults<S extends Schema>(schema: S): PanelValues<S> {
  return parseQuery('', withCommon(schema)).values;
}
