import { defineConfig } from 'vitest/config';
import { glslClosure } from './scripts/glsl-closure.ts';
import { SuiteSequencer } from './tests/sequencer.ts';

export default defineConfig({
  // the panels' GLSL records (virtual:glsl/…), served as the files are on disk
  plugins: [glslClosure()],
  test: {
    // the browser files in a fixed order, also without vitest's timing cache (tests/sequencer.ts)
    sequence: { sequencer: SuiteSequencer },
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          // pure Node modules with no shared state between files: one module graph for all of them
          // (a fresh one per file cost 0.35 s each: 18.8 s → 5.6 s; green with the files shuffled)
          isolate: false,
          include: ['tests/unit/**/*.test.ts'],
          environment: 'node',
        },
      },
      {
        extends: true,
        test: {
          name: 'browser',
          include: ['tests/browser/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/browser/global-setup.ts'],
          // the shared check after every test: no console error or uncaught exception
          setupFiles: ['tests/browser/setup.ts'],
          // one Chromium on a 2-core machine: files run one after another
          fileParallelism: false,
          // one worker for all files, not a fresh one per file: each file's setup (puppeteer,
          // the harness, the connection to the shared browser) cost about 1.2 s; the files share
          // no state but the browser, and each opens its own pages (12 files: 79 → 65 s)
          isolate: false,
          testTimeout: 120_000,
          hookTimeout: 180_000,
        },
      },
      {
        // `npm run deep`: the long runs kept out of `npm test` (its goal: 8 minutes here)
        extends: true,
        test: {
          name: 'deep',
          include: ['tests/deep/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/browser/global-setup.ts'],
          setupFiles: ['tests/browser/setup.ts'],
          fileParallelism: false,
          isolate: false,
          testTimeout: 15 * 60_000,
          hookTimeout: 180_000,
        },
      },
    ],
  },
});
