import { SHELL_PARAMS, withCommon, type PanelValues, type ParamValue, type ParamValues, type Schema } from '../params/schema.ts';
import { parseQuery, type Notice } from '../params/url.ts';
import type { PanelModule } from './panel.ts';

/**
 * The shell holds any panel (the registry loads them by id): PanelValues<Schema> is every
 * panel's values, the common ones typed. Each panel's own code sees its own (PanelModule<S>).
 */
type Values = PanelValues<Schema>;

/** What one way in did to the values. */
export interface Incoming {
  /** the parameters whose values changed, the ones reconcile fixed among them */
  changed: Set<string>;
  /** reconcile changed a value: the address must be written again */
  fixed: boolean;
  /** what the address could not use as given (shown through notify already) */
  notices?: Notice[];
}

/**
 * Where notices go (PanelHost.notify): what an address could not use, and what reconcile
 * replaced, keyed `fix:<param>` (one standing notice per parameter: a slider dragged through
 * bad values leaves one, not one per step).
 */
export type NoticeSink = (message: string, key?: string) => void;

export interface PanelState {
  readonly schema: Schema;
  values(): Values;
  /** what the address the panel opened with did (every parameter was new) */
  readonly opened: Incoming;
  /** a later address: the hash, an embed element's attributes, a lecture step */
  read(query: string): Incoming;
  /** a change: a control, the panel's own set, the shell's theme switch or a lecture glide */
  change(changes: { readonly [name: string]: ParamValue | undefined }): Incoming;
}

/**
 * A panel's values and every way they come in: the address it opens with (`query`), a later
 * address, a change. Each way ends in the panel's reconcile step, so its update, its controls
 * and the address only ever see values that fit together. No DOM: the host shows notices and draws.
 */
export function panelState(mod: Pick<PanelModule, 'schema' | 'reconcile'>, query: string, notify: NoticeSink): PanelState {
  const schema = withCommon(mod.schema);
  const names = schema.map((p) => p.name);
  let values: Values; // the first address's, below
  /** keep `next`, reconciled; `changed`: the names that just came in */
  const take = (next: Values, changed: Set<string>, notices?: Notice[]): Incoming => {
    const r = mod.reconcile?.(next, changed) ?? { fixes: {}, notices: [] };
    const fixed = Object.keys(r.fixes);
    for (const k of fixed) changed.add(k);
    for (const n of r.notices) notify(n.message, `fix:${n.param}`);
    // a new object only for a new state: a panel may tell states apart by identity (mach's model load)
    if (changed.size) values = Object.assign({}, next, r.fixes);
    return { changed, fixed: fixed.length > 0, notices };
  };
  const read = (q: string, first?: boolean): Incoming => {
    const { values: next, notices } = parseQuery(q, schema);
    notices.push(...checkControlNames(next, names));
    for (const n of notices) notify(n.message);
    // what differs from the values now is new (reconcile's fixes join it); at first, everything
    return take(next, new Set(first ? names : names.filter((n) => JSON.stringify(next[n]) !== JSON.stringify(values[n]))), notices);
  };
  return {
    schema,
    values: () => values,
    opened: read(query, true),
    read,
    change(changes) {
      const next: ParamValues = { ...values };
      const changed = new Set<string>();
      for (const [k, v] of Object.entries(changes)) {
        if (!names.includes(k) || v === undefined) continue;
        next[k] = v;
        changed.add(k);
      }
      // Sound: next is the typed values with some entries replaced, each name checked above and
      // each value of its parameter's type: the panel's set is typed (Partial of its values), a
      // control makes its value as coerce does (a clamped number, an option, a colour, p.size
      // numbers), and the shell's own are the theme switch's two options and a lecture glide's
      // numbers between two parsed states of this schema.
      return take(next as Values, changed);
    },
  };
}

/**
 * `controls=a,b` may name only the panel's own controls: unknown names are dropped (in place)
 * with a notice that says which, and what is shown instead.
 */
function checkControlNames(values: Values, names: readonly string[]): Notice[] {
  const given = values.controls;
  const list = given ? given.split(',') : [];
  const own = (n: string): boolean => names.includes(n) && !SHELL_PARAMS.has(n);
  const bad = list.filter((n) => !own(n));
  if (!bad.length) return [];
  const kept = list.filter(own).join(',');
  (values as { controls: string }).controls = kept; // the parser's own copy: no one holds it yet
  const used = kept || 'every control';
  return [{ param: 'controls', given, used, message: `controls names ${bad.map((b) => `“${b.slice(0, 40)}”`).join(', ')}, which ${bad.length === 1 ? 'is not a control' : 'are not controls'} of this panel; showing ${used} instead.` }];
}
