import { describe, expect, it } from 'vitest';
import { validateSchema, withCommon, type NumberParam, type Schema } from '../../src/params/schema.ts';
import { coerce, defaults, formatRoute, parseColour, parseNumber, parseQuery, parseRoute, serializeQuery } from '../../src/params/url.ts';
import { logSliderToValue, valueToLogSlider } from '../../src/ui/controls.ts';
import { schema as phongSchema } from '../../src/panels/phong/schema.ts';
import { PANEL_INFO } from './panels.ts';

const schema: Schema = withCommon([
  { name: 'theta', label: 'θ', type: 'number', unit: '°', min: -180, max: 180, default: 30 },
  { name: 'n', label: 'n', type: 'number', min: 0, max: 1e6, default: 10, scale: 'log', logMin: 0.1 },
  { name: 'steps', label: 'steps', type: 'integer', min: 1, max: 4, default: 4 },
  { name: 'model', label: 'model', type: 'enum', options: ['phong', 'blinn'], default: 'phong' },
  { name: 'clamp', label: 'clamp', type: 'boolean', default: true },
  { name: 'light', label: 'light', type: 'colour', default: [1, 1, 1] },
  { name: 'pos', label: 'pos', type: 'vector', size: 3, min: -10, max: 10, default: [0, 1, 2] },
]);

describe('every panel schema', () => {
  it('is valid (defaults in range, unique names)', () => {
    expect(PANEL_INFO.length).toBeGreaterThan(0);
    for (const { meta, schema: s } of PANEL_INFO) expect(validateSchema(withCommon(s)), meta.id).toEqual([]);
  });

  it('comes with its one line for the home page and the menu (summary.ts): a sentence', () => {
    for (const { meta, summary } of PANEL_INFO) expect(summary, meta.id).toMatch(/^[A-Z].{30,}[.)]$/);
  });
});

describe('numbers in the address', () => {
  it('accepts plain decimals and exponent notation only', () => {
    expect(parseNumber('30')).toBe(30);
    expect(parseNumber('-1.5')).toBe(-1.5);
    expect(parseNumber('1e4')).toBe(1e4);
    expect(parseNumber('.5')).toBe(0.5);
    for (const bad of ['abc', '', ' ', 'NaN', 'Infinity', '0x10', '1,5', '1e', '--1', '3px']) expect(parseNumber(bad), bad).toBeUndefined();
    expect(parseNumber('1e999')).toBe(Infinity);
  });
});

describe('parseQuery', () => {
  it('gives the defaults for an empty query', () => {
    expect(parseQuery('', schema)).toEqual({ values: Object.fromEntries(schema.map((p) => [p.name, p.default])), notices: [] });
    expect(defaults(schema)).toEqual(parseQuery('', schema).values);
  });
  it('reads every type', () => {
    const r = parseQuery('theta=-45&n=1e4&steps=2&model=blinn&clamp=0&light=%23ff8000&pos=1,2,3&gamma=1', schema);
    expect(r.notices).toEqual([]);
    expect(r.values).toMatchObject({ theta: -45, n: 1e4, steps: 2, model: 'blinn', clamp: false, light: [1, 128 / 255, 0], pos: [1, 2, 3], gamma: true });
  });
  it('replaces what cannot be used, with a notice naming the parameter, the given and the used value', () => {
    const cases: Array<[string, string, unknown]> = [
      ['theta=abc', 'theta', 30],
      ['theta=1e999', 'theta', 180],
      ['theta=-1e999', 'theta', -180],
      ['theta=200', 'theta', 180],
      ['n=-1', 'n', 0],
      ['steps=2.6', 'steps', 3],
      ['steps=9', 'steps', 4],
      ['model=gouraud', 'model', 'phong'],
      ['clamp=yes', 'clamp', true],
      ['light=2,0,0', 'light', [1, 0, 0]],
      ['light=red', 'light', [1, 1, 1]],
      ['pos=1,2', 'pos', [0, 1, 2]],
      ['pos=1,2,99', 'pos', [1, 2, 10]],
      ['theta=', 'theta', 30],
      ['theta', 'theta', 30],
    ];
    for (const [q, name, used] of cases) {
      const r = parseQuery(q, schema);
      expect(r.values[name], q).toEqual(used);
      expect(r.notices.length, q).toBe(1);
      expect(r.notices[0]!.param).toBe(name);
      expect(r.notices[0]!.message).toContain(name);
    }
  });
  it('reports unknown parameters and ignores them', () => {
    const r = parseQuery('nosuch=3&theta=10', schema);
    expect(r.values.theta).toBe(10);
    expect(r.notices.map((n) => n.param)).toEqual(['nosuch']);
  });
  it('never throws on hostile input', () => {
    for (const q of ['%', '%E0%A4%A', '&&&', '=&=', '<script>alert(1)</script>=1', 'theta=<img src=x onerror=alert(1)>', 'theta=' + '9'.repeat(5000), '__proto__=1', 'constructor=1', 'theta=1&theta=2']) {
      expect(() => parseQuery(q, schema)).not.toThrow();
      const r = parseQuery(q, schema);
      for (const p of schema) expect(r.values[p.name], q).toBeDefined();
    }
    expect(parseQuery('theta=1&theta=2', schema).values.theta).toBe(2);
    expect(Object.prototype.hasOwnProperty.call(parseQuery('__proto__=1', schema).values, '__proto__')).toBe(false);
  });
  it('round-trips through serializeQuery, writing only what differs from the defaults', () => {
    const q = 'theta=-45&n=10000&model=blinn&clamp=0&light=1,0.5,0&pos=1,2,3';
    const v = parseQuery(q, schema).values;
    expect(serializeQuery(v, schema)).toBe(q);
    expect(serializeQuery(defaults(schema), schema)).toBe('');
    expect(parseQuery(serializeQuery(v, schema), schema).values).toEqual(v);
  });
  it('keeps a doubles exactly', () => {
    const v = { ...defaults(schema), theta: 0.1 + 0.2 };
    expect(parseQuery(serializeQuery(v, schema), schema).values.theta).toBe(0.1 + 0.2);
  });
});

describe('coerce', () => {
  it('accepts enum names case-insensitively and colours as #rrggbb', () => {
    expect(coerce(schema[3]!, 'BLINN').value).toBe('blinn');
    expect(parseColour('#000000')).toEqual([0, 0, 0]);
    expect(parseColour('0.5,0.25,1')).toEqual([0.5, 0.25, 1]);
    expect(parseColour('1,2')).toBeUndefined();
  });
});

describe('routes', () => {
  it('reads #/<panel>?<query> and the home page', () => {
    expect(parseRoute('#/lambert?theta=60')).toEqual({ panel: 'lambert', query: 'theta=60' });
    expect(parseRoute('')).toEqual({ panel: '', query: '' });
    expect(parseRoute('#/')).toEqual({ panel: '', query: '' });
    expect(parseRoute('#/phong/')).toEqual({ panel: 'phong', query: '' });
    expect(formatRoute('lambert', 'theta=60')).toBe('#/lambert?theta=60');
    expect(formatRoute('lambert', '')).toBe('#/lambert');
  });
});

describe('logarithmic slider', () => {
  const n = schema[1]! as Extract<(typeof schema)[number], { type: 'number' }>;
  it('maps the ends and is monotonic', () => {
    expect(logSliderToValue(n, 0)).toBe(0);
    expect(logSliderToValue(n, 1)).toBeCloseTo(0.1, 12);
    expect(logSliderToValue(n, 1000)).toBe(1e6);
    let prev = -1;
    for (let i = 0; i <= 1000; i++) {
      const v = logSliderToValue(n, i);
      expect(v).toBeGreaterThanOrEqual(prev);
      prev = v;
    }
  });
  it('puts a value back within half a slider step (7 decades over 999 steps: ×1.0163 a step) plus 3-digit rounding', () => {
    for (const v of [0.1, 1, 10, 100, 1e4, 1e6]) expect(Math.abs(logSliderToValue(n, valueToLogSlider(n, v)) / v - 1)).toBeLessThan(0.0082 + 0.005);
    expect(valueToLogSlider(n, 0)).toBe(0);
  });
});

describe('a slider shorter than its number box (sliderMax)', () => {
  const phongN = phongSchema.find((p) => p.name === 'n') as NumberParam;
  it('the Phong n slider runs 1..1000, with slide 66’s 1..100 over two thirds of its travel', () => {
    expect(logSliderToValue(phongN, 0)).toBe(0);
    expect(logSliderToValue(phongN, 1)).toBe(1);
    expect(logSliderToValue(phongN, 1000)).toBe(1000);
    // the share of the travel that n = 1..100 takes
    expect((valueToLogSlider(phongN, 100) - valueToLogSlider(phongN, 1)) / 999).toBeGreaterThan(0.66);
    // values beyond the slider pin it at its end; the range itself still reaches 10⁶
    expect(valueToLogSlider(phongN, 1e6)).toBe(1000);
    expect(phongN.max).toBe(1e6);
    expect(validateSchema([{ ...phongN, sliderMax: 2e6 }])).toEqual(['n: sliderMax outside the range']);
  });
});
