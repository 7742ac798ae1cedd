import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { navigate, notices, openPage, readout, type OpenPage } from './harness.ts';

/** #/shader: the student's shade() checked against the formula (CONTRACT.md, "Questions and tasks"). */
const route = (task: string, code: string): string => `#/shader?task=${task}&code=${encodeURIComponent(code)}`;
const status = (p: OpenPage): Promise<string> => p.page.$eval('[data-task-status]', (e) => e.textContent ?? '');
const sentence = (p: OpenPage): Promise<string> => p.page.$eval('[data-task-sentence]', (e) => e.textContent ?? '');

const PHONG = 'float NoL = dot(n, l);\nvec3 r = reflect(-l, n);\nfloat s = NoL > 0.0 ? pow(max(dot(r, v), 0.0), u_shininess) : 0.0;\nreturn u_light * (u_kd * max(NoL, 0.0) + u_ks * s);';
const GOOCH = 'float kw = (1.0 + dot(n, l)) / 2.0;\nreturn kw * u_warmColour + (1.0 - kw) * u_coolColour;';
const BLINN = 'float NoL = dot(n, l);\nvec3 h = normalize(l + v);\nfloat s = NoL > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;\nreturn u_light * (u_kd * max(NoL, 0.0) + u_ks * s);';

/** The brightest channel of the difference view: |yours − the lab's| × 16, so 32 is 2 levels of 255. */
const diffMax = (p: OpenPage): Promise<number> =>
  p.page.evaluate(() => {
    const w = window as unknown as { __shadingLab: { readView(n: string): { base64: string } | null } };
    const b = atob(w.__shadingLab.readView('difference')!.base64);
    let m = 0;
    for (let i = 0; i < b.length; i += 4) m = Math.max(m, b.charCodeAt(i), b.charCodeAt(i + 1), b.charCodeAt(i + 2));
    return m;
  });

describe('#/shader', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage(route('phong', PHONG));
  });
  afterAll(async () => {
    await p.close();
  });

  it('passes a correct Phong solution: every interior pixel within 2/255', async () => {
    expect(await status(p)).toBe('pass');
    expect(await readout(p.page, 'maxerr')).toBeLessThanOrEqual(2);
  });

  it('passes correct solutions of every other task', async () => {
    for (const [task, code] of [
      ['lambert', 'return u_kd * u_light * max(dot(n, l), 0.0);'],
      ['blinn', BLINN],
      ['attenuation', 'float d = length(u_lightPos - posView);\nreturn u_kd * u_light * max(dot(n, l), 0.0) / (u_atten.x * d * d + u_atten.y * d + u_atten.z);'],
      ['spot', 'float c = dot(-l, u_spotDir);\nfloat k = c >= u_spotCosCutoff ? pow(max(c, 0.0), u_spotExponent) : 0.0;\nreturn k * u_kd * u_light * max(dot(n, l), 0.0);'],
      ['reflect', PHONG.replace('reflect(-l, n)', '2.0 * dot(n, l) * n - l')],
      ['gooch', GOOCH],
      ['gooch', 'return mix(u_coolColour, u_warmColour, 0.5 + 0.5 * dot(n, l));'],
    ]) {
      await navigate(p.page, route(task!, code!));
      expect(await status(p), `${task}: ${await sentence(p)}`).toBe('pass');
      // the lab's own sphere (its GLSL chunk) draws the same formula: the difference view is black to 2 levels
      expect(await diffMax(p), `${task}: the lab's sphere differs from a passing one`).toBeLessThanOrEqual(32);
    }
  });

  it('shows where a wrong solution differs: the difference view lights up there, and only there', async () => {
    // Lambert lowered by 0.25: on the lit side the two differ by up to 0.25, × 16 saturated; on the
    // unlit side both are 0 (the output clamps), and beside the sphere both show the background.
    // A difference view that is never uploaded or drawn reads black everywhere and fails this
    await navigate(p.page, route('lambert', 'return u_kd * u_light * dot(n, l) - 0.25 * u_light;'));
    expect(await status(p)).toBe('fail');
    const lit = await p.page.evaluate(() => {
      const w = window as unknown as { __shadingLab: { readView(n: string): { width: number; height: number; base64: string } | null } };
      const r = w.__shadingLab.readView('difference')!;
      const b = atob(r.base64);
      let bright = 0;
      for (let i = 0; i < b.length; i += 4) if (Math.max(b.charCodeAt(i), b.charCodeAt(i + 1), b.charCodeAt(i + 2)) >= 128) bright++;
      return { bright, total: r.width * r.height };
    });
    expect(lit.bright, 'bright difference pixels').toBeGreaterThan(lit.total * 0.2);
    expect(lit.bright, 'bright difference pixels').toBeLessThan(lit.total);
    await navigate(p.page, route('phong', PHONG));
    expect(await diffMax(p)).toBeLessThanOrEqual(32);
  });

  it('fails each usual mistake with a sentence that points at it', async () => {
    for (const [task, code, words] of [
      ['phong', PHONG.replace('u_shininess)', '0.5 * u_shininess)'), /exponent/],
      ['lambert', 'return u_kd * u_light * dot(n, l);', /max\(dot\(n, l\), 0\.0\)/],
      ['phong', PHONG.replace('NoL > 0.0 ?', 'true ?'), /n·l > 0/],
      ['blinn', BLINN.replace('normalize(l + v)', '(l + v) / 2.0'), /normalise/],
      ['blinn', BLINN.replace('vec3 h = normalize(l + v);', 'vec3 r = reflect(-l, n);').replace('dot(n, h)', 'dot(r, v)'), /r·v/],
      ['attenuation', 'return u_kd * u_light * max(dot(n, l), 0.0);', /distance/],
      ['reflect', PHONG.replace('reflect(-l, n)', 'dot(n, l) * n - l'), /missing the 2/],
      // cool-to-warm (slide 105): Lambert's clamp flattens the unlit side; no (1 + …)/2; the colours swapped
      ['gooch', GOOCH.replace('dot(n, l)', 'max(dot(n, l), 0.0)'), /unlit side is flat[\s\S]*clamped n·l/],
      ['gooch', GOOCH.replace('(1.0 + dot(n, l)) / 2.0', 'max(dot(n, l), 0.0)'), /flat cool/],
      ['gooch', GOOCH.replace('(1.0 + dot(n, l)) / 2.0', 'dot(n, l)'), /\(1 \+ n·l\)\/2/],
      ['gooch', 'float kw = (1.0 + dot(n, l)) / 2.0;\nreturn kw * u_coolColour + (1.0 - kw) * u_warmColour;', /swapped/],
    ] as const) {
      await navigate(p.page, route(task, code));
      expect(await status(p), task).toBe('fail');
      expect(await sentence(p), task).toMatch(words);
      expect(await readout(p.page, 'maxerr')).toBeGreaterThanOrEqual(0);
    }
  });

  it('reports a syntax error at the student’s own line, and keeps the last good picture', async () => {
    await navigate(p.page, route('lambert', 'return u_kd * u_light * max(dot(n, l), 0.0);'));
    expect(await status(p)).toBe('pass');
    await navigate(p.page, route('lambert', 'float a = 1.0;\nfloat b = undefinedThing;\nreturn vec3(a);'));
    expect(await status(p)).toBe('error');
    const ns = await notices(p.page);
    expect(ns.some((n) => /line 2\b/.test(n) && /column 11/.test(n)), ns.join(' | ')).toBe(true);
    // the last good picture: the centre of the sphere is still lit
    const lit = await p.page.evaluate(() => {
      const w = window as unknown as { __shadingLab: { readView(n: string): { width: number; height: number; base64: string } | null } };
      const r = w.__shadingLab.readView('student')!;
      const b = atob(r.base64);
      const i = ((r.height >> 1) * r.width + (r.width >> 1)) * 4;
      return b.charCodeAt(i) + b.charCodeAt(i + 1);
    });
    expect(lit).toBeGreaterThan(50);
  });

  it('refuses loops that might not end, before they run, and names the rule', async () => {
    for (const code of ['while (true) {}\nreturn vec3(0.0);', 'vec3 c = vec3(0.0);\nfor (int i = 0; i < 100000; i++) c += l;\nreturn c;', '#define X 1\nreturn vec3(0.0);']) {
      await navigate(p.page, route('lambert', code));
      expect(await status(p)).toBe('error');
      expect((await notices(p.page)).some((n) => /line \d/.test(n))).toBe(true);
    }
    await navigate(p.page, route('reflect', PHONG));
    expect(await sentence(p)).toMatch(/reflect/);
  });

  it('has no console errors', () => {
    expect(p.errors).toEqual([]);
  });
});
