import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { ParamSpec } from '../../src/params/schema.ts';
import { defaults, formatValue } from '../../src/params/url.ts';
import { PANEL_INFO } from '../unit/panels.ts';
import { toByte } from '../../src/model/encode.ts';
import { visitRoutes } from './in-page.ts';
import { navigate, openPage, readout, type OpenPage } from './harness.ts';

/** The ends of a parameter's declared range (every option of an enum), as URL values. */
function ends(p: ParamSpec): string[] {
  switch (p.type) {
    case 'number':
    case 'integer':
      return [formatValue(p, p.min), formatValue(p, p.max)];
    case 'vector':
      return [formatValue(p, Array(p.size).fill(p.min)), formatValue(p, Array(p.size).fill(p.max))];
    case 'boolean':
      return ['0', '1'];
    case 'enum':
      return [...p.options];
    case 'colour':
      return ['0,0,0', '1,1,1'];
    case 'names':
      return [''];
    case 'text':
      // the empty text (the task's starter) and a valid one at the length cap; junk text is code
      // that does not compile, which says so in a notice (tests/browser/shader.test.ts)
      return ['', `return vec3(0.0);${' '.repeat(Math.max(0, p.maxLength - 17))}`];
  }
}

/**
 * Issue 7, in the lab: every panel parameter accepts its full declared range, ends included,
 * without a console error, a notice (the value is valid), a NaN readout or a black frame.
 * Each end is tried alone (others at their defaults), where an entirely black view means NaN
 * or nothing drawn; then all lower ends and all upper ends together, where black can be right
 * (k_a = k_d = k_s = 0), so only errors, notices and readouts are checked.
 */
/**
 * A parameter its panel does not use at the defaults (`when` says so: a light that is off, a
 * field its light's type has not) changed nothing on screen when tried alone. It is tried where
 * it is used instead, with the other unused parameters of its group at the same end: one address
 * per group and end, after `enable`. The lights panel is the one with such groups: light k's
 * fields (light 0 unprefixed), on as a spot, which uses every field, with all eight lights on;
 * the type of a light that is off is tried in each of its options with all lights on. (Tried
 * alone, the fields of the six lights that are off were 150 of #/lights's 200 addresses.)
 */
const GROUPS: Record<string, { group(name: string): string; enable(group: string): string; switch: string }> = {
  lights: { group: (name) => /^l\d_/.exec(name)?.[0] ?? '', enable: (g) => `lights=8&${g}type=spot`, switch: 'type' },
};

describe('every parameter at the ends of its range', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/', { width: 480, height: 360 });
  });
  afterAll(async () => {
    await p.close();
  });

  for (const { meta, schema } of PANEL_INFO) {
    it(`#/${meta.id}`, async () => {
      const routes: string[] = [];
      const own = schema.filter((s) => s.name !== 'embed');
      const at = defaults(schema);
      const groups = GROUPS[meta.id];
      const unused = own.filter((s) => !!groups && 'when' in s && typeof s.when === 'function' && !s.when(at));
      for (const s of own) if (!unused.includes(s)) for (const v of ends(s)) routes.push(`#/${meta.id}?${s.name}=${encodeURIComponent(v)}`);
      const single = routes.length;
      if (groups) {
        const byGroup = new Map<string, ParamSpec[]>();
        for (const s of unused) byGroup.set(groups.group(s.name), [...(byGroup.get(groups.group(s.name)) ?? []), s]);
        for (const [g, specs] of byGroup) {
          for (const k of [0, 1]) {
            const fields = specs.filter((s) => s.name !== `${g}${groups.switch}`);
            routes.push(`#/${meta.id}?${groups.enable(g)}&${fields.map((s) => `${s.name}=${encodeURIComponent(ends(s)[k === 0 ? 0 : ends(s).length - 1]!)}`).join('&')}`);
          }
          const sw = specs.find((s) => s.name === `${g}${groups.switch}`);
          if (sw) for (const v of ends(sw)) routes.push(`#/${meta.id}?${groups.enable(g).replace(`${g}${groups.switch}=spot`, `${sw.name}=${v}`)}`);
        }
      }
      for (const k of [0, 1]) routes.push(`#/${meta.id}?${own.map((s) => `${s.name}=${encodeURIComponent(ends(s)[k === 0 ? 0 : ends(s).length - 1]!)}`).join('&')}`);
      const problems: string[] = [];
      await p.page.$$eval('[role="alert"] .notice', (els) => els.forEach((e) => e.remove()));
      // each address checked inside the page (tests/browser/in-page.ts), its notices removed so
      // that they are not the next address's; a view's pixels stay in the page (a megabyte each)
      const reports = [
        ...(await visitRoutes(p.page, routes.slice(0, single), { clearNotices: true, blackViews: true })),
        ...(await visitRoutes(p.page, routes.slice(single), { clearNotices: true })),
      ];
      expect(reports.length, 'every address was visited').toBe(routes.length);
      for (const r of reports) {
        if (r.hung) problems.push(`${r.route}: data-ready never came`);
        // a value that is valid alone but not with the others at their defaults (the issue's
        // "k_c, k_l, k_q not all zero") is fixed with a notice that says "… with …": allowed
        const alerts = r.notices.filter((m) => !/ with /.test(m));
        if (alerts.length) problems.push(`${r.route}: notice ${JSON.stringify(alerts)}`);
        if (r.badReadouts.length) problems.push(`${r.route}: readouts ${r.badReadouts.join(', ')}`);
        for (const name of r.blackViews) problems.push(`${r.route}: view ${name} is entirely black`);
      }
      expect(problems).toEqual([]);
      expect(routes.length).toBeGreaterThanOrEqual(2);
    }, 5 * 60_000); // #/lights has over 200 routes: past the suite's 120 s default under load (baseline: timed out)
  }
});

describe('honesty notes next to the control', () => {
  it('#/lambert says when the centre is lit below one 8-bit level, and only then', async () => {
    const p = await openPage('#/lambert?theta=89.95&kd=1&intensity=1', { width: 800, height: 600 });
    try {
      const note = (): Promise<string[]> => p.page.$$eval('.control[data-param="theta"] [data-honesty="below-8bit"]', (els) => els.map((e) => e.textContent ?? ''));
      const first = await note();
      expect(first.length).toBe(1);
      expect(first[0]).toMatch(/below one 8-bit level/);
      // cos 89.95° = 8.7e-4: the readout is positive, its 8-bit level is 0
      const d = await readout(p.page, 'diffuse');
      expect(d).toBeGreaterThan(0);
      expect(toByte(d)).toBe(0);
      await navigate(p.page, '#/lambert?theta=89.7&kd=1&intensity=1'); // cos = 5.2e-3: level 1
      expect(await note()).toEqual([]);
      await navigate(p.page, '#/lambert?theta=89.95&kd=1&intensity=1&gamma=1'); // gamma lifts it
      expect(await note()).toEqual([]);
    } finally {
      await p.close();
    }
  });
});
