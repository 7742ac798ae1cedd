import type { Schema } from '../../src/params/schema.ts';
import type { PanelMeta } from '../../src/shell/panel.ts';

/** Every panel's meta and schema, found the way the shell finds them (one folder per panel). */
const metas = import.meta.glob('../../src/panels/*/meta.ts', { eager: true, import: 'meta' }) as Record<string, PanelMeta>;
const schemas = import.meta.glob('../../src/panels/*/schema.ts', { eager: true, import: 'schema' }) as Record<string, Schema>;
const summaries = import.meta.glob('../../src/panels/*/summary.ts', { eager: true, import: 'summary' }) as Record<string, string>;

export interface PanelInfo {
  meta: PanelMeta;
  schema: Schema;
  /** its one line (summary.ts) */
  summary: string;
}

export const PANEL_INFO: PanelInfo[] = Object.entries(metas)
  .map(([path, meta]) => ({ meta, schema: schemas[path.replace('meta.ts', 'schema.ts')] ?? [], summary: summaries[path.replace('meta.ts', 'summary.ts')] ?? '' }))
  .sort((a, b) => a.meta.order - b.meta.order);
