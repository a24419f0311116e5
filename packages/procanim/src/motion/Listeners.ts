/**
 * A tiny typed listener list. Events are plain objects owned by the emitter and reused for every emission, so
 * emitting allocates nothing: read the fields inside the listener and copy what you keep.
 */
export type Listener<E> = (event: E) => void;

/**
 * @example
 * director.onPlanted.add((e) => sounds.footstep(e.x, e.y, e.speed));
 */
export class Listeners<E> {
  private list: (Listener<E> | null)[] = [];
  private depth = 0;
  private holes = false;

  /** Adds a listener (once; adding it again does nothing) and returns it, for a later `remove`. */
  add(listener: Listener<E>): Listener<E> {
    if (typeof listener !== 'function')
      throw new Error(`Listeners.add: expected a function, got ${typeof listener}`);
    if (!this.list.includes(listener)) this.list.push(listener);
    return listener;
  }

  /** Removes a listener; safe inside an emission (it is not called again). */
  remove(listener: Listener<E>): void {
    const i = this.list.indexOf(listener);
    if (i < 0) return;
    if (this.depth > 0) {
      this.list[i] = null;
      this.holes = true;
    } else this.list.splice(i, 1);
  }

  /** Number of listeners. */
  get size(): number {
    let n = 0;
    for (const l of this.list) if (l) n++;
    return n;
  }

  /** Calls every listener, in the order added, with `event`. */
  emit(event: E): void {
    const list = this.list;
    if (list.length === 0) return;
    this.depth++;
    // Listeners added during the emission wait for the next one.
    const n = list.length;
    try {
      for (let i = 0; i < n; i++) list[i]?.(event);
    } finally {
      this.depth--;
      if (this.depth === 0 && this.holes) {
        this.list = list.filter((l) => l !== null);
        this.holes = false;
      }
    }
  }
}
