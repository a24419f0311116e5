/**
 * A TEMPORARY stand-in for the player's procedural rig: a slim silhouette (head, torso, two swinging legs, one
 * arm holding the flashlight toward the aim) built once from persistent Graphics and posed by transforms only.
 * It is not the rig and does no IK; it exists so the game is playable and the light has a hand to start from
 * until the rig (packages/game/src/player/rig/) implements {@link PlayerFigure}.
 */
import { Container, Graphics } from 'pixi.js';
import type { Vec2Like } from 'procanim';
import type { PlayerFigure } from './PlayerFigure';
import type { PlayerFrame } from './PlayerFrame';

/** Drawing units per metre: shapes are drawn at this scale and the container is scaled back by its inverse. */
const UNITS = 100;
const BODY = 0x0f1217;
const RIM = 0x4b586b;
/** Shoulder, relative to the body centre, m; the arm's length, m. */
const SHOULDER_Y = -0.36;
const ARM = 0.5;

function limb(length: number, width: number): Graphics {
  // Drawn hanging down from its pivot at (0, 0).
  return new Graphics()
    .roundRect(-width / 2, -width / 2, width, length + width, width / 2)
    .fill(BODY)
    .stroke({ width: 3, color: RIM });
}

/**
 * @example
 * const figure: PlayerFigure = new PlaceholderFigure();
 * world.addChild(figure.view);
 * figure.update(player.frame, interpolatedCentre, dt);
 */
export class PlaceholderFigure implements PlayerFigure {
  readonly view = new Container({ label: 'player (placeholder figure)' });
  private readonly body = new Container();
  private readonly legs: [Graphics, Graphics];
  private readonly arm: Container;
  private phase = 0;
  private readonly handAt = { x: 0, y: 0 };

  constructor() {
    const u = UNITS;
    this.view.scale.set(1 / u);
    this.legs = [limb(0.62 * u, 0.13 * u), limb(0.62 * u, 0.13 * u)];
    for (const leg of this.legs) leg.position.set(0, 0.1 * u);
    const torso = new Graphics()
      .roundRect(-0.17 * u, -0.47 * u, 0.34 * u, 0.62 * u, 0.14 * u)
      .fill(BODY)
      .stroke({ width: 3, color: RIM });
    const head = new Graphics()
      .circle(0.02 * u, -0.62 * u, 0.14 * u)
      .fill(BODY)
      .stroke({ width: 3, color: RIM });
    this.body.addChild(this.legs[1], torso, head, this.legs[0]);
    const armShape = new Graphics()
      .roundRect(-0.05 * u, -0.05 * u, ARM * u, 0.1 * u, 0.05 * u)
      .fill(BODY)
      .stroke({ width: 3, color: RIM })
      .rect((ARM - 0.1) * u, -0.07 * u, 0.16 * u, 0.14 * u)
      .fill(0x6a6f78);
    this.arm = new Container();
    this.arm.addChild(armShape);
    this.arm.position.set(0, SHOULDER_Y * u);
    this.view.addChild(this.body, this.arm);
  }

  update(frame: Readonly<PlayerFrame>, at: Vec2Like, dt: number): void {
    this.view.position.set(at.x, at.y);
    this.body.scale.x = frame.facing;
    const speed = Math.abs(frame.velocity.x);
    let a = 0;
    let b = 0;
    if (frame.onLadder) {
      this.phase += Math.abs(frame.velocity.y) * dt * 4;
      a = 0.25 * Math.sin(this.phase);
      b = -a;
    } else if (frame.grounded) {
      this.phase += speed * dt * 2.4;
      const amp = Math.min(1, speed / 4) * 0.55;
      a = amp * Math.sin(this.phase);
      b = -a;
    } else {
      a = 0.35;
      b = -0.2;
    }
    this.legs[0].rotation = a;
    this.legs[1].rotation = b;
    this.arm.rotation = frame.aimAngle;
    this.handAt.x = at.x + Math.cos(frame.aimAngle) * ARM;
    this.handAt.y = at.y + SHOULDER_Y + Math.sin(frame.aimAngle) * ARM;
  }

  hand(out: Vec2Like): Vec2Like {
    out.x = this.handAt.x;
    out.y = this.handAt.y;
    return out;
  }

  destroy(): void {
    this.view.destroy({ children: true });
  }
}
