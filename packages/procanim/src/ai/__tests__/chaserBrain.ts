/** A small brain for the worker tests: a grid, a sight sense and a two-branch tree that chases what it sees. */

import { blackboardKey } from '../bt/Blackboard';
import { buildTree } from '../bt/buildTree';
import { Status } from '../bt/Status';
import { findPath } from '../findPath';
import { Grid, type GridData } from '../Grid';
import { GridPath } from '../GridPath';
import { gridLineTest } from '../senses/lineTests';
import { Sight } from '../senses/Sight';
import type { Brain } from '../worker/protocol';

export interface ChaserConfig {
  grid: GridData;
  viewDistance: number;
}
export interface ChaserSnapshot {
  self: { x: number; y: number };
  facing: { x: number; y: number };
  player: { x: number; y: number };
}
export interface ChaserIntent {
  mode: 'chase' | 'idle';
  /** Waypoints as x, y pairs. */
  path: Float64Array;
}

const SEES = blackboardKey<boolean>('seesPlayer');

export function createChaser(config: ChaserConfig): Brain<ChaserSnapshot, ChaserIntent> {
  const grid = Grid.fromJSON(config.grid);
  const sight = new Sight({ fov: Math.PI, distance: config.viewDistance, lineTest: gridLineTest(grid) });
  const path = new GridPath();
  const a = { x: 0, y: 0 };
  const b = { x: 0, y: 0 };
  let snap: ChaserSnapshot | null = null;
  let mode: ChaserIntent['mode'] = 'idle';
  const tree = buildTree(
    {
      type: 'Priority',
      children: [
        { guard: { type: 'Condition', name: 'seesPlayer' }, child: { type: 'Action', name: 'chase' } },
        { type: 'Action', name: 'idle' },
      ],
    },
    {
      conditions: { seesPlayer: (ctx) => ctx.blackboard.getOr(SEES, false) },
      actions: {
        chase: () => {
          mode = 'chase';
          grid.worldToCell(snap!.self, a);
          grid.worldToCell(snap!.player, b);
          return findPath(grid, a, b, { smooth: true }, path).found ? Status.Success : Status.Failure;
        },
        idle: () => {
          mode = 'idle';
          path.clear();
          return Status.Success;
        },
      },
    },
  );
  return {
    think(snapshot) {
      snap = snapshot;
      tree.blackboard.set(SEES, sight.canSee(snapshot.self, snapshot.facing, snapshot.player));
      tree.tick(0.25);
      return { mode, path: path.waypoints.slice(0, path.waypointCount * 2) };
    },
  };
}

export const chaserGrid = Grid.fromRows(['..........', '....#.....', '....#.....', '..........']);
