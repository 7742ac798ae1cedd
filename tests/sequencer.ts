import { relative } from 'node:path';
import { BaseSequencer, type TestSpecification } from 'vitest/node';

/**
 * The browser files in a fixed order: the order vitest's own sequencer gives once it has timed a
 * run (failed first, then longest first). Without that cache, as in CI's fresh clone, it runs the
 * largest files first. Measured on this machine, with this session's code: the working tree,
 * same commit and seed, took 546 s in file-size order (cache removed) and 506 s in this order;
 * fresh clones took 519 and 521 s in file-size order, then 471 and 523 s in this order. So this
 * machine's drift (±10 %, a whole run slower or faster at once) is as large as any effect of the
 * order, and the order's effect is not established. It is kept because a fixed order makes one
 * run comparable with the next. A file not listed runs after these, in vitest's order.
 */
export const BROWSER_ORDER = [
  'robust', 'layout', 'numerics-ranges', 'a11y', 'accuracy-bench', 'lights', 'mach', 'firefox', 'phong', 'accuracy',
  'compare', 'questions', 'reflect', 'service-worker', 'figure-text', 'lecture', 'foundation', 'shader', 'embed',
  'export-panels', 'lambert', 'sandbox', 'harness', 'raster', 'numerics', 'export', 'touch', 'first-frame', 'offline',
  'colour', 'npr', 'normals', 'numerics-cost', 'notices',
].map((name) => `tests/browser/${name}.test.ts`);

export class SuiteSequencer extends BaseSequencer {
  override async sort(files: TestSpecification[]): Promise<TestSpecification[]> {
    const base = await super.sort(files);
    const rank = (f: TestSpecification): number => {
      const i = BROWSER_ORDER.indexOf(relative(this.ctx.config.root, f.moduleId).replaceAll('\\', '/'));
      return i < 0 ? BROWSER_ORDER.length : i;
    };
    // projects stay in vitest's order, each one's files sorted by rank (a stable sort)
    const byProject = new Map<string, TestSpecification[]>();
    for (const f of base) byProject.set(f.project.name, [...(byProject.get(f.project.name) ?? []), f]);
    return [...byProject.values()].flatMap((group) => [...group].sort((a, b) => rank(a) - rank(b)));
  }
}
