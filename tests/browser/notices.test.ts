import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { navigate, notices, openPage, type OpenPage } from './harness.ts';

/** Issue 16: a notice belongs to the panel and the address that raised it. */
describe('notices belong to their panel', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/lambert?theta=abc');
  });
  afterAll(async () => {
    expect(p.errors).toEqual([]);
    await p.close();
  });

  it('go when the panel goes, and come back with the address that raised them', async () => {
    const about = (ns: string[]): string[] => ns.filter((n) => n.includes('theta') && n.includes('abc'));
    expect(about(await notices(p.page))).toHaveLength(1);
    await navigate(p.page, '#/phong');
    expect(about(await notices(p.page))).toEqual([]);
    await navigate(p.page, '#/');
    expect(await notices(p.page)).toEqual([]);
    await navigate(p.page, '#/lambert?theta=abc');
    expect(about(await notices(p.page))).toHaveLength(1);
    // the same panel at a new address: the old address's notice goes too
    await navigate(p.page, '#/lambert?theta=40');
    expect(about(await notices(p.page))).toEqual([]);
  });

  it('the router’s own notice stays on the page it sends you to, and goes with the next address', async () => {
    await navigate(p.page, '#/nosuchpanel');
    expect((await notices(p.page)).some((n) => n.includes('nosuchpanel'))).toBe(true);
    await navigate(p.page, '#/lambert');
    expect((await notices(p.page)).some((n) => n.includes('nosuchpanel'))).toBe(false);
  });
});
