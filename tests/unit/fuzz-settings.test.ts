import { describe, expect, it } from 'vitest';
import { fuzzSettings } from '../browser/robust-util.ts';

describe('the UI fuzzer’s depth and seed', () => {
  const day = new Date(Date.UTC(2026, 11, 15, 23, 59));
  it('npm test: 1,000 actions, the seed is the UTC date as YYYYMMDD', () => {
    expect(fuzzSettings({}, day)).toEqual({ actions: 1000, seed: 20261215 });
    expect(fuzzSettings({}, new Date(Date.UTC(2027, 0, 1))).seed).toBe(20270101);
  });
  it('FUZZ_SEED and FUZZ_ACTIONS override; junk in them is an error, not a silent default', () => {
    expect(fuzzSettings({ FUZZ_SEED: '42', FUZZ_ACTIONS: '300' }, day)).toEqual({ actions: 300, seed: 42 });
    expect(fuzzSettings({ FUZZ_SEED: 'random' }, day).seed).not.toBe(20261215);
    expect(() => fuzzSettings({ FUZZ_SEED: 'abc' }, day)).toThrow(/FUZZ_SEED/);
    expect(() => fuzzSettings({ FUZZ_ACTIONS: '0' }, day)).toThrow(/FUZZ_ACTIONS/);
  });
});
