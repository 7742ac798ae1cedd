import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { QUIET_MS, whenQuiet } from '../../src/shell/offline.ts';

/** A pointer event as far as whenQuiet reads one (Node has no PointerEvent). */
const pointer = (type: string, buttons: number): Event => Object.assign(new Event(type), { buttons });

describe('the offline cache waits for a pause in the input (whenQuiet)', () => {
  beforeEach(() => void vi.useFakeTimers());
  afterEach(() => void vi.useRealTimers());

  it('runs QUIET_MS after it is set up when nothing is touched', () => {
    const target = new EventTarget();
    const work = vi.fn();
    whenQuiet(target, work);
    vi.advanceTimersByTime(QUIET_MS - 1);
    expect(work).not.toHaveBeenCalled();
    vi.advanceTimersByTime(1);
    expect(work).toHaveBeenCalledTimes(1);
    vi.advanceTimersByTime(60_000);
    expect(work).toHaveBeenCalledTimes(1); // once
  });

  it('waits while a slider moves, and runs QUIET_MS after the last change', () => {
    const target = new EventTarget();
    const work = vi.fn();
    const t0 = Date.now();
    whenQuiet(target, work);
    // a drag from 1 s to 10 s: a change every 100 ms
    vi.advanceTimersByTime(1000);
    for (let t = 1000; t <= 10_000; t += 100) {
      target.dispatchEvent(new Event('input'));
      target.dispatchEvent(pointer('pointermove', 1));
      vi.advanceTimersByTime(100);
    }
    // the last change was at 10 s: nothing until 12 s
    expect(work).not.toHaveBeenCalled();
    vi.advanceTimersByTime(t0 + 10_000 + QUIET_MS - 1 - Date.now());
    expect(work).not.toHaveBeenCalled();
    vi.advanceTimersByTime(1);
    expect(work).toHaveBeenCalledTimes(1);
  });

  it('a key or a press counts, hovering does not', () => {
    for (const [e, waits] of [[new Event('keydown'), true], [pointer('pointerdown', 1), true], [new Event('wheel'), true], [pointer('pointermove', 0), false]] as const) {
      const target = new EventTarget();
      const work = vi.fn();
      whenQuiet(target, work);
      vi.advanceTimersByTime(QUIET_MS - 500);
      target.dispatchEvent(e);
      vi.advanceTimersByTime(500);
      expect(work.mock.calls.length, e.type).toBe(waits ? 0 : 1);
      vi.advanceTimersByTime(QUIET_MS);
      expect(work, e.type).toHaveBeenCalledTimes(1);
    }
  });

  it('cancelled, it never runs and stops listening', () => {
    const target = new EventTarget();
    const work = vi.fn();
    const remove = vi.spyOn(target, 'removeEventListener');
    whenQuiet(target, work)();
    vi.advanceTimersByTime(60_000);
    expect(work).not.toHaveBeenCalled();
    expect(remove.mock.calls.map((c) => c[0]).sort()).toEqual(['input', 'keydown', 'pointerdown', 'pointermove', 'wheel']);
  });
});
