import type { HonestyNote } from '../model/honesty.ts';
import { h } from './dom.ts';

/**
 * Show the notes of src/model/honesty.ts next to their controls (the `.control[data-param]`
 * rows the host builds), replacing earlier ones for these parameters. A polite role="status":
 * nothing was replaced, the view is only limited.
 */
export function showHonestyNotes(root: HTMLElement, params: readonly string[], notes: ReadonlyArray<HonestyNote | null>): void {
  for (const param of params) {
    const row = root.querySelector<HTMLElement>(`.control[data-param="${param}"]`);
    if (!row) continue;
    const mine = notes.filter((n): n is HonestyNote => !!n && n.param === param);
    const old = [...row.querySelectorAll<HTMLElement>('.honesty-note')];
    if (old.length === mine.length && old.every((e, i) => e.textContent === mine[i]!.message)) continue;
    for (const e of old) e.remove();
    for (const n of mine) row.append(h('p', { class: 'honesty-note', role: 'status', 'data-honesty': n.kind, text: n.message }));
  }
}
