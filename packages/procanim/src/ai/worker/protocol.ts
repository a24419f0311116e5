/**
 * The messages between a page and an AI worker, shared by both sides: the page sends `init` once and then
 * `snapshot`s of the world; the worker answers each snapshot with an `intent` (what the agent wants to do).
 * Every message is plain data that survives `structuredClone` / `postMessage` unchanged.
 */

/** Values that cross `postMessage` unchanged: JSON-like data and typed arrays (no functions, no class instances). */
export type CloneSafe =
  | null
  | undefined
  | boolean
  | number
  | string
  | ArrayBuffer
  | ArrayBufferView
  | readonly CloneSafe[]
  | { readonly [key: string]: CloneSafe };

/** Page → worker. */
export type ToBrain<C, S> =
  { kind: 'init'; config: C } | { kind: 'snapshot'; seq: number; snapshot: S } | { kind: 'dispose' };

/** Worker → page. `seq` echoes the snapshot it answers; errors not tied to a snapshot carry `seq: -1`. */
export type FromBrain<I> =
  | { kind: 'ready' }
  | { kind: 'intent'; seq: number; intent: I }
  | { kind: 'error'; seq: number; message: string };

/** The AI that runs in the worker: turns each snapshot into an intent. */
export interface Brain<S, I> {
  think(snapshot: S): I;
  /** Called on `dispose`. */
  dispose?(): void;
}

/** Makes a brain from the `init` config (for example a grid as `GridData` and a tree definition). */
export type BrainFactory<C, S, I> = (config: C) => Brain<S, I>;

/**
 * The part of `MessagePort` both sides need. A Web Worker's global scope, a `Worker` object in the page, a
 * `MessagePort`, and Node's `worker_threads` `parentPort` all fit as they are.
 */
export interface MessagePortLike {
  postMessage(message: unknown): void;
  addEventListener(type: 'message', listener: MessageListener): void;
  removeEventListener(type: 'message', listener: MessageListener): void;
}

/**
 * A `message` listener. Its event is typed `object` so that ports whose listeners take a DOM `MessageEvent` or
 * a plain `Event` (Node's `worker_threads`) all fit; listeners read `event.data` from it.
 */
export type MessageListener = (event: object) => void;

/** The payload of a message event. @internal */
export function messageData(event: object): unknown {
  return (event as { data?: unknown }).data;
}

/**
 * The path of the first value in `value` that would not survive a structured clone as it is (a function, a
 * symbol, a class instance other than a typed array), or `null` when all of it is {@link CloneSafe}.
 *
 * @example
 * findUncloneable({ path: new Float64Array(4), onDone() {} }); // 'value.onDone'
 */
export function findUncloneable(value: unknown, path = 'value', depth = 0): string | null {
  if (value === null || value === undefined) return null;
  const t = typeof value;
  if (t === 'boolean' || t === 'number' || t === 'string') return null;
  if (t !== 'object' || depth > 64) return path;
  if (ArrayBuffer.isView(value) || value instanceof ArrayBuffer) return null;
  if (Array.isArray(value)) {
    for (let i = 0; i < value.length; i++) {
      const bad = findUncloneable(value[i], `${path}[${i}]`, depth + 1);
      if (bad !== null) return bad;
    }
    return null;
  }
  const proto = Object.getPrototypeOf(value);
  if (proto !== Object.prototype && proto !== null) return path;
  for (const key of Object.keys(value)) {
    const bad = findUncloneable((value as Record<string, unknown>)[key], `${path}.${key}`, depth + 1);
    if (bad !== null) return bad;
  }
  return null;
}
