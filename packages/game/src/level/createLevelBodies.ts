/**
 * The level's planck bodies: one static body whose fixtures are chain loops along the merged tile edges (no box
 * per tile, so nothing catches on tile seams), and a one-way platform across the top of each ladder (the
 * ladder's hole in the floor above would otherwise swallow the player).
 */
import { Chain, Edge, type Fixture, type World } from 'planck';
import type { Level, Rect } from './Level';
import { stitchChains } from './stitchChains';
import { mergeTileEdges } from './tileEdges';

/** What a level fixture is, in its `userData`. */
export type LevelFixtureData = { kind: 'solid' } | { kind: 'ladderTop'; ladder: Rect };

/** Reads the {@link LevelFixtureData} of a fixture, or `undefined` for fixtures that are not the level's. */
export function levelFixtureData(fixture: Fixture): LevelFixtureData | undefined {
  const d = fixture.getUserData() as LevelFixtureData | undefined;
  return d && (d.kind === 'solid' || d.kind === 'ladderTop') ? d : undefined;
}

/** What {@link createLevelBodies} built, for tests and the debug overlay. */
export interface LevelBodies {
  /** Number of planck chains built from the merged edges. */
  chains: number;
  /** Total chain edges (merged tile-edge segments). */
  edges: number;
}

/**
 * @example
 * const world = new World({ gravity: { x: 0, y: 30 } }); // y down
 * createLevelBodies(world, level);
 */
export function createLevelBodies(world: World, level: Level): LevelBodies {
  const body = world.createBody({ type: 'static' });
  const segments = mergeTileEdges(level.solid, level.width, level.height);
  const solid: LevelFixtureData = { kind: 'solid' };
  let edges = 0;
  const chains = stitchChains(segments);
  for (const chain of chains) {
    body.createFixture({ shape: new Chain(chain.vertices, chain.closed), friction: 0, userData: solid });
    edges += chain.vertices.length - (chain.closed ? 0 : 1);
  }
  for (const ladder of level.ladders) {
    const data: LevelFixtureData = { kind: 'ladderTop', ladder };
    const y = ladder.y;
    body.createFixture({
      shape: new Edge({ x: ladder.x, y }, { x: ladder.x + ladder.width, y }),
      friction: 0,
      userData: data,
    });
  }
  return { chains: chains.length, edges };
}
