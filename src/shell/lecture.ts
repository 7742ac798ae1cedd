import type { LectureState } from './lecture-states.ts';

/**
 * What every page needs of lecture mode: a step's shape, the stepping keys, the lecturer's own
 * sequence. The address format and the built-in sequence (lecture-query.ts) load with lecture
 * mode or the home page.
 */

/** A state of a sequence: what lecture mode needs (the slide only orders the built-in list). */
export type Step = Pick<LectureState, 'name' | 'panel' | 'query'>;

/** Keys a presentation clicker or a keyboard sends to step: +1, −1, or 0 (not a step key). */
export function stepOfKey(e: Pick<KeyboardEvent, 'key' | 'altKey' | 'ctrlKey' | 'metaKey' | 'shiftKey'>): number {
  if (e.altKey || e.ctrlKey || e.metaKey) return 0;
  switch (e.key) {
    case 'ArrowRight':
    case 'ArrowDown':
    case 'PageDown':
      return 1;
    case ' ':
      return e.shiftKey ? -1 : 1;
    case 'ArrowLeft':
    case 'ArrowUp':
    case 'PageUp':
      return -1;
    default:
      return 0;
  }
}

/** Where a key belongs to the focused control rather than to the page (a slider, a text box). */
export function keyBelongsToControl(target: EventTarget | null, key: string): boolean {
  if (!(target instanceof Element)) return false;
  if (target.closest('input, select, textarea, [contenteditable=""], [contenteditable="true"], [role="slider"], [role="spinbutton"], [role="listbox"]')) return true;
  // a focused button takes Space and Enter itself
  if (target.closest('button, a[href], summary') && (key === ' ' || key === 'Enter')) return true;
  return false;
}

const STORE = 'shading-lab:my-lecture';

/** The lecturer's own sequence, kept in this browser (localStorage); never throws. */
export const myLecture = {
  load(): Step[] {
    try {
      const raw = localStorage.getItem(STORE);
      const v: unknown = raw ? JSON.parse(raw) : [];
      if (!Array.isArray(v)) return [];
      return v.filter((s): s is Step => !!s && typeof s.name === 'string' && typeof s.panel === 'string' && typeof s.query === 'string');
    } catch {
      return [];
    }
  },
  save(steps: readonly Step[]): boolean {
    try {
      localStorage.setItem(STORE, JSON.stringify(steps));
      return true;
    } catch {
      return false;
    }
  },
  add(step: Step): Step[] {
    const steps = [...myLecture.load(), step];
    myLecture.save(steps);
    return steps;
  },
};
