/**
 * What draws the player. The game calls {@link PlayerFigure.update} once per rendered frame with the body's
 * published {@link PlayerFrame}, and asks the figure where the hand is (the flashlight's origin). The procedural
 * rig (`RigFigure` in packages/game/src/player/rig/) implements it; `Game` knows only this interface.
 */
import type { Container } from 'pixi.js';
import type { Vec2Like } from 'procanim';
import type { PlayerFrame } from './PlayerFrame';

/**
 * @example
 * const figure: PlayerFigure = new RigFigure({ physics, ground, ladders, random });
 * world.addChild(figure.view);
 * figure.update(player.frame, drawAt, dt);
 * lighting.update(dt, { origin: figure.hand(hand), ... });
 */
export interface PlayerFigure {
  /** Drawn in metres: the game adds it to the world container (scaled to pixels per metre). */
  readonly view: Container;
  /**
   * Poses the figure for this frame.
   * @param frame the body's state after the last physics step (position, velocity, facing, grounded, onLadder, aim)
   * @param at where to draw the body centre this frame (interpolated between physics steps), m
   * @param dt seconds since the previous rendered frame (0 while paused)
   */
  update(frame: Readonly<PlayerFrame>, at: Vec2Like, dt: number): void;
  /** Where the flashlight is held, world metres, as of the last {@link update}; written into `out`. */
  hand(out: Vec2Like): Vec2Like;
  destroy(): void;
}
