/**
 * The player as the game draws it: the procedural {@link PlayerRig} posed by procanim and drawn by a
 * {@link RigView}. Implements {@link PlayerFigure}, so it drops into the game in place of the placeholder.
 */
import type { Vec2Like } from 'procanim';
import type { PlayerFigure } from '../PlayerFigure';
import type { PlayerFrame } from '../PlayerFrame';
import { PlayerRig, type PlayerRigDef } from './PlayerRig';
import { RigView } from './RigView';

/**
 * @example
 * const figure = new RigFigure({ physics: new PlanckAdapter(world), ground: (f) => f.getBody() !== player.body,
 *   ladders: level.ladders, random });
 * worldLayer.addChild(figure.view);
 * figure.update(player.frame, drawAt, dt); // each rendered frame
 * figure.hand(beamOrigin);
 */
export class RigFigure<H = unknown> implements PlayerFigure {
  readonly rig: PlayerRig<H>;
  private readonly drawing = new RigView();

  constructor(def: PlayerRigDef<H>) {
    this.rig = new PlayerRig(def);
  }

  get view(): RigView['view'] {
    return this.drawing.view;
  }

  update(frame: Readonly<PlayerFrame>, at: Vec2Like, dt: number): void {
    this.rig.update(frame, at, dt);
    this.drawing.sync(this.rig);
  }

  /** The front of the flashlight: where the beam starts. */
  hand(out: Vec2Like): Vec2Like {
    return this.rig.hand(out);
  }

  destroy(): void {
    this.drawing.destroy();
  }
}
