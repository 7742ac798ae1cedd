/**
 * Phones and tablets (issue 14): drags work by touch through pointer events, the page does not
 * pan instead (touch-action), and every target measures at least 44 CSS px under a coarse pointer.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { address, type OpenPage, recordingPage, url, waitReady } from './harness.ts';

const PHONE = { width: 390, height: 844, deviceScaleFactor: 2, isMobile: true, hasTouch: true };

async function phone(route: string): Promise<OpenPage> {
  const o = await recordingPage();
  await o.page.emulate({ viewport: PHONE, userAgent: 'Mozilla/5.0 (Linux; Android 14; Pixel 8) AppleWebKit/537.36 (KHTML, like Gecko) Chrome/140.0 Mobile Safari/537.36' });
  await o.page.goto(url(route), { waitUntil: 'load' });
  await waitReady(o.page);
  return o;
}

/**
 * The centre of an element in viewport coordinates, after scrolling it to the middle and letting
 * the page settle for two frames (a figure that resizes after the scroll moves the element: a
 * tap at coordinates measured before that can miss it).
 */
async function centreOf(o: OpenPage, selector: string): Promise<{ x: number; y: number }> {
  // a tap at the centre must land on the element: the point is checked with elementFromPoint,
  // and measured again after two more frames while something else lies there (a full run once
  // tapped the PNG button's old place and waited 30 s for a menu that was never asked for)
  const at = await o.page.$eval(selector, async (e) => {
    const frames = (): Promise<void> => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r())));
    let what = '';
    for (let i = 0; i < 20; i++) {
      e.scrollIntoView({ block: 'center' });
      await frames();
      const r = e.getBoundingClientRect();
      const x = r.left + r.width / 2, y = r.top + r.height / 2;
      const hit = document.elementFromPoint(x, y);
      if (hit && (hit === e || e.contains(hit))) return { x, y, what: '' };
      what = `${Math.round(x)},${Math.round(y)} is ${hit ? `<${hit.tagName.toLowerCase()} class="${hit.getAttribute('class') ?? ''}">` : 'outside the page'}`;
    }
    return { x: NaN, y: NaN, what };
  });
  if (at.what) throw new Error(`${selector} cannot be tapped at its centre after 20 tries: ${at.what}`);
  return { x: at.x, y: at.y };
}

async function paramValue(o: OpenPage, name: string): Promise<number> {
  return o.page.$eval(`input[name="${name}"]:not([type=range])`, (e) => Number((e as HTMLInputElement).value)).catch(() => o.page.$eval(`input[name="${name}"]`, (e) => Number((e as HTMLInputElement).value)));
}

/** A one-finger drag in steps, as a person would. */
async function drag(o: OpenPage, from: { x: number; y: number }, dx: number, dy: number): Promise<void> {
  await o.page.touchscreen.touchStart(from.x, from.y);
  for (let i = 1; i <= 8; i++) await o.page.touchscreen.touchMove(from.x + (dx * i) / 8, from.y + (dy * i) / 8);
  // the finger rests on the new place before it lifts, as on a handle put down on purpose. Lifted
  // while still moving, the drag is a flick: Chromium starts a fling, and the next tap within a
  // few hundred ms only stops it and is no click (the PNG menu's tap after this drag then never
  // opened the menu once frames got faster: measured, a tap 1 s later or a second tap works)
  await new Promise((r) => setTimeout(r, 150));
  await o.page.touchscreen.touchMove(from.x + dx, from.y + dy);
  await o.page.touchscreen.touchEnd();
  await new Promise((r) => setTimeout(r, 50));
  await waitReady(o.page);
}

describe('a phone (390×844, touch) on #/lambert', () => {
  let o: OpenPage;
  beforeAll(async () => {
    o = await phone('#/lambert?theta=40');
  });
  afterAll(async () => {
    await o.close();
  });

  it('emulates a coarse pointer', async () => {
    expect(await o.page.evaluate(() => matchMedia('(pointer: coarse)').matches)).toBe(true);
  });

  it('a touch drag of the light handle changes θ, and the page does not scroll instead', async () => {
    expect(await paramValue(o, 'theta')).toBe(40);
    const at = await centreOf(o, '.diagram svg .handle circle');
    const scrollBefore = await o.page.evaluate(() => scrollY);
    // down and to the left along the beam's arc: θ goes towards 0 and past it
    await drag(o, at, -90, 10);
    const theta = await paramValue(o, 'theta');
    expect(theta).toBeLessThan(20);
    expect(await o.page.evaluate(() => scrollY)).toBe(scrollBefore);
    expect(await address(o.page)).toContain(`theta=${theta}`);
  });

  it('buttons, inputs, selects and the handle measure at least 44 px', async () => {
    const small = await o.page.evaluate(() => {
      const out: string[] = [];
      const targets = document.querySelectorAll('[data-panel] button, [data-panel] input, [data-panel] select, .toolbar-wrap button, .toolbar-wrap select, [data-panel] svg .handle > circle');
      for (const e of targets) {
        const r = e.getBoundingClientRect();
        if (r.width === 0 && r.height === 0) continue; // not rendered (a closed menu)
        if (r.width < 44 || r.height < 44) out.push(`${e.tagName.toLowerCase()}${e.getAttribute('name') ? `[name=${e.getAttribute('name')}]` : ''}${e.getAttribute('type') ? `[type=${e.getAttribute('type')}]` : ''} ${e.textContent?.trim().slice(0, 20) ?? ''}: ${r.width.toFixed(1)}×${r.height.toFixed(1)}`);
      }
      return { out, count: targets.length };
    });
    expect(small.count).toBeGreaterThan(5);
    expect(small.out).toEqual([]);
  });

  it('the PNG menu opens by touch, and its buttons measure at least 44 px', async () => {
    const at = await centreOf(o, '[data-action=png]');
    await o.page.touchscreen.tap(at.x, at.y);
    await o.page.waitForFunction(() => !(document.querySelector('.png-menu') as HTMLElement).hidden, { polling: 50 });
    const sizes = await o.page.$$eval('.png-menu button, .png-menu select', (es) => es.map((e) => Math.min(e.getBoundingClientRect().width, e.getBoundingClientRect().height)));
    expect(sizes.length).toBe(4);
    for (const s of sizes) expect(s).toBeGreaterThanOrEqual(44);
  });

  it('has no console errors', () => {
    expect(o.errors).toEqual([]);
  });
});

describe('a phone on #/reflect', () => {
  it('a touch drag of the L handle changes θ', async () => {
    const o = await phone('#/reflect?theta=30');
    const before = await paramValue(o, 'theta');
    const at = await centreOf(o, '.reflect-diagram .handle[aria-label^="Light direction L"] circle');
    await drag(o, at, 40, -80); // towards N (a smaller angle from it), mostly upwards: the page must not pan
    const after = await paramValue(o, 'theta');
    expect(after).toBeLessThan(before - 5);
    expect(o.errors).toEqual([]);
    await o.close();
  });
});
