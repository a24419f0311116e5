import { describe, expect, it } from 'vitest';
import { Action } from '../bt/Action';
import { BehaviourTree } from '../bt/BehaviourTree';
import { Blackboard, blackboardKey } from '../bt/Blackboard';
import type { BtNode } from '../bt/BtNode';
import { Condition } from '../bt/Condition';
import { Cooldown } from '../bt/Cooldown';
import { Inverter } from '../bt/Inverter';
import { Parallel } from '../bt/Parallel';
import { Priority } from '../bt/Priority';
import { Repeater } from '../bt/Repeater';
import { Selector } from '../bt/Selector';
import { Sequence } from '../bt/Sequence';
import { Status, statusName } from '../bt/Status';
import { Succeeder } from '../bt/Succeeder';
import { Timeout } from '../bt/Timeout';
import { UntilFail } from '../bt/UntilFail';
import { Wait } from '../bt/Wait';

const { Success: S, Failure: F, Running: R } = Status;

/** An action that returns the scripted statuses in turn (the last one forever) and logs ticks and halts. */
function scripted(name: string, log: string[], ...script: Status[]) {
  let i = 0;
  return new Action(
    name,
    () => {
      log.push(`${name}:tick`);
      return script[Math.min(i++, script.length - 1)]!;
    },
    () => log.push(`${name}:halt`),
  );
}

function run(root: BtNode, ticks: number, dt = 0.1): Status[] {
  const tree = new BehaviourTree(root);
  const out: Status[] = [];
  for (let i = 0; i < ticks; i++) out.push(tree.tick(dt));
  return out;
}

describe('Sequence', () => {
  it('runs children in order, stops at a failure, and resumes a running child without re-running earlier ones', () => {
    const log: string[] = [];
    const seq = new Sequence([scripted('a', log, S), scripted('b', log, R, S), scripted('c', log, F)]);
    expect(run(seq, 2)).toEqual([R, F]);
    expect(log).toEqual(['a:tick', 'b:tick', 'b:tick', 'c:tick']);
  });
  it('succeeds when every child succeeds', () => {
    expect(run(new Sequence([new Condition('t', () => true), new Condition('t2', () => true)]), 1)).toEqual([
      S,
    ]);
  });
});

describe('Selector', () => {
  it('tries children until one succeeds and resumes a running one', () => {
    const log: string[] = [];
    const sel = new Selector([scripted('a', log, F), scripted('b', log, R, S), scripted('c', log, S)]);
    expect(run(sel, 2)).toEqual([R, S]);
    expect(log).toEqual(['a:tick', 'b:tick', 'b:tick']);
    expect(run(new Selector([new Condition('f', () => false)]), 1)).toEqual([F]);
  });
});

describe('Priority', () => {
  it('halts a RUNNING lower branch in the same tick a higher guard passes, before the higher branch runs', () => {
    const log: string[] = [];
    let sees = false;
    const seesPlayer = new Condition('seesPlayer', () => {
      log.push(`guard:${sees}`);
      return sees;
    });
    const chase = scripted('chase', log, R);
    const wander = scripted('wander', log, R);
    const tree = new BehaviourTree(new Priority([{ guard: seesPlayer, child: chase }, wander]));
    expect(tree.tick(0.1)).toBe(R);
    expect(tree.tick(0.1)).toBe(R);
    sees = true;
    log.length = 0;
    expect(tree.tick(0.1)).toBe(R);
    expect(log).toEqual(['guard:true', 'wander:halt', 'chase:tick']);
    expect(wander.status).toBe(0);
  });

  it('halts the running branch when its own guard fails and falls to the next', () => {
    const log: string[] = [];
    let hungry = true;
    const tree = new BehaviourTree(
      new Priority([
        { guard: new Condition('hungry', () => hungry), child: scripted('eat', log, R) },
        { guard: new Condition('always', () => true), child: scripted('idle', log, R) },
      ]),
    );
    tree.tick(0.1);
    hungry = false;
    tree.tick(0.1);
    expect(log).toEqual(['eat:tick', 'eat:halt', 'idle:tick']);
  });

  it('fails when no guard passes, halting what ran', () => {
    const log: string[] = [];
    let ok = true;
    const tree = new BehaviourTree(
      new Priority([{ guard: new Condition('ok', () => ok), child: scripted('x', log, R) }]),
    );
    tree.tick(0.1);
    ok = false;
    expect(tree.tick(0.1)).toBe(F);
    expect(log).toEqual(['x:tick', 'x:halt']);
  });
});

describe('Parallel', () => {
  it('succeeds when the success threshold is met and halts the children still running', () => {
    const log: string[] = [];
    const par = new Parallel([scripted('a', log, S), scripted('b', log, R, S), scripted('c', log, R)], {
      success: 2,
    });
    expect(run(par, 2)).toEqual([R, S]);
    // a finished on tick 1 and is not ticked again; c is halted when the threshold is met
    expect(log).toEqual(['a:tick', 'b:tick', 'c:tick', 'b:tick', 'c:tick', 'c:halt']);
  });
  it('fails at the first failure by default', () => {
    const log: string[] = [];
    expect(run(new Parallel([scripted('a', log, R), scripted('b', log, F)]), 1)).toEqual([F]);
    expect(log).toEqual(['a:tick', 'b:tick', 'a:halt']);
  });
});

describe('decorators', () => {
  it('Inverter swaps success and failure and passes running', () => {
    const log: string[] = [];
    expect(run(new Inverter(scripted('a', log, S, F, R)), 3)).toEqual([F, S, R]);
  });
  it('Succeeder turns failure into success', () => {
    const log: string[] = [];
    expect(run(new Succeeder(scripted('a', log, F, R)), 2)).toEqual([S, R]);
  });
  it('Repeater runs its child once per tick, `times` times, and stops at a failure', () => {
    const log: string[] = [];
    expect(run(new Repeater(scripted('a', log, S), 3), 4)).toEqual([R, R, S, R]);
    expect(log).toHaveLength(4);
    expect(run(new Repeater(scripted('b', [], S, S, F)), 3)).toEqual([R, R, F]);
  });
  it('UntilFail repeats until the child fails, then succeeds', () => {
    expect(run(new UntilFail(scripted('a', [], S, R, S, F)), 4)).toEqual([R, R, R, S]);
  });
  it('Cooldown refuses to rerun its child for `seconds` of tree time after it finished', () => {
    const log: string[] = [];
    // ticks at t = 0.5, 1.0, 1.5, 2.0, 2.5: done at 0.5, blocked until 2.0
    expect(run(new Cooldown(scripted('roar', log, S), 1.5), 5, 0.5)).toEqual([S, F, F, S, F]);
    expect(log).toHaveLength(2);
  });
  it('Timeout halts a child that runs too long and fails', () => {
    const log: string[] = [];
    expect(run(new Timeout(scripted('a', log, R), 1), 4, 0.4)).toEqual([R, R, F, R]);
    expect(log).toEqual(['a:tick', 'a:tick', 'a:tick', 'a:halt', 'a:tick']);
  });
});

describe('leaves and the tree', () => {
  it('Wait counts injected dt and restarts when halted', () => {
    expect(run(new Wait(1), 4, 0.3)).toEqual([R, R, R, S]);
    const w = new Wait(1);
    const tree = new BehaviourTree(new Sequence([w]));
    tree.tick(0.9);
    tree.halt();
    expect(tree.tick(0.9)).toBe(R);
  });

  it('treats NaN, negative and infinite dt as zero so the clock is never corrupted', () => {
    const tree = new BehaviourTree(new Wait(1));
    tree.tick(Number.NaN);
    tree.tick(-3);
    tree.tick(Number.POSITIVE_INFINITY);
    expect(tree.time).toBe(0);
    expect(tree.tick(0.5)).toBe(R);
    expect(tree.tick(0.5)).toBe(S);
  });

  it('counts a non-status action result as failure', () => {
    const bad = new Action('bad', () => undefined as unknown as Status);
    expect(run(bad, 1)).toEqual([F]);
  });

  it('gives actions dt and a typed blackboard', () => {
    const COUNT = blackboardKey<number>('count');
    const bb = new Blackboard();
    const tree = new BehaviourTree(
      new Action('count', (ctx) => {
        ctx.blackboard.set(COUNT, ctx.blackboard.getOr(COUNT, 0) + ctx.dt);
        return S;
      }),
      bb,
    );
    tree.tick(0.25);
    tree.tick(0.5);
    expect(bb.get(COUNT)).toBe(0.75);
    expect(bb.toJSON()).toEqual({ count: 0.75 });
  });

  it('reports every ticked node with its path and status to the trace hook', () => {
    const tree = new BehaviourTree(
      new Sequence([new Condition('yes', () => true), new Inverter(new Wait(1))]),
    );
    const seen: string[] = [];
    tree.trace = (node, status) => seen.push(`${node.path} ${node.name} ${statusName(status)}`);
    tree.tick(0.1);
    expect(seen).toEqual([
      'root.children[0] yes SUCCESS',
      'root.children[1].child Wait RUNNING',
      'root.children[1] Inverter RUNNING',
      'root Sequence RUNNING',
    ]);
  });

  it('refuses a node used twice', () => {
    const c = new Condition('c', () => true);
    expect(() => new BehaviourTree(new Sequence([c, c]))).toThrow(
      /root.children\[1\].*already used at root.children\[0\]/,
    );
  });
});
