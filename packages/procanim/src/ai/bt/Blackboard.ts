/**
 * Shared memory of a behaviour tree: values under typed keys, so `get(TARGET)` is a `Vec2Like` without casts.
 */

/** A typed key: the type parameter travels with the key, the name is what is stored. */
export interface BlackboardKey<T> {
  readonly name: string;
  /** Phantom field carrying `T`; never set. @internal */
  readonly __type?: T;
}

/**
 * Creates a typed blackboard key. Make keys once, at module scope.
 *
 * @example
 * const TARGET = blackboardKey<Vec2Like>('target');
 * blackboard.set(TARGET, { x: 3, y: 4 });
 * blackboard.get(TARGET)?.x; // 3
 */
export function blackboardKey<T>(name: string): BlackboardKey<T> {
  if (typeof name !== 'string' || name.length === 0)
    throw new TypeError(`blackboardKey: name must be a non-empty string, got ${String(name)}`);
  return { name };
}

/** Values shared by the nodes of one tree (and with the code around it). */
export class Blackboard {
  private readonly values = new Map<string, unknown>();

  get<T>(key: BlackboardKey<T>): T | undefined {
    return this.values.get(key.name) as T | undefined;
  }

  /** The value under `key`, or `fallback` when there is none. */
  getOr<T>(key: BlackboardKey<T>, fallback: T): T {
    const v = this.values.get(key.name);
    return v === undefined ? fallback : (v as T);
  }

  set<T>(key: BlackboardKey<T>, value: T): void {
    this.values.set(key.name, value);
  }

  has(key: BlackboardKey<unknown>): boolean {
    return this.values.has(key.name);
  }

  delete(key: BlackboardKey<unknown>): boolean {
    return this.values.delete(key.name);
  }

  clear(): void {
    this.values.clear();
  }

  /** The values as a plain object (structured-clone-safe when the values are). */
  toJSON(): Record<string, unknown> {
    return Object.fromEntries(this.values);
  }
}
