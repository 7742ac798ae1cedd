import type { ParamValues, Schema } from '../../src/params/schema.ts';

/** Every parameter of a schema at its default. */
export function defaults(schema: Schema): ParamValues {
  return Object.fromEntries(schema.map((p) => [p.name, p.default as ParamValues[string]]));
}
