import { describe, expect, it } from 'vitest';
import { candidatesOf, clampInto, intersects, parsePlaces, placeLabels, type Box } from '../../src/plot/declutter.ts';

const box = (x: number, y: number, w = 40, h = 16): Box => ({ x, y, w, h });

describe('declutter: placing labels without overlaps', () => {
  it('counts overlapping interiors, not touching edges or empty boxes', () => {
    expect(intersects(box(0, 0), box(39, 15))).toBe(true);
    expect(intersects(box(0, 0), box(40, 0))).toBe(false);
    expect(intersects(box(0, 0), box(0, 16))).toBe(false);
    expect(intersects(box(0, 0), { x: 10, y: 5, w: 0, h: 10 })).toBe(false);
  });

  it('keeps a free label where it was drawn', () => {
    expect(placeLabels([{ candidates: [box(0, 0)], priority: 0 }, { candidates: [box(100, 0)], priority: 0 }])).toEqual([0, 0]);
  });

  it('moves the lower-priority label of a colliding pair to its first free candidate', () => {
    const tick = { candidates: [box(0, 0)], priority: 100 };
    const label = { candidates: [box(10, 4), box(10, 20), box(10, -16)], priority: 0 };
    // the label comes first in the list, but the tick outranks it
    expect(placeLabels([label, tick])).toEqual([1, 0]);
  });

  it('hides a label that has no free candidate, and then it blocks nothing', () => {
    const a = { candidates: [box(0, 0)], priority: 10 };
    const b = { candidates: [box(5, 0), box(5, 5)], priority: 0 };
    const c = { candidates: [box(30, 10)], priority: -1 };
    expect(placeLabels([a, b, c])).toEqual([0, -1, -1]);
    // a hidden label blocks nothing: c overlaps b's second place only, and b is hidden
    const c2 = { candidates: [box(40, 20)], priority: -1 };
    expect(placeLabels([a, b, c2])).toEqual([0, -1, 0]);
    // with a out of the way, b keeps its place and c2 is still free
    expect(placeLabels([{ candidates: [box(200, 0)], priority: 10 }, b, c2])).toEqual([0, 0, 0]);
  });

  it('keeps movable labels off obstacles, but never hides a fixed one for a mark', () => {
    const handle = box(0, 0, 20, 20);
    expect(placeLabels([{ candidates: [box(5, 5), box(30, 5)], priority: 0 }], [handle])).toEqual([1]);
    expect(placeLabels([{ candidates: [box(5, 5)], priority: 100 }], [handle])).toEqual([0]);
  });

  it('prefers candidates inside the bounds; a fixed label stays outside rather than hide, a movable one hides rather than stick out', () => {
    const bounds = box(0, 0, 100, 100);
    expect(placeLabels([{ candidates: [box(90, 10), box(50, 10)], priority: 0 }], [], bounds)).toEqual([1]);
    expect(placeLabels([{ candidates: [box(90, 10)], priority: 0 }], [], bounds)).toEqual([0]);
    // its only place inside is taken: hidden, not drawn where the column would cut it
    const taken = { candidates: [box(50, 10)], priority: 10 };
    expect(placeLabels([taken, { candidates: [box(90, 10), box(50, 10)], priority: 0 }], [], bounds)).toEqual([0, -1]);
    // its own bounds (a plot's clip) rule over the figure's
    expect(placeLabels([{ candidates: [box(40, 10), box(10, 10)], priority: 0, bounds: box(0, 0, 50, 50) }], [], bounds)).toEqual([1]);
    expect(placeLabels([{ candidates: [box(40, 10), box(45, 10)], priority: 0, bounds: box(0, 0, 50, 50) }], [], bounds)).toEqual([-1]);
  });

  it('ties keep the given order', () => {
    expect(placeLabels([{ candidates: [box(0, 0)], priority: 0 }, { candidates: [box(1, 1)], priority: 0 }])).toEqual([0, -1]);
  });

  it('never throws on bad boxes: non-finite candidates are not places', () => {
    expect(placeLabels([{ candidates: [box(NaN, 0), box(0, 0)], priority: NaN }], [box(Infinity, 0)])).toEqual([1]);
    expect(placeLabels([])).toEqual([]);
    expect(placeLabels([{ candidates: [], priority: 0 }])).toEqual([-1]);
  });
});

describe('declutter: candidates stay with what they label', () => {
  it('parses places, dropping unknown words and compass points without an anchor', () => {
    expect(parsePlaces('w se bogus', true)).toEqual(['w', 'se']);
    expect(parsePlaces('w up', false)).toEqual(['up']);
    expect(parsePlaces('', true)).toEqual([]);
    expect(parsePlaces(null, false)).toEqual(['up', 'down']);
    expect(parsePlaces(undefined, true)).toContain('nw');
  });

  it('puts each compass candidate next to the anchor, never further than the label is tall', () => {
    const b = box(105, 80, 50, 18);
    const anchor = [100, 100] as const;
    const cands = candidatesOf(b, ['n', 's', 'e', 'w', 'ne', 'nw', 'se', 'sw'], anchor);
    expect(cands[0]).toEqual(b);
    for (const c of cands.slice(1)) {
      // distance from the anchor to the nearest point of the box
      const dx = Math.max(c.x - anchor[0], 0, anchor[0] - (c.x + c.w));
      const dy = Math.max(c.y - anchor[1], 0, anchor[1] - (c.y + c.h));
      expect(Math.hypot(dx, dy)).toBeLessThanOrEqual(c.h);
      expect([c.w, c.h]).toEqual([50, 18]);
    }
    const [, n, s, e, w] = cands;
    expect(n!.y + n!.h).toBeLessThan(anchor[1]);
    expect(s!.y).toBeGreaterThan(anchor[1]);
    expect(e!.x).toBeGreaterThan(anchor[0]);
    expect(w!.x + w!.w).toBeLessThan(anchor[0]);
  });

  it('shifts up and down by exactly its own height', () => {
    const b = box(0, 50, 30, 12);
    expect(candidatesOf(b, ['up', 'down'])).toEqual([b, { ...b, y: 38 }, { ...b, y: 62 }]);
  });
});

describe('declutter: a label past its figure’s edge is pulled back inside', () => {
  const fig: Box = { x: 0, y: 0, w: 200, h: 100 };
  it('moves the least distance on each axis where the label fits', () => {
    expect(clampInto({ x: 150, y: 10, w: 80, h: 12 }, fig)).toEqual({ x: 120, y: 10, w: 80, h: 12 });
    expect(clampInto({ x: -3, y: 95, w: 40, h: 12 }, fig)).toEqual({ x: 0, y: 88, w: 40, h: 12 });
    // wider than the figure: left where it is on that axis, still pulled on the other
    expect(clampInto({ x: -10, y: -5, w: 250, h: 12 }, fig)).toEqual({ x: -10, y: 0, w: 250, h: 12 });
  });
  it('is null for a label already inside (or one that fits on neither axis)', () => {
    expect(clampInto({ x: 10, y: 10, w: 50, h: 12 }, fig)).toBeNull();
    expect(clampInto({ x: 120, y: 88, w: 80, h: 12 }, fig)).toBeNull(); // touching the edges is inside
    expect(clampInto({ x: -10, y: -10, w: 300, h: 200 }, fig)).toBeNull();
  });
  it('a pulled place is taken only where it is free, and after the label’s own places inside', () => {
    const label = { candidates: [{ x: 170, y: 10, w: 60, h: 12 }, { x: 20, y: 40, w: 60, h: 12 }, clampInto({ x: 170, y: 10, w: 60, h: 12 }, fig)!], priority: 0 };
    expect(placeLabels([label], [], fig)).toEqual([1]); // its own west place first
    const blocker = { candidates: [{ x: 0, y: 35, w: 100, h: 20 }], priority: 10 };
    expect(placeLabels([blocker, label], [], fig)).toEqual([0, 2]); // then the pulled one
  });
});
