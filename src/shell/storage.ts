/**
 * localStorage that never throws. In an `<iframe sandbox="allow-scripts">` (an opaque origin),
 * with cookies blocked, or in some private modes, merely reading `window.localStorage` throws a
 * SecurityError, and setItem can throw when the quota is full. Every storage access of the lab
 * goes through here: on a refusal the value is kept in memory for this page's life, so the
 * feature still works until the page is closed.
 */
const memory = new Map<string, string>();

/** The browser's localStorage, or null where reading it throws. */
function local(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null;
  }
}

export const storage = {
  get(key: string): string | null {
    try {
      const s = local();
      if (s) return s.getItem(key);
    } catch {
      // refused: fall back to what this page kept
    }
    return memory.get(key) ?? null;
  },
  /** Returns false when the value is kept in memory only (storage refused or full). */
  set(key: string, value: string): boolean {
    memory.set(key, value);
    try {
      const s = local();
      if (!s) return false;
      s.setItem(key, value);
      return true;
    } catch {
      return false;
    }
  },
  remove(key: string): void {
    memory.delete(key);
    try {
      local()?.removeItem(key);
    } catch {
      // refused: the memory copy is gone, which is all we can do
    }
  },
};
