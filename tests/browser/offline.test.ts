import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { Page } from 'puppeteer';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { lambertRatio } from '../../src/model/lambert.ts';
import { compareGolden } from './golden.ts';
import { readout, readView, recordingPage, waitReady } from './harness.ts';
import { serveStatic, type StaticServer } from './server.ts';

const ROOT = resolve(import.meta.dirname, '../..');
const SINGLE = resolve(import.meta.dirname, '../.dist-single');

async function newPage(): Promise<{ page: Page; errors: string[]; requests: string[] }> {
  return recordingPage();
}

describe('dist/ from a sub-folder of a static host', () => {
  let server: StaticServer;
  beforeAll(async () => {
    server = await serveStatic(dirname(inject('distDir')));
  });
  afterAll(async () => {
    await server.close();
  });

  it('holds the element’s script as shading-lab.js', () => {
    expect(existsSync(resolve(inject('distDir'), 'shading-lab.js'))).toBe(true);
    expect(readFileSync(resolve(inject('distDir'), 'shading-lab.js'), 'utf8')).toContain('shading-lab');
  });

  it('works under /.dist/ with every request inside that folder', async () => {
    const { page, requests } = await newPage();
    await page.goto(`${server.url}/.dist/index.html#/lambert?theta=60`, { waitUntil: 'load' });
    await waitReady(page);
    expect(await readout(page, 'ratio')).toBe(lambertRatio(60));
    expect(requests.length).toBeGreaterThan(2);
    expect(requests.filter((u) => !u.startsWith(`${server.url}/.dist/`))).toEqual([]);
    await page.close();
  });
});

describe('npm run build:single: one self-contained file from file://', () => {
  let file: string;
  beforeAll(async () => {
    await build({ root: ROOT, mode: 'single', logLevel: 'warn', build: { outDir: SINGLE, emptyOutDir: true } });
    file = resolve(SINGLE, 'shading-lab.html');
  });

  it('writes exactly one file', () => {
    expect(readdirSync(SINGLE)).toEqual(['shading-lab.html']);
  });

  it('reaches data-ready from file:// with no request outside the file, and draws the same frame as the site', async () => {
    const { page, requests } = await newPage();
    const url = pathToFileURL(file).href;
    await page.goto(`${url}#/lambert`, { waitUntil: 'load' });
    await waitReady(page);
    expect(await readout(page, 'ratio')).toBe(lambertRatio(30));
    const f = await readView(page, 'sphere');
    const g = await compareGolden(page, 'lambert-default', f);
    expect(g.badPixels, g.message).toBe(0);
    // lecture mode works offline too
    await page.evaluate(() => {
      location.hash = '#/lecture?step=3';
    });
    await page.waitForFunction(() => document.querySelector('[data-lecture-count]')?.textContent?.startsWith('3 /'), { polling: 'mutation' });
    await waitReady(page);
    await page.keyboard.press('PageDown');
    await page.waitForFunction(() => location.hash === '#/lecture?step=4', { polling: 'mutation' });
    await waitReady(page);
    const outside = requests.filter((u) => !u.startsWith(url) && !u.startsWith('data:') && !u.startsWith('blob:'));
    expect(requests.some((u) => u.startsWith(url))).toBe(true); // requests are seen at all
    expect(outside).toEqual([]);
    await page.close();
  });
});
