import { spawn, type ChildProcess } from 'node:child_process';
import { accessSync, constants, existsSync } from 'node:fs';
import puppeteer, { type Browser, type Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Vec3 } from '../../src/model/vec.ts';
import { builtInSteps } from '../../src/shell/lecture-query.ts';
import { LECTURE_STATES } from '../../src/shell/lecture-states.ts';
import { PANEL_INFO } from '../unit/panels.ts';
import { navigate, readView, recordingPage, url, waitReady, type OpenPage } from './harness.ts';
import { visitRoutes } from './in-page.ts';
import { comparePixels, expectedPixel } from './lambert-pixels.ts';
import { panelIds } from './robust-util.ts';

/**
 * A second engine: students open the lab in Firefox too, whose WebGL2 here is Mesa's llvmpipe
 * (its GLSL front end is stricter than ANGLE's in places). A smoke run, not a second suite: every
 * panel and every lecture step gets ready with no console error, and Lambert pixels match the
 * formula within 2/255 (different rasteriser, different rounding). Goldens stay Chromium's.
 *
 * Headless Firefox has no WebGL here, so it runs in a real window on a virtual X display (Xvfb),
 * started by this test when no DISPLAY is set. Both must be installed: a missing one fails the
 * test with the command that installs it (`.ci/run` does).
 */
const INSTALL = 'Debian: `apt-get install firefox-esr xvfb` (.ci/run installs both)';

function executable(candidates: Array<string | undefined>): string | undefined {
  for (const c of candidates) {
    if (!c) continue;
    try {
      accessSync(c, constants.X_OK);
      return c;
    } catch {
      // not this one
    }
  }
  return undefined;
}

/** The display Firefox opens its window on: $DISPLAY, or an Xvfb of our own. */
async function startDisplay(): Promise<{ display: string; stop(): void }> {
  if (process.env.DISPLAY) return { display: process.env.DISPLAY, stop: () => {} };
  const xvfb = executable(['/usr/bin/Xvfb', '/usr/local/bin/Xvfb']);
  if (!xvfb) throw new Error(`No DISPLAY and no Xvfb to make one: Firefox has no WebGL2 headless. ${INSTALL}`);
  // a display number no other run on this machine is likely to hold
  for (let n = 90 + (process.pid % 50); ; n++) {
    if (existsSync(`/tmp/.X11-unix/X${n}`) || existsSync(`/tmp/.X${n}-lock`)) continue;
    const proc: ChildProcess = spawn(xvfb, [`:${n}`, '-screen', '0', '1600x1000x24', '-nolisten', 'tcp'], { stdio: 'ignore' });
    for (let i = 0; i < 100 && !existsSync(`/tmp/.X11-unix/X${n}`); i++) {
      if (proc.exitCode !== null) break;
      await new Promise((r) => setTimeout(r, 100));
    }
    if (!existsSync(`/tmp/.X11-unix/X${n}`)) {
      proc.kill();
      throw new Error(`Xvfb :${n} did not start`);
    }
    return { display: `:${n}`, stop: () => void proc.kill() };
  }
}

const steps = builtInSteps(LECTURE_STATES, (id) => PANEL_INFO.some((p) => p.meta.id === id));

describe('Firefox (Mesa llvmpipe) smoke run', () => {
  let browser: Browser | undefined;
  let stopDisplay = (): void => {};
  let p: OpenPage;
  let page: Page;

  beforeAll(async () => {
    const firefox = executable([process.env.FIREFOX_PATH, '/usr/bin/firefox-esr', '/usr/bin/firefox', '/usr/lib/firefox-esr/firefox-esr']);
    if (!firefox) throw new Error(`No Firefox found: set FIREFOX_PATH or install one. ${INSTALL}`);
    const d = await startDisplay();
    stopDisplay = d.stop;
    browser = await puppeteer.launch({ browser: 'firefox', executablePath: firefox, headless: false, env: { ...process.env, DISPLAY: d.display }, extraPrefsFirefox: { 'webgl.force-enabled': true } });
    p = await recordingPage({ browser });
    page = p.page;
    await page.goto(url('#/'));
    await waitReady(page);
  });
  afterAll(async () => {
    await browser?.close();
    stopDisplay();
  });

  it('has WebGL2', async () => {
    const renderer = await page.evaluate(() => {
      const gl = document.createElement('canvas').getContext('webgl2');
      return gl ? String(gl.getParameter(gl.RENDERER)) : null;
    });
    console.log(`Firefox ${await browser!.version()}, WebGL2 renderer: ${renderer}`);
    expect(renderer, 'Firefox gave no WebGL2 context').not.toBeNull();
  });

  it('opens every panel: ready, every view drawn, every readout a number', async () => {
    const ids = await panelIds(page);
    expect(ids.length).toBe(PANEL_INFO.length);
    const reports = await visitRoutes(page, ids.map((id) => `#/${id}`));
    expect(reports.map((r) => r.panel)).toEqual(ids);
    for (const r of reports) {
      expect(r.hung, `${r.route}: data-ready`).toBe(false);
      expect(r.viewMessages, `${r.route}: a view could not draw`).toEqual([]);
      expect(r.badReadouts, r.route).toEqual([]);
    }
  });

  it('shows every lecture step', async () => {
    expect(steps.length).toBeGreaterThan(10);
    // each step checked inside the page (tests/browser/in-page.ts): a BiDi round trip costs tens of ms
    const reports = await visitRoutes(page, steps.map((_, i) => `#/lecture?step=${i + 1}`));
    expect(reports.length, 'every step was reached').toBe(steps.length);
    reports.forEach((r, i) => {
      expect(r.hung, `step ${i + 1}: shown and ready`).toBe(false);
      expect(r.panel, `step ${i + 1}`).toBe(steps[i]!.panel);
      expect(r.badReadouts, `step ${i + 1}`).toEqual([]);
    });
  });

  it('draws Lambert sphere pixels within 2/255 of the formula', async () => {
    for (const [route, theta, kd, intensity, light, surface] of [
      ['#/lambert?theta=60&kd=1&intensity=1', 60, 1, 1, [1, 1, 1], [1, 1, 1]],
      ['#/lambert?theta=-75&kd=0.5&intensity=1.7&light=1,0.5,0.25&surface=0.2,1,0.6', -75, 0.5, 1.7, [1, 0.5, 0.25], [0.2, 1, 0.6]],
    ] as const) {
      await navigate(page, route);
      const f = await readView(page, 'sphere');
      const r = comparePixels(f, (x, y) => expectedPixel(f, x, y, theta, kd, intensity, light as Vec3, surface as Vec3, true));
      expect(r.count, route).toBeGreaterThanOrEqual(100);
      expect(r.maxErr, route).toBeLessThanOrEqual(2 / 255);
    }
  });
});
