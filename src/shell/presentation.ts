/**
 * The presentation a lecturer chose (theme and layout): it stays through navigation and
 * lecture steps, is written into every address the shell makes, and is remembered on this
 * browser. Storage may be refused (a sandboxed course-page frame): the lab then remembers it
 * for this page only. `prefers-contrast: more` starts in the projector theme.
 */
import { splitQuery } from '../params/url.ts';
import { storage } from './storage.ts';

export interface Presentation {
  theme: 'default' | 'projector';
  /** null: the page chooses (stage in lecture mode, with the projector theme, in full screen) */
  layout: 'document' | 'stage' | 'compact' | null;
}

const KEY = 'shading-lab:presentation';
const THEMES = ['default', 'projector'] as const;
const LAYOUTS = ['document', 'stage', 'compact'] as const;

let memory: Presentation | null = null;

function initial(): Presentation {
  let theme: Presentation['theme'] = 'default';
  try {
    if (matchMedia('(prefers-contrast: more)').matches) theme = 'projector';
  } catch {
    /* no matchMedia: the default theme */
  }
  return { theme, layout: null };
}

/** The remembered presentation (from this browser's storage, else the initial one). */
export function loadPresentation(): Presentation {
  if (memory) return memory;
  let stored: unknown = null;
  try {
    stored = JSON.parse(storage.get(KEY) ?? 'null');
  } catch {
    stored = null; // unreadable: start afresh
  }
  const p = initial();
  if (stored && typeof stored === 'object') {
    const s = stored as Record<string, unknown>;
    if (THEMES.includes(s.theme as never)) p.theme = s.theme as Presentation['theme'];
    if (LAYOUTS.includes(s.layout as never)) p.layout = s.layout as Presentation['layout'];
  }
  memory = p;
  return p;
}

export function savePresentation(p: Presentation): void {
  memory = { ...p };
  storage.set(KEY, JSON.stringify(memory)); // refused (a sandboxed frame): kept for this page only
}

/** Take the theme and layout a query names (the address is the state) into the remembered one. */
export function notePresentation(query: string): Presentation {
  const p = { ...loadPresentation() };
  let changed = false;
  for (const [k, v] of splitQuery(query)) {
    if (k === 'theme' && THEMES.includes(v as never) && p.theme !== v) {
      p.theme = v as Presentation['theme'];
      changed = true;
    }
    if (k === 'layout' && LAYOUTS.includes(v as never) && p.layout !== v) {
      p.layout = v as Presentation['layout'];
      changed = true;
    }
  }
  if (changed) savePresentation(p);
  return p;
}

/** The query with the remembered theme and layout added where it names none. */
export function withPresentation(query: string, p: Presentation = loadPresentation()): string {
  const keys = new Set(splitQuery(query).map(([k]) => k));
  const add: string[] = [];
  if (!keys.has('theme') && p.theme !== 'default') add.push(`theme=${p.theme}`);
  if (!keys.has('layout') && p.layout) add.push(`layout=${p.layout}`);
  if (!add.length) return query;
  return [query, ...add].filter((s) => s !== '').join('&');
}

/** The presentation as a query of its own (for the home page's links). */
export function presentationQuery(p: Presentation = loadPresentation()): string {
  return withPresentation('', p);
}
