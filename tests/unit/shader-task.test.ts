import { describe, expect, it } from 'vitest';
import { coerce } from '../../src/params/url.ts';
import { refuse, studentPlace, wrapBody, MAX_LOOP } from '../../src/panels/shader/guard.ts';
import { probeValues } from '../../src/panels/shader/check.ts';
import { TASKS } from '../../src/panels/shader/tasks.ts';

describe('shader task: code the lab refuses before the GPU runs it', () => {
  it('lets plain bodies and small constant loops through', () => {
    expect(refuse('return u_kd * max(dot(n, l), 0.0);')).toBeNull();
    expect(refuse(`vec3 c = vec3(0.0);\nfor (int i = 0; i < ${MAX_LOOP}; i++) { c += l; }\nreturn c;`)).toBeNull();
    expect(refuse('// while (true) in a comment is fine\nreturn n; /* do { } */')).toBeNull();
  });
  it('refuses while, do, unbounded for, a changed counter, preprocessor lines and an early }, at the right line and column', () => {
    expect(refuse('float a = 1.0;\n  while (a > 0.0) {}\nreturn n;')).toMatchObject({ line: 2, column: 3 });
    expect(refuse('do { } while (false);\nreturn n;')?.message).toMatch(/loops are not allowed/);
    expect(refuse('for (int i = 0; i < 1000; i++) {}\nreturn n;')?.message).toMatch(/for loop/);
    expect(refuse('for (float x = 0.0; x < 1.0; x += 0.1) {}\nreturn n;')).not.toBeNull();
    expect(refuse('for (int i = 0; i < 8; i++) { i--; }\nreturn n;')?.message).toMatch(/changed inside/);
    expect(refuse('#define LOOP for(;;)\nreturn n;')).toMatchObject({ line: 1, column: 1 });
    expect(refuse('return n; }\nvec3 other() { return vec3(0.0);')?.message).toMatch(/closes shade/);
    expect(refuse('x'.repeat(5000))?.message).toMatch(/at most/);
  });
  it('refuses a task’s banned built-in (reflect in the reflect task)', () => {
    expect(refuse('vec3 r = reflect(-l, n);\nreturn r;', TASKS.reflect.banned)).toMatchObject({ line: 1, column: 10 });
    expect(refuse('vec3 reflected = 2.0 * dot(n, l) * n - l;\nreturn reflected;', TASKS.reflect.banned)).toBeNull();
  });
});

describe('shader task: compiler errors at the student’s own line', () => {
  it('maps the wrapped chunk’s line back and finds the quoted token’s column', () => {
    const code = 'float a = 1.0;\nfloat b = undefinedThing;\nreturn vec3(a);';
    expect(wrapBody(code).split('\n')[2]).toBe('float b = undefinedThing;'); // chunk line 3 = student line 2
    expect(studentPlace(code, 3, "'undefinedThing' : undeclared identifier")).toEqual({ line: 2, column: 11 });
    // an error on the wrapper's closing } (a missing ;) belongs to the last line
    expect(studentPlace(code, 5, "'}' : syntax error").line).toBe(3);
    expect(studentPlace(code, 0, 'no quote').line).toBe(1);
  });
});

describe('shader task: the model the check uses', () => {
  it('every probe of every task has finite values, and the clamp probe is negative only without the clamp', () => {
    for (const t of Object.values(TASKS)) for (const v of probeValues(t)) for (const x of v) expect(Number.isFinite(x) && x >= 0).toBe(true);
    const behind = probeValues(TASKS.lambert, { noClamp: true })[2]!;
    expect(behind[0]).toBeLessThan(0);
  });
});

describe('text parameters (code=)', () => {
  const p = { name: 'code', label: 'Code', type: 'text', default: '', maxLength: 10 } as const;
  it('keep any text, cap its length with a notice, never throw', () => {
    expect(coerce(p, 'a&b=%zz').value).toBe('a&b=%zz');
    const r = coerce(p, 'x'.repeat(50));
    expect(r.value).toBe('x'.repeat(10));
    expect(r.notice?.message).toMatch(/more than 10/);
  });
});
