/**
 * Draws a {@link PlayerRig} with Pixi: every body part is a Graphics built once (a tapered capsule per bone, an
 * egg-shaped head, small feet and hands, the flashlight) and only moved and turned each frame, so nothing is
 * re-tessellated or allocated per frame and the canvas and WebGL renderers draw it alike.
 *
 * Depth: the far limbs, then the torso and head, then the near leg, the flashlight and the near arm. Each of
 * those three groups draws all its outlines first and its fills over them, so inside a group the joints melt
 * into one shape and the dark outline runs round the group's silhouette only.
 */
import { Container, Graphics } from 'pixi.js';
import { capsulePoints, circlePoints } from './capsule';
import type { PlayerRig } from './PlayerRig';
import {
  ANKLE_HEIGHT,
  FOREARM,
  HEAD_CENTRE,
  HEAD_RADIUS,
  LAMP_LENGTH,
  NECK,
  SHIN,
  THIGH,
  TORSO,
  UPPER_ARM,
} from './proportions';

/** Outline width, m (about 1.5 px at the game's usual scale). */
const OUTLINE_WIDTH = 0.028;
const OUTLINE = 0x040507;
const FAR = 0x1f2630;
const BODY = 0x2c3542;
const NEAR = 0x3a4453;
const SKIN = 0x4a5360;
const LAMP = 0x5b616b;
const LAMP_HEAD = 0x7c828c;
const LENS = 0xfff0c0;

/** Radii (m) at the root and the tip of each bone. */
const THIGH_R: readonly [number, number] = [0.068, 0.047];
const SHIN_R: readonly [number, number] = [0.047, 0.032];
const UPPER_R: readonly [number, number] = [0.04, 0.031];
const FORE_R: readonly [number, number] = [0.031, 0.024];
const HAND_R = 0.03;
const TORSO_R: readonly [number, number] = [0.072, 0.088];

/** One part: its outline and its fill, moved together. */
interface Part {
  readonly outline: Graphics;
  readonly fill: Graphics;
}

class Group {
  readonly view = new Container();
  private readonly outlines = new Container();
  private readonly fills = new Container();

  constructor() {
    this.view.addChild(this.outlines, this.fills);
  }

  /** Adds a part whose shape `draw(g, grow)` is drawn once in the outline colour (grown) and once in `color`. */
  add(draw: (g: Graphics, grow: number) => void, color: number): Part {
    const outline = new Graphics();
    draw(outline, OUTLINE_WIDTH);
    outline.fill(OUTLINE);
    const fill = new Graphics();
    draw(fill, 0);
    fill.fill(color);
    this.outlines.addChild(outline);
    this.fills.addChild(fill);
    return { outline, fill };
  }
}

function bone(length: number, r: readonly [number, number]): (g: Graphics, grow: number) => void {
  return (g, grow) => {
    g.poly(capsulePoints(0, 0, length, 0, r[0] + grow, r[1] + grow));
  };
}

function place(p: Part, x: number, y: number, rotation: number, scaleX = 1): void {
  p.outline.position.set(x, y);
  p.outline.rotation = rotation;
  p.outline.scale.x = scaleX;
  p.fill.position.set(x, y);
  p.fill.rotation = rotation;
  p.fill.scale.x = scaleX;
}

interface Limb {
  readonly upper: Part;
  readonly lower: Part;
  /** The foot (legs) or nothing (arms: the hand is part of the forearm). */
  readonly end: Part | undefined;
}

/**
 * @example
 * const view = new RigView();
 * world.addChild(view.view);
 * // each frame, after rig.update(...):
 * view.sync(rig);
 */
export class RigView {
  /** In metres: add it to a container scaled to pixels per metre. */
  readonly view = new Container({ label: 'player rig' });
  private readonly legs: readonly [Limb, Limb];
  private readonly arms: readonly [Limb, Limb];
  private readonly torso: Part;
  private readonly neck: Part;
  private readonly head: Part;
  private readonly lamp: Part;

  constructor() {
    const back = new Group();
    const body = new Group();
    const front = new Group();
    this.view.addChild(back.view, body.view, front.view);
    const foot = (g: Graphics, grow: number): void => {
      // Heel under the ankle, toe forward, sole at the ankle height below the ankle.
      g.poly(
        capsulePoints(-0.012, ANKLE_HEIGHT - 0.026, 0.085, ANKLE_HEIGHT - 0.019, 0.026 + grow, 0.019 + grow),
      );
    };
    const forearm = (g: Graphics, grow: number): void => {
      g.poly(capsulePoints(0, 0, FOREARM, 0, FORE_R[0] + grow, FORE_R[1] + grow));
      g.poly(circlePoints(FOREARM + 0.012, 0, HAND_R + grow, 12));
    };
    const leg = (group: Group, color: number): Limb => ({
      upper: group.add(bone(THIGH, THIGH_R), color),
      lower: group.add(bone(SHIN, SHIN_R), color),
      end: group.add(foot, color),
    });
    const arm = (group: Group, color: number): Limb => ({
      upper: group.add(bone(UPPER_ARM, UPPER_R), color),
      lower: group.add(forearm, color),
      end: undefined,
    });
    const farArm = arm(back, FAR);
    const farLeg = leg(back, FAR);
    this.torso = body.add(bone(TORSO, TORSO_R), BODY);
    this.neck = body.add(bone(HEAD_CENTRE - TORSO, [0.034, 0.03]), SKIN);
    this.head = body.add((g, grow) => {
      // Egg-shaped, facing right: the skull, and the jaw a little forward and down.
      g.poly(circlePoints(0, 0, HEAD_RADIUS + grow, 20));
      g.poly(capsulePoints(0, 0.01, 0.055, 0.045, 0.08 + grow, 0.045 + grow));
    }, SKIN);
    const nearLeg = leg(front, NEAR);
    this.lamp = front.add((g, grow) => {
      g.rect(-0.045 - grow, -0.021 - grow, 0.125 + 2 * grow, 0.042 + 2 * grow);
      g.rect(0.07 - grow, -0.031 - grow, LAMP_LENGTH - 0.07 + 2 * grow, 0.062 + 2 * grow);
    }, LAMP);
    // The lamp's head and lens: details drawn over the lamp's fill.
    this.lamp.fill.rect(0.07, -0.031, LAMP_LENGTH - 0.085, 0.062).fill(LAMP_HEAD);
    this.lamp.fill.rect(LAMP_LENGTH - 0.015, -0.028, 0.015, 0.056).fill(LENS);
    const nearArm = arm(front, NEAR);
    this.legs = [nearLeg, farLeg];
    this.arms = [nearArm, farArm];
    void NECK;
  }

  /** Moves every part to the rig's current pose. Allocates nothing. */
  sync<H>(rig: PlayerRig<H>): void {
    const facing = rig.facing;
    const t = rig.torso;
    place(this.torso, t.pelvis.x, t.pelvis.y, t.angle);
    place(this.neck, t.shoulder.x, t.shoulder.y, t.angle);
    place(this.head, t.head.x, t.head.y, t.headAngle + (t.angle + Math.PI / 2), facing);
    for (let i = 0; i < 2; i++) {
      const chain = rig.legs[i]!;
      const limb = this.legs[i]!;
      place(limb.upper, chain.xs[0]!, chain.ys[0]!, chain.angle(0));
      place(limb.lower, chain.xs[1]!, chain.ys[1]!, chain.angle(1));
      const tilt = rig.planted(i as 0 | 1) ? 0 : 0.35 * facing;
      place(limb.end!, chain.xs[2]!, chain.ys[2]!, tilt, facing);
    }
    for (let i = 0; i < 2; i++) {
      const chain = rig.arms[i]!;
      const limb = this.arms[i]!;
      place(limb.upper, chain.xs[0]!, chain.ys[0]!, chain.angle(0));
      place(limb.lower, chain.xs[1]!, chain.ys[1]!, chain.angle(1));
    }
    const hand = rig.arms[0];
    place(this.lamp, hand.xs[2]!, hand.ys[2]!, rig.beamAngle);
  }

  destroy(): void {
    this.view.destroy({ children: true });
  }
}
