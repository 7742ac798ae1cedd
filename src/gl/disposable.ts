export interface Disposable {
  dispose(): void;
}

/**
 * Owns what a scene creates and disposes it in reverse order of creation.
 * dispose() is idempotent.
 */
export class Scope implements Disposable {
  private items: Disposable[] = [];

  add<T extends Disposable>(d: T): T {
    this.items.push(d);
    return d;
  }

  dispose(): void {
    const items = this.items;
    this.items = [];
    for (let i = items.length - 1; i >= 0; i--) items[i]!.dispose();
  }
}
