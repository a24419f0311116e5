import { Worker } from 'node:worker_threads';
import { afterEach, describe, expect, it } from 'vitest';
import { BrainClient } from '../worker/BrainClient';
import { createBrainHandler } from '../worker/BrainHost';
import { findUncloneable, type MessagePortLike } from '../worker/protocol';
import {
  type ChaserConfig,
  type ChaserIntent,
  type ChaserSnapshot,
  chaserGrid,
  createChaser,
} from './chaserBrain';

const config: ChaserConfig = { grid: chaserGrid.toJSON(), viewDistance: 20 };
const seen: ChaserSnapshot = { self: { x: 0.5, y: 0.5 }, facing: { x: 1, y: 0 }, player: { x: 9.5, y: 0.5 } };
const hidden: ChaserSnapshot = {
  self: { x: 2.5, y: 2.5 },
  facing: { x: 1, y: 0 },
  player: { x: 6.5, y: 2.5 },
};

describe('brain handler (no worker)', () => {
  it('answers init with ready and each snapshot with an intent carrying its seq', () => {
    const handle = createBrainHandler(createChaser);
    expect(handle({ kind: 'snapshot', seq: 0, snapshot: seen })).toEqual({
      kind: 'error',
      seq: 0,
      message: 'snapshot before init',
    });
    expect(handle(structuredClone({ kind: 'init', config }))).toEqual({ kind: 'ready' });
    const reply = handle({ kind: 'snapshot', seq: 1, snapshot: seen });
    expect(reply?.kind).toBe('intent');
    if (reply?.kind !== 'intent') return;
    expect(reply.seq).toBe(1);
    expect(reply.intent.mode).toBe('chase');
    expect(Array.from(reply.intent.path.slice(-2))).toEqual([9.5, 0.5]);
    expect(findUncloneable(reply)).toBeNull();
    const hide = handle({ kind: 'snapshot', seq: 2, snapshot: hidden });
    expect(hide?.kind === 'intent' && hide.intent.mode).toBe('idle');
  });

  it('turns malformed messages and brain errors into error replies instead of throwing', () => {
    const handle = createBrainHandler(createChaser);
    expect(handle(42)?.kind).toBe('error');
    expect(handle({ kind: 'teleport' })).toEqual({
      kind: 'error',
      seq: -1,
      message: 'unknown message kind "teleport"',
    });
    handle({ kind: 'init', config });
    expect(handle({ kind: 'snapshot', seq: 1.5, snapshot: seen })?.kind).toBe('error');
    const reply = handle({ kind: 'snapshot', seq: 3, snapshot: null });
    expect(reply).toMatchObject({ kind: 'error', seq: 3 });
    expect(handle({ kind: 'dispose' })).toBeNull();
  });

  it('finds what would not survive a structured clone', () => {
    expect(findUncloneable({ a: [1, { b: new Float32Array(2) }], c: 'x' })).toBeNull();
    expect(findUncloneable({ a: [1, { b: () => 0 }] })).toBe('value.a[1].b');
    expect(findUncloneable({ m: new Map() })).toBe('value.m');
  });
});

describe('brain in a real worker', () => {
  let worker: Worker | null = null;
  afterEach(async () => {
    await worker?.terminate();
    worker = null;
  });

  it('round-trips init, snapshots and intents through worker_threads', async () => {
    // On Node 20, loader hooks given to a worker by `execArgv: ['--import', 'tsx']` do not reach its entry module,
    // so a two-line bootstrap registers tsx inside the worker and imports the TypeScript entry through it.
    // Messages posted before the entry attaches its listener wait in the port's queue.
    const entry = new URL('./fixtures/brain.worker.ts', import.meta.url).href;
    const api = import.meta.resolve('tsx/esm/api');
    const bootstrap = `import(${JSON.stringify(api)}).then((tsx) => tsx.tsImport(${JSON.stringify(entry)}, ${JSON.stringify(entry)}));`;
    worker = new Worker(bootstrap, { eval: true });
    const w = worker;
    // Node's Worker is an EventEmitter; adapt it to the MessagePort shape the client expects.
    const listeners = new Map<unknown, (data: unknown) => void>();
    const port: MessagePortLike = {
      postMessage: (m) => w.postMessage(m),
      addEventListener: (_type, l) => {
        const f = (data: unknown) => l({ data });
        listeners.set(l, f);
        w.on('message', f);
      },
      removeEventListener: (_type, l) => {
        const f = listeners.get(l);
        if (f) w.off('message', f);
      },
    };
    const client = new BrainClient<ChaserConfig, ChaserSnapshot, ChaserIntent>(port);
    const intents: [number, ChaserIntent][] = [];
    const done = new Promise<void>((resolve, reject) => {
      w.on('error', reject);
      client.onIntent = (intent, seq) => {
        intents.push([seq, intent]);
        if (intents.length === 2) resolve();
      };
    });
    client.init(config);
    client.send(seen);
    client.send(hidden);
    expect(client.pending).toBe(2);
    await done;
    expect(client.ready).toBe(true);
    expect(client.pending).toBe(0);
    expect(intents.map(([seq, i]) => [seq, i.mode])).toEqual([
      [0, 'chase'],
      [1, 'idle'],
    ]);
    const path = intents[0]![1].path;
    expect(path).toBeInstanceOf(Float64Array);
    expect(Array.from(path.slice(0, 2))).toEqual([0.5, 0.5]);
    expect(client.latestSeq).toBe(1);
    client.dispose();
  });
});
