/**
 * Body helpers for aiming: turn a chain or a body part toward a point by a weight. The player's arm follows the
 * mouse fully (weight 1), the torso only a little (weight 0.2). Nothing allocates.
 */
import type { Chain } from '../ik/Chain';
import { lerpAngle } from '../math/angle';
import type { Vec2Like } from '../math/Vec2';

/**
 * The angle of a part at `from` turned toward `to` by `weight` (0 keeps `current`, 1 points straight at it),
 * along the shorter way round. Non-finite input returns `current` unchanged.
 *
 * @example
 * torso.rotation = aimAngle(torso.rotation, shoulder, mouse, 0.2);
 */
export function aimAngle(current: number, from: Vec2Like, to: Vec2Like, weight: number): number {
  const dx = to.x - from.x;
  const dy = to.y - from.y;
  const w = weight < 0 ? 0 : Math.min(weight, 1);
  if (!Number.isFinite(dx + dy + current + w) || (dx === 0 && dy === 0)) return current;
  return lerpAngle(current, Math.atan2(dy, dx), w);
}

/**
 * Rotates the whole chain rigidly about its root so that the root→effector line turns toward `point` by
 * `weight` (0..1). Bone lengths and relative angles are kept; returns the angle turned, in radians.
 *
 * @example
 * aimChain(arm, mouse, 1);   // the flashlight arm points at the mouse
 */
export function aimChain(chain: Chain, point: Vec2Like, weight: number): number {
  const xs = chain.xs;
  const ys = chain.ys;
  const n = chain.boneCount;
  const rx = xs[0]!;
  const ry = ys[0]!;
  const ex = xs[n]! - rx;
  const ey = ys[n]! - ry;
  const px = point.x - rx;
  const py = point.y - ry;
  const w = weight < 0 ? 0 : Math.min(weight, 1);
  if (!Number.isFinite(px + py + w) || (px === 0 && py === 0) || (ex === 0 && ey === 0)) return 0;
  // Signed angle from the effector direction to the point direction: atan2(cross, dot).
  const turn = Math.atan2(ex * py - ey * px, ex * px + ey * py) * w;
  const c = Math.cos(turn);
  const s = Math.sin(turn);
  for (let i = 1; i <= n; i++) {
    const dx = xs[i]! - rx;
    const dy = ys[i]! - ry;
    xs[i] = rx + c * dx - s * dy;
    ys[i] = ry + s * dx + c * dy;
  }
  return turn;
}
