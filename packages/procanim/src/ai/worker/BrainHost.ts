/**
 * The worker side: a pure message handler (callable from tests without a worker) and {@link serveBrain},
 * which connects it to a port.
 */
import { type BrainFactory, type FromBrain, type MessagePortLike, messageData } from './protocol';

/** Handles one message; returns the reply to post, or null for none. */
export type BrainHandler<I> = (message: unknown) => FromBrain<I> | null;

function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

/**
 * A pure handler of page messages: `init` builds the brain (reply `ready`), each `snapshot` is answered with the
 * brain's `intent`, `dispose` drops it. Malformed messages and errors thrown by the brain become `error` replies,
 * so one bad snapshot never stops the worker.
 *
 * @example
 * const handle = createBrainHandler((config: Config) => new CreatureBrain(config));
 * handle({ kind: 'init', config }); // { kind: 'ready' }
 * handle({ kind: 'snapshot', seq: 1, snapshot }); // { kind: 'intent', seq: 1, intent }
 */
export function createBrainHandler<C, S, I>(create: BrainFactory<C, S, I>): BrainHandler<I> {
  let brain: ReturnType<BrainFactory<C, S, I>> | null = null;
  return (message) => {
    if (typeof message !== 'object' || message === null || !('kind' in message))
      return { kind: 'error', seq: -1, message: 'message must be an object with a "kind"' };
    const m = message as { kind: unknown; seq?: unknown; config?: unknown; snapshot?: unknown };
    switch (m.kind) {
      case 'init':
        try {
          brain?.dispose?.();
          brain = create(m.config as C);
          return { kind: 'ready' };
        } catch (e) {
          brain = null;
          return { kind: 'error', seq: -1, message: `init failed: ${errorText(e)}` };
        }
      case 'snapshot': {
        const seq = m.seq;
        if (typeof seq !== 'number' || !Number.isInteger(seq) || seq < 0)
          return {
            kind: 'error',
            seq: -1,
            message: `snapshot seq must be an integer ≥ 0, got ${String(seq)}`,
          };
        if (brain === null) return { kind: 'error', seq, message: 'snapshot before init' };
        try {
          return { kind: 'intent', seq, intent: brain.think(m.snapshot as S) };
        } catch (e) {
          return { kind: 'error', seq, message: errorText(e) };
        }
      }
      case 'dispose':
        brain?.dispose?.();
        brain = null;
        return null;
      default:
        return { kind: 'error', seq: -1, message: `unknown message kind ${JSON.stringify(m.kind)}` };
    }
  };
}

/**
 * Runs a brain behind a port: in a worker module, `serveBrain(self, createBrain)` (or `parentPort` under
 * Node). A reply that cannot be cloned is replaced by an `error` reply. Returns a function that detaches it.
 */
export function serveBrain<C, S, I>(port: MessagePortLike, create: BrainFactory<C, S, I>): () => void {
  const handle = createBrainHandler(create);
  const listener = (event: object) => {
    const reply = handle(messageData(event));
    if (reply === null) return;
    try {
      port.postMessage(reply);
    } catch (e) {
      const seq = reply.kind === 'ready' ? -1 : reply.seq;
      port.postMessage({ kind: 'error', seq, message: `reply could not be posted: ${errorText(e)}` });
    }
  };
  port.addEventListener('message', listener);
  return () => port.removeEventListener('message', listener);
}
