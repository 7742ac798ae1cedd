import { describe, expect, it } from 'vitest';
import { MATERIAL_PRESETS } from '../../src/model/lighting.ts';
import { withCommon, type Schema } from '../../src/params/schema.ts';
import { parseQuery, serializeQuery } from '../../src/params/url.ts';
import { reconcile } from '../../src/panels/lights/model.ts';
import { schema } from '../../src/panels/lights/schema.ts';
import { panelState } from '../../src/shell/values.ts';

/** The lights panel as the shell holds it (its schema and its reconcile step), and every notice it raised. */
function lights(query = ''): { state: ReturnType<typeof panelState>; said: Array<{ message: string; key?: string }>; address: () => string } {
  const said: Array<{ message: string; key?: string }> = [];
  const state = panelState({ schema, reconcile }, query, (message, key) => said.push({ message, key }));
  return { state, said, address: () => serializeQuery(state.values(), state.schema) };
}

describe('the reconcile step runs wherever values come in', () => {
  it('the address the panel opens with: fixed before update, the address and a keyed notice follow', () => {
    const l = lights('type=spot&cutoff=120&kc=0&kl=0&kq=0');
    const r = l.state.opened;
    expect(l.state.values().cutoff).toBe(90);
    expect(l.state.values().kc).toBe(1);
    expect(r.fixed).toBe(true);
    expect(r.changed.has('cutoff')).toBe(true);
    expect(l.address()).toContain('cutoff=90');
    expect(l.said.map((s) => s.key)).toEqual(['fix:cutoff', 'fix:kc']);
    expect(l.said[0]!.message).toMatch(/cutoff = “120”.*using 90 instead/);
  });

  it('a later address (the hash, an embed attribute, a lecture step)', () => {
    const l = lights();
    const r = l.state.read('lights=2&l1_type=directional&l1_pos=0,0,0');
    expect(l.state.values().l1_pos).toEqual([0, 0, 1]);
    expect(r.fixed).toBe(true);
    expect([...r.changed].sort()).toEqual(['l1_pos', 'l1_type']);
    expect(l.said.map((s) => s.key)).toEqual(['fix:l1_pos']);
  });

  it('a change (a control, the panel’s own set, the shell’s), and what it fixes is among the changed', () => {
    const l = lights('type=spot');
    const r = l.state.change({ cutoff: 120 });
    expect(l.state.values().cutoff).toBe(90);
    expect(r.fixed).toBe(true);
    expect(l.address()).toContain('cutoff=90');
    expect(l.said.map((s) => s.key)).toEqual(['fix:cutoff']);
    const eye = l.state.change({ eye: [0, 0, 0.5] });
    expect(l.state.values().eye).toEqual([0, 0, 1.5]);
    expect(eye.changed.has('eye')).toBe(true);
  });

  it('a preset is followed by the material, and a changed material makes it custom (no notice: nothing was wrong)', () => {
    const l = lights();
    const r = l.state.change({ preset: 'gold' });
    expect(l.state.values().kd).toEqual(MATERIAL_PRESETS.gold.kd);
    expect([...r.changed].sort()).toEqual(['ka', 'kd', 'ks', 'preset', 'shininess']);
    expect(l.state.change({ ks: [0, 0, 0] }).changed.has('preset')).toBe(true);
    expect(l.state.values().preset).toBe('custom');
    // in an address the preset wins over the material given with it
    l.state.read('preset=jade&kd=0.1,0.1,0.1');
    expect(l.state.values().kd).toEqual(MATERIAL_PRESETS.jade.kd);
    expect(l.said).toEqual([]);
  });

  it('a state that needs no fix keeps its identity (a panel may tell states apart by it)', () => {
    const l = lights('cutoff=30&type=spot');
    const before = l.state.values();
    const r = l.state.read('type=spot&cutoff=30');
    expect(r.changed.size).toBe(0);
    expect(r.fixed).toBe(false);
    expect(l.state.values()).toBe(before);
  });

  it('a panel without one: the values as given', () => {
    const plain: Schema = [{ name: 'x', label: 'x', type: 'number', min: 0, max: 1, default: 0.5 }];
    const said: string[] = [];
    const s = panelState({ schema: plain }, 'x=2', (m) => said.push(m));
    expect(s.opened.fixed).toBe(false);
    expect([...s.opened.changed]).toEqual(['x', 'gamma', 'embed', 'theme', 'layout', 'controls']); // the first frame draws everything
    expect(s.values().x).toBe(1);
    expect(said).toHaveLength(1); // the parser's notice: x is outside 0..1
    expect(s.change({ x: 0.25 }).changed).toEqual(new Set(['x']));
  });
});

describe('the lights panel’s reconcile step', () => {
  const SCHEMA = withCommon(schema);
  const bad = [
    'type=spot&cutoff=120',
    'l1_type=spot&l1_cutoff=170&lights=2',
    'kc=0&kl=0&kq=0',
    'type=directional&pos=0,0,0',
    'type=spot&dir=0,0,0',
    'eye=0,0,0',
    'eye=0,0,1',
    // rounding 0.866025… to 4 decimals lands 1.49995 from the centre: inside again
    'eye=0.1,0.1,0.1',
    'eye=-0.3,0.2,0.01',
    'preset=gold',
    'preset=pearl&kd=0.1,0.1,0.1',
    'lights=8&l7_type=spot&l7_cutoff=100&l7_kc=0&l7_kl=0&l7_kq=0&l7_dir=0,0,0&eye=0.5,0.5,0.5&preset=chrome',
  ];

  it('is idempotent: what it returns needs no fix, whatever came in', () => {
    for (const q of bad) {
      const v = parseQuery(q, SCHEMA).values;
      const all = new Set(Object.keys(v));
      const once = { ...v, ...reconcile(v, all).fixes };
      for (const changed of [all, new Set<string>(), new Set(['preset']), new Set(['kd'])]) {
        const again = reconcile(once, changed);
        expect(again.fixes, `${q} [${[...changed].join(',').slice(0, 40)}]`).toEqual({});
        expect(again.notices, q).toEqual([]);
      }
    }
  });

  it('fixes only what is wrong, and only for lights that are on', () => {
    expect(reconcile(parseQuery('', SCHEMA).values, new Set()).fixes).toEqual({});
    // light 3 is off (lights=2): its cone is nobody's business
    expect(reconcile(parseQuery('l3_type=spot&l3_cutoff=120', SCHEMA).values, new Set()).fixes).toEqual({});
    const eye = reconcile(parseQuery('eye=0.1,0.1,0.1', SCHEMA).values, new Set()).fixes.eye!;
    expect(Math.hypot(...eye)).toBeGreaterThanOrEqual(1.5);
    expect(eye).toEqual([0.8661, 0.8661, 0.8661]);
  });
});
