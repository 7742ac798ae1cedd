import { resolve } from 'node:path';
import puppeteer, { type Browser } from 'puppeteer';
import { build } from 'vite';
import { asShipped } from '../../bench/run.mjs';
import type { TestProject } from 'vitest/node';
import { chromiumArgs, findTestBrowser, headlessFor, NO_BROWSER } from './browser-path.ts';
import { serveStatic, type StaticServer } from './server.ts';

export const DIST = resolve(import.meta.dirname, '../.dist');

declare module 'vitest' {
  export interface ProvidedContext {
    wsEndpoint: string;
    baseUrl: string;
    browserPath: string;
    distDir: string;
  }
}

/**
 * One Chromium for the whole browser suite, and the built site served on 127.0.0.1: the tests
 * see what a user's browser sees after `npm run build`.
 */
export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const browserPath = await findTestBrowser();
  if (!browserPath) throw new Error(NO_BROWSER);
  // as `npm run build` makes it (vitest's NODE_ENV=test would keep import.meta.env.DEV code)
  await asShipped(() => build({ root: resolve(import.meta.dirname, '../..'), logLevel: 'warn', build: { outDir: DIST, emptyOutDir: true } }));
  const server: StaticServer = await serveStatic(DIST);
  const browser: Browser = await puppeteer.launch({ executablePath: browserPath, headless: headlessFor(browserPath), args: chromiumArgs() });
  // said once, so that a run's log shows which browser its times are from (see findTestBrowser)
  console.log(`browser tests: ${await browser.version()} (${browserPath})`);
  project.provide('wsEndpoint', browser.wsEndpoint());
  project.provide('baseUrl', server.url);
  project.provide('browserPath', browserPath);
  project.provide('distDir', DIST);
  return async () => {
    await browser.close();
    await server.close();
  };
}
