import { describe, expect, it } from 'vitest';
import { COMMON_PARAMS } from '../../src/params/schema.ts';
import { parseQuery } from '../../src/params/url.ts';
import { LECTURE_STATES } from '../../src/shell/lecture-states.ts';
import { stepOfKey } from '../../src/shell/lecture.ts';
import { builtInSteps, formatLectureQuery, formatStep, parseLectureQuery, parseStep } from '../../src/shell/lecture-query.ts';
import { embedSnippets, escapeAttr, folderOf, withoutEmbed } from '../../src/shell/snippet.ts';
import { withCommon } from '../../src/params/schema.ts';
import { PANEL_INFO } from './panels.ts';

describe('lecture states', () => {
  it('name panels that exist and parse without a single notice', () => {
    for (const s of LECTURE_STATES) {
      const info = PANEL_INFO.find((p) => p.meta.id === s.panel);
      if (!info) continue; // a later panel's state, left out until its folder lands
      const r = parseQuery(s.query, withCommon(info.schema));
      expect(r.notices.map((n) => n.message), `${s.name}`).toEqual([]);
    }
  });

  it('come out in slide order, keeping the written order within a slide, and only for present panels', () => {
    const steps = builtInSteps(
      [
        { slide: 60, name: 'b', panel: 'x', query: '' },
        { slide: 55, name: 'a1', panel: 'x', query: '' },
        { slide: 70, name: 'gone', panel: 'nosuch', query: '' },
        { slide: 55, name: 'a2', panel: 'x', query: '' },
      ],
      (id) => id === 'x',
    );
    expect(steps.map((s) => s.name)).toEqual(['a1', 'a2', 'b']);
  });
});

describe('lecture links', () => {
  it('round-trip a custom sequence through one address, names with & # ? and = included', () => {
    const steps = [
      { name: 'Lambert: 60° gives 50 %', panel: 'lambert', query: 'theta=60&kd=1' },
      { name: 'a & b # c ? d = e', panel: 'lambert', query: 'light=%23ff0000' },
      { name: 'defaults', panel: 'lambert', query: '' },
    ];
    const q = formatLectureQuery({ steps, step: 1, theme: 'projector', custom: true });
    expect(q).not.toMatch(/[ #]/);
    const r = parseLectureQuery(q);
    expect(r.problems).toEqual([]);
    expect(r.steps).toEqual(steps);
    expect(r.step).toBe(1);
    expect(r.theme).toBe('projector');
  });

  it('write no steps for the built-in sequence', () => {
    expect(formatLectureQuery({ steps: [{ name: 'x', panel: 'lambert', query: '' }], step: 0, theme: 'default', custom: false })).toBe('step=1');
  });

  it('report bad parts instead of throwing', () => {
    const r = parseLectureQuery('step=zero&s=%3F%3F&what=1&s');
    expect(r.step).toBe(0);
    expect(r.steps).toEqual([]);
    expect(r.problems.length).toBe(4);
    expect(r.problems[0]).toContain('??');
    expect(parseStep('Lambert?theta=1')).toBeNull(); // panel ids are lower case
    expect(parseStep('lambert')).toEqual({ panel: 'lambert', query: '', name: 'lambert' });
    expect(parseStep(formatStep({ panel: 'lambert', query: 'theta=5', name: 'five' }))).toEqual({ panel: 'lambert', query: 'theta=5', name: 'five' });
  });
});

describe('lecture keys', () => {
  const k = (key: string, extra: Partial<KeyboardEvent> = {}) => ({ key, altKey: false, ctrlKey: false, metaKey: false, shiftKey: false, ...extra });
  it('step forward and back with what clickers and keyboards send', () => {
    expect(['ArrowRight', 'ArrowDown', 'PageDown', ' '].map((x) => stepOfKey(k(x)))).toEqual([1, 1, 1, 1]);
    expect(['ArrowLeft', 'ArrowUp', 'PageUp'].map((x) => stepOfKey(k(x)))).toEqual([-1, -1, -1]);
    expect(stepOfKey(k(' ', { shiftKey: true }))).toBe(-1);
    expect(stepOfKey(k('ArrowRight', { altKey: true }))).toBe(0); // browser history
    expect(stepOfKey(k('a'))).toBe(0);
  });
});

describe('embed snippets', () => {
  it('give the element and the iframe of the current state, escaped for HTML', () => {
    const s = embedSnippets('https://course.example/lab/', 'lambert', 'theta=60&kd=0.5&embed=1', 'Lambert "cos" <law>');
    expect(s.element).toBe('<script type="module" src="https://course.example/lab/shading-lab.js"></script>\n<shading-lab panel="lambert" params="theta=60&amp;kd=0.5"></shading-lab>');
    expect(s.iframe).toContain('src="https://course.example/lab/index.html#/lambert?theta=60&amp;kd=0.5&amp;embed=1"');
    expect(s.iframe).toContain('title="Lambert &quot;cos&quot; &lt;law&gt; · Shading Lab"');
    expect(s.iframe).toContain('allowfullscreen');
    expect(embedSnippets('./', 'lambert', '', 'L').element).toContain('<shading-lab panel="lambert"></shading-lab>');
  });
  it('helpers', () => {
    expect(withoutEmbed('embed=1&theta=3&embedded=2')).toBe('theta=3&embedded=2');
    expect(escapeAttr('a&"<>')).toBe('a&amp;&quot;&lt;&gt;');
    expect(folderOf('http://h/a/b/index.html?x=1#/lambert?theta=1')).toBe('http://h/a/b/');
    expect(folderOf('file:///tmp/dist-single/shading-lab.html#/lambert')).toBe('file:///tmp/dist-single/');
  });
});

describe('common parameters', () => {
  it('include the projector theme', () => {
    const theme = COMMON_PARAMS.find((p) => p.name === 'theme');
    expect(theme && theme.type === 'enum' && theme.options).toEqual(['default', 'projector']);
  });
});
