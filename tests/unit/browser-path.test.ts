import { describe, expect, it } from 'vitest';
import { chromiumArgs, headlessFor } from '../browser/browser-path.ts';

describe('the test browser', () => {
  it('a headless shell runs in puppeteer’s shell mode, a full Chromium in the new headless mode', () => {
    expect(headlessFor('/usr/lib/chromium/chromium-headless-shell')).toBe('shell');
    expect(headlessFor('/home/u/.cache/puppeteer/chrome-headless-shell/linux-156/chrome-headless-shell-linux64/chrome-headless-shell')).toBe('shell');
    expect(headlessFor('/usr/lib/chromium/chromium')).toBe(true);
    expect(headlessFor('/usr/bin/google-chrome')).toBe(true);
  });

  it('draws WebGL2 with SwiftShader and composites the page on the CPU', () => {
    const args = chromiumArgs(['--extra']);
    for (const a of ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu-compositing', '--extra']) expect(args).toContain(a);
  });
});
