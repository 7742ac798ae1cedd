import { describe, expect, it } from 'vitest';
import { glStats } from '../../src/gl/stats.ts';
import { DrawTimer, quantile, summarize } from '../../src/gl/timer.ts';

const TIME_ELAPSED_EXT = 0x88bf, GPU_DISJOINT_EXT = 0x8fbb, QUERY_RESULT = 0x8866, QUERY_RESULT_AVAILABLE = 0x8867;

/**
 * A WebGL2 context with a timer-query extension, as far as DrawTimer uses one. A query's result
 * arrives `lag` event-loop turns after it ends (as in a browser: never within the task that
 * issued it); `disjointAt` sets the disjoint flag during the batch that issues that draw.
 */
function fakeGl(o: { ns: (draw: number) => number; lag: number; disjointAt?: number }) {
  let draws = 0, disjoint = false, turn = 0, active: { draw: number; done: number } | null = null;
  const queries = new Set<object>();
  const ended = new Map<object, { draw: number; done: number }>();
  const polls: number[] = [];
  // every setTimeout(0) the timer awaits is one turn
  const tick = (): void => void (turn += 1);
  const gl = {
    FRAMEBUFFER: 1, COLOR_ATTACHMENT0: 2, BACK: 3, FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE: 4, FRAMEBUFFER_BINDING: 5, FLOAT: 6, UNSIGNED_BYTE: 7, RGBA: 8,
    QUERY_RESULT, QUERY_RESULT_AVAILABLE,
    getExtension: (name: string) => (name === 'EXT_disjoint_timer_query_webgl2' ? { TIME_ELAPSED_EXT, GPU_DISJOINT_EXT } : null),
    getParameter(p: number) {
      if (p === GPU_DISJOINT_EXT) {
        const d = disjoint;
        disjoint = false;
        return d;
      }
      return null;
    },
    getFramebufferAttachmentParameter: () => 7,
    readPixels: () => {},
    flush: () => {},
    isContextLost: () => false,
    createQuery() {
      const q = {};
      queries.add(q);
      return q;
    },
    deleteQuery: (q: object) => void queries.delete(q),
    beginQuery(_t: number, q: object) {
      active = { draw: -1, done: -1 };
      ended.set(q, active);
    },
    endQuery() {
      active!.done = turn + o.lag;
      active = null;
    },
    getQueryParameter(q: object, p: number) {
      const e = ended.get(q)!;
      if (p === QUERY_RESULT_AVAILABLE) {
        polls.push(turn);
        return turn >= e.done;
      }
      if (p === QUERY_RESULT) return o.ns(e.draw);
      return null;
    },
  };
  const draw = (): void => {
    if (active) active.draw = draws;
    if (draws === o.disjointAt) disjoint = true;
    draws++;
  };
  return { gl: gl as unknown as WebGL2RenderingContext, draw, tick, live: () => queries.size, draws: () => draws };
}

async function timeWith(f: ReturnType<typeof fakeGl>, repeats: number): Promise<ReturnType<DrawTimer['time']>> {
  const realSetTimeout = globalThis.setTimeout;
  // each wait of the timer is one turn of the fake GPU
  globalThis.setTimeout = ((cb: () => void) => realSetTimeout(() => (f.tick(), cb()), 0)) as typeof setTimeout;
  try {
    return await new DrawTimer(f.gl).time(f.draw, { repeats, batch: 1, warmup: 1 });
  } finally {
    globalThis.setTimeout = realSetTimeout;
  }
}

describe('DrawTimer with a GPU timer', () => {
  it('times each draw with its own query, in milliseconds, and deletes every query', async () => {
    const before = glStats.live.query;
    // draw k takes (k + 1) ms; draw 0 is the warm-up
    const f = fakeGl({ ns: (k) => (k + 1) * 1e6, lag: 2 });
    const t = await timeWith(f, 5);
    expect(t.source).toBe('gpu-timer');
    expect(t.samples).toEqual([2, 3, 4, 5, 6]);
    expect(t.discarded).toBe(0);
    expect(f.live()).toBe(0);
    expect(glStats.live.query).toBe(before);
  });

  it('issues a batch of queries before it waits: the waits do not grow with the samples', async () => {
    const f = fakeGl({ ns: () => 1e6, lag: 3 });
    let turns = 0;
    const realSetTimeout = globalThis.setTimeout;
    globalThis.setTimeout = ((cb: () => void) => realSetTimeout(() => (turns++, f.tick(), cb()), 0)) as typeof setTimeout;
    try {
      await new DrawTimer(f.gl).time(f.draw, { repeats: 20, batch: 1, warmup: 0 });
    } finally {
      globalThis.setTimeout = realSetTimeout;
    }
    // one batch of 20 queries, each available 3 turns after it ended: 3 waits, not 20 × 3
    expect(turns).toBe(3);
  });

  it('drops every sample of a batch during which the GPU was disjoint, then times again', async () => {
    // the warm-up is draw 0; the first batch is draws 1-4 and is disjoint; the second is draws 5-8
    const f = fakeGl({ ns: (k) => k * 1e6, lag: 1, disjointAt: 2 });
    const t = await timeWith(f, 4);
    expect(t.samples).toEqual([5, 6, 7, 8]);
    expect(t.discarded).toBe(4);
    expect(f.live()).toBe(0);
  });

  it('gives up after four times the wanted samples when every batch is disjoint', async () => {
    const f = fakeGl({ ns: () => 1e6, lag: 1 });
    const gl = f.gl as unknown as { getParameter(p: number): unknown };
    const get = gl.getParameter.bind(gl);
    gl.getParameter = (p: number) => (p === GPU_DISJOINT_EXT ? true : get(p));
    const t = await timeWith(f, 3);
    expect(t.samples).toEqual([]);
    expect(t.discarded).toBe(12);
    expect(f.draws()).toBe(1 + 12);
  });
});

describe('quantile (R type 7) and summarize', () => {
  it('interpolates between order statistics', () => {
    expect(quantile([1, 2, 3, 4], 0.5)).toBe(2.5);
    expect(quantile([1, 2, 3, 4], 0.25)).toBe(1.75);
    expect(quantile([10], 0.75)).toBe(10);
    expect(summarize([4, 1, 3, 2])).toEqual({ median: 2.5, iqr: 1.5, min: 1, max: 4 });
  });
});
