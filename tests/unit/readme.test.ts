import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { COMMON_PARAMS, describeRange, type ParamSpec } from '../../src/params/schema.ts';
import { formatValue } from '../../src/params/url.ts';
import { PANEL_INFO } from './panels.ts';

const README = resolve(import.meta.dirname, '../../README.md');
const START = '<!-- params:start -->';
const END = '<!-- params:end -->';

function row(p: ParamSpec): string {
  const unit = 'unit' in p && p.unit ? p.unit : '';
  const esc = (s: string): string => s.replace(/\|/g, '\\|');
  return `| \`${p.name}\` | ${p.type}${'scale' in p && p.scale === 'log' ? ' (log slider)' : ''} | ${esc(describeRange(p))} | \`${esc(formatValue(p, p.default))}\` | ${esc(p.label)}${unit ? '' : ''} |`;
}

/** The README's parameter section, generated from the schemas. */
export function paramTable(): string {
  const out: string[] = [];
  for (const { meta, schema, summary } of PANEL_INFO) {
    out.push(`### \`#/${meta.id}\`: ${meta.title}`, '', summary, '', '| parameter | type | range | default | meaning |', '|---|---|---|---|---|');
    for (const p of schema) out.push(row(p));
    out.push('');
  }
  out.push('### Every panel', '', '| parameter | type | range | default | meaning |', '|---|---|---|---|---|');
  for (const p of COMMON_PARAMS) out.push(row(p));
  return out.join('\n');
}

describe('README', () => {
  it('lists every panel and parameter exactly as the schemas declare them', () => {
    const text = readFileSync(README, 'utf8');
    const a = text.indexOf(START), b = text.indexOf(END);
    expect(a, 'README lacks the params markers').toBeGreaterThan(0);
    expect(b).toBeGreaterThan(a);
    const want = `${START}\n${paramTable()}\n${END}`;
    if (process.env.UPDATE_README === '1') {
      writeFileSync(README, text.slice(0, a) + want + text.slice(b + END.length));
      return;
    }
    expect(text.slice(a, b + END.length), 'README parameter table is stale: run `npm run docs`').toBe(want);
  });

  it('gives the two commands and the test command that .ci/run runs', () => {
    const text = readFileSync(README, 'utf8');
    const ci = readFileSync(resolve(import.meta.dirname, '../../.ci/run'), 'utf8');
    expect(text).toContain('npm install && npm start');
    expect(text).toContain('    npm test\n');
    expect(ci.trim().split('\n').pop()).toBe('npm test');
  });
});
