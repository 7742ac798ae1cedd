import type { PanelMeta, PanelModule } from '../shell/panel.ts';

/**
 * Every panel folder has meta.ts (tiny, eager: the home page lists it) and index.ts (lazy: its
 * own chunk, downloaded only when the panel opens).
 */
const metaModules = import.meta.glob('./*/meta.ts', { eager: true, import: 'meta' }) as Record<string, PanelMeta>;
const loaders = import.meta.glob('./*/index.ts', { import: 'default' }) as Record<string, () => Promise<PanelModule>>;

export const PANELS: readonly PanelMeta[] = Object.values(metaModules).sort((a, b) => a.order - b.order);

export function findPanel(id: string): PanelMeta | undefined {
  return PANELS.find((p) => p.id === id);
}

export function loadPanel(id: string): Promise<PanelModule> {
  const load = loaders[`./${id}/index.ts`];
  if (!load) return Promise.reject(new Error(`no panel ${id}`));
  return load();
}
