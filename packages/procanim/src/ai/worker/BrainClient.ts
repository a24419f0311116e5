/**
 * The page side of an AI worker: posts snapshots without waiting, and keeps the latest intent for the game to
 * steer by.
 */
import { type FromBrain, type MessagePortLike, messageData, type ToBrain } from './protocol';

/**
 * @example
 * const client = new BrainClient<Config, Snapshot, Intent>(new Worker(new URL('./ai.worker.ts', import.meta.url), { type: 'module' }));
 * client.init(config);
 * // a few times a second:
 * if (client.pending < 2) client.send(snapshot);
 * steer(client.latest); // null until the first answer
 */
export class BrainClient<C, S, I> {
  /** The newest intent received, or null. */
  latest: I | null = null;
  /** The snapshot `seq` that {@link latest} answers (-1 before the first). */
  latestSeq = -1;
  /** Whether the worker has answered `init`. */
  ready = false;
  /** The last error the worker reported, or null. */
  lastError: string | null = null;
  /** Called for every intent as it arrives. */
  onIntent: ((intent: I, seq: number) => void) | null = null;
  private readonly port: MessagePortLike;
  private seq = 0;
  private answered = -1;
  private readonly listener = (event: object) => this.receive(messageData(event) as FromBrain<I>);

  constructor(port: MessagePortLike) {
    this.port = port;
    port.addEventListener('message', this.listener);
  }

  /** Snapshots sent and not answered yet (to throttle a slow worker). */
  get pending(): number {
    return this.seq - 1 - this.answered;
  }

  init(config: C): void {
    this.ready = false;
    this.post({ kind: 'init', config });
  }

  /** Posts a snapshot; returns its sequence number. Never waits. */
  send(snapshot: S): number {
    const seq = this.seq++;
    this.post({ kind: 'snapshot', seq, snapshot });
    return seq;
  }

  /** Tells the worker to drop its brain and stops listening. */
  dispose(): void {
    this.post({ kind: 'dispose' });
    this.port.removeEventListener('message', this.listener);
  }

  private post(message: ToBrain<C, S>): void {
    this.port.postMessage(message);
  }

  private receive(message: FromBrain<I>): void {
    if (typeof message !== 'object' || message === null) return;
    if (message.kind === 'ready') {
      this.ready = true;
      return;
    }
    if (message.seq > this.answered) this.answered = message.seq;
    if (message.kind === 'error') {
      this.lastError = message.message;
      return;
    }
    // Replies arrive in order, but an intent older than the one held is never adopted.
    if (message.seq < this.latestSeq) return;
    this.latest = message.intent;
    this.latestSeq = message.seq;
    this.onIntent?.(message.intent, message.seq);
  }
}
