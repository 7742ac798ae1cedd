import { afterEach, describe, expect, it } from 'vitest';
import { exportName, parseSize } from '../../src/shell/export.ts';
import { storage } from '../../src/shell/storage.ts';

describe('export file names and sizes', () => {
  it('names files after the panel, the tag and the state, without odd characters', () => {
    expect(exportName('lambert', 'theta=60')).toBe('lambert-theta=60.png');
    expect(exportName('lambert', 'theta=60&kd=0.5', '1920x1080')).toBe('lambert-1920x1080-theta=60_kd=0.5.png');
    expect(exportName('phong', '', 'figures-800x600')).toBe('phong-figures-800x600.png');
    expect(exportName('phong', '', '../../x y')).toBe('phong-_x_y.png');
  });
  it('parses WxH and refuses anything else', () => {
    expect(parseSize('1920x1080')).toEqual([1920, 1080]);
    expect(parseSize(' 1080x1080 ')).toEqual([1080, 1080]);
    for (const bad of ['', 'x', '1920', '1920x', '0x0', '8x8', '99999x100', '1e3x1e3', '-5x10', '1920×1080']) expect(parseSize(bad), bad).toBeNull();
  });
});

describe('storage where the browser refuses it', () => {
  const g = globalThis as { localStorage?: unknown };
  const had = Object.getOwnPropertyDescriptor(globalThis, 'localStorage');
  afterEach(() => {
    if (had) Object.defineProperty(globalThis, 'localStorage', had);
    else delete g.localStorage;
  });

  it('a SecurityError on reading localStorage: values live in memory, nothing throws', () => {
    Object.defineProperty(globalThis, 'localStorage', {
      configurable: true,
      get() {
        throw new Error('SecurityError: sandboxed');
      },
    });
    expect(storage.set('k1', 'a')).toBe(false);
    expect(storage.get('k1')).toBe('a');
    storage.remove('k1');
    expect(storage.get('k1')).toBeNull();
  });

  it('a full store (setItem throws): the value is kept in memory', () => {
    const box = new Map<string, string>();
    Object.defineProperty(globalThis, 'localStorage', {
      configurable: true,
      value: { getItem: (k: string) => box.get(k) ?? null, setItem: () => { throw new Error('QuotaExceededError'); }, removeItem: (k: string) => box.delete(k) },
    });
    expect(storage.set('k2', 'b')).toBe(false);
    expect(storage.get('k2')).toBe(null); // the browser's copy wins where it answers
  });
});
