import { splitQuery } from '../params/url.ts';
import type { Step } from './lecture.ts';
import type { LectureState } from './lecture-states.ts';
import { storage } from './storage.ts';

/** The address of lecture mode (`#/lecture?s=…&step=…&theme=…`), the built-in sequence and the lecturer's own. */

export interface LectureRoute {
  /** the custom sequence of the link; empty: the lecture's own sequence */
  steps: Step[];
  /** 0-based index (the address says step=1 for the first) */
  step: number;
  theme: string;
}

/** The built-in sequence, slide order, only panels this build has. */
export function builtInSteps(states: readonly LectureState[], hasPanel: (id: string) => boolean): Step[] {
  return states
    .map((s, i) => ({ s, i }))
    .sort((a, b) => a.s.slide - b.s.slide || a.i - b.i)
    .filter(({ s }) => hasPanel(s.panel))
    .map(({ s }) => ({ name: s.name, panel: s.panel, query: s.query }));
}

/** One step as the value of an `s=` parameter (before URI encoding): `panel?query#name`. */
export function formatStep(s: Step): string {
  return `${s.panel}?${s.query}#${s.name}`;
}

export function parseStep(text: string): Step | null {
  const q = text.indexOf('?');
  const hash = text.indexOf('#', q < 0 ? 0 : q);
  const panel = text.slice(0, q < 0 ? (hash < 0 ? text.length : hash) : q).trim();
  if (!/^[a-z][a-z0-9_-]*$/.test(panel)) return null;
  const query = q < 0 ? '' : text.slice(q + 1, hash < 0 ? text.length : hash);
  const name = hash < 0 ? panel : text.slice(hash + 1).trim() || panel;
  return { panel, query, name };
}

/** Parse the query of `#/lecture?…`. Problems are returned as messages for the notice area. */
export function parseLectureQuery(query: string): LectureRoute & { problems: string[] } {
  const steps: Step[] = [];
  const problems: string[] = [];
  let stepText: string | undefined;
  let theme = 'default';
  for (const [k, v] of splitQuery(query)) {
    if (k === 's' && v !== undefined) {
      const s = parseStep(v);
      if (s) steps.push(s);
      else problems.push(`Lecture step “${v.slice(0, 40)}” is not of the form panel?parameters#name; it was left out.`);
    } else if (k === 'step' && v !== undefined) stepText = v;
    else if (k === 'theme' && (v === 'default' || v === 'projector')) theme = v;
    else problems.push(`Unknown lecture parameter “${k.slice(0, 40)}=${(v ?? '').slice(0, 40)}”; it was ignored.`);
  }
  let step = 0;
  if (stepText !== undefined) {
    const n = Number(stepText);
    if (Number.isInteger(n) && n >= 1) step = n - 1;
    else problems.push(`step = “${stepText.slice(0, 40)}” is not a step number (1, 2, …); using 1 instead.`);
  }
  return { steps, step, theme, problems };
}

/** The query of `#/lecture?…`; the built-in sequence writes no `s=`. */
export function formatLectureQuery(r: { steps: readonly Step[]; step: number; theme: string; custom: boolean }): string {
  const parts: string[] = [];
  if (r.custom) for (const s of r.steps) parts.push(`s=${encodeURIComponent(formatStep(s))}`);
  parts.push(`step=${r.step + 1}`);
  if (r.theme !== 'default') parts.push(`theme=${r.theme}`);
  return parts.join('&');
}

const STORE = 'shading-lab:my-lecture';

/** The lecturer's own sequence, kept in this browser (localStorage, or memory where refused); never throws. */
export const myLecture = {
  load(): Step[] {
    try {
      const raw = storage.get(STORE);
      const v: unknown = raw ? JSON.parse(raw) : [];
      if (!Array.isArray(v)) return [];
      return v.filter((s): s is Step => !!s && typeof s.name === 'string' && typeof s.panel === 'string' && typeof s.query === 'string');
    } catch {
      return [];
    }
  },
  save(steps: readonly Step[]): boolean {
    return storage.set(STORE, JSON.stringify(steps));
  },
  add(step: Step): Step[] {
    const steps = [...myLecture.load(), step];
    myLecture.save(steps);
    return steps;
  },
};
