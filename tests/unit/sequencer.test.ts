import { readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { BROWSER_ORDER } from '../sequencer.ts';

describe('the browser files’ fixed order (tests/sequencer.ts)', () => {
  it('names every browser test file once, and no file that is gone', () => {
    const files = readdirSync(resolve(import.meta.dirname, '../browser')).filter((f) => f.endsWith('.test.ts')).map((f) => `tests/browser/${f}`);
    expect([...BROWSER_ORDER].sort()).toEqual(files.sort());
    expect(new Set(BROWSER_ORDER).size).toBe(BROWSER_ORDER.length);
  });
});
