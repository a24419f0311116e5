/** A tiny physics adapter over circles, enough for grid building and ray occlusion tests. */
import type { Vec2Like } from '../../math/Vec2';
import type { PhysicsAdapter, RayHit } from '../../physics/PhysicsAdapter';

export class CircleWorld implements PhysicsAdapter<number> {
  readonly circles: { x: number; y: number; r: number }[] = [];

  add(x: number, y: number, r: number): this {
    this.circles.push({ x, y, r });
    return this;
  }

  rayCast(from: Vec2Like, to: Vec2Like, out: RayHit): boolean {
    const dx = to.x - from.x;
    const dy = to.y - from.y;
    let best = Number.POSITIVE_INFINITY;
    for (const c of this.circles) {
      // |from + t·d − c|² = r², smallest t in [0, 1]
      const fx = from.x - c.x;
      const fy = from.y - c.y;
      const a = dx * dx + dy * dy;
      const b = 2 * (fx * dx + fy * dy);
      const k = fx * fx + fy * fy - c.r * c.r;
      const disc = b * b - 4 * a * k;
      if (disc < 0 || a === 0) continue;
      const t = (-b - Math.sqrt(disc)) / (2 * a);
      if (t >= 0 && t <= 1 && t < best) best = t;
    }
    if (best === Number.POSITIVE_INFINITY) return false;
    out.fraction = best;
    out.point.x = from.x + dx * best;
    out.point.y = from.y + dy * best;
    return true;
  }

  overlapCircle(center: Vec2Like, radius: number): boolean {
    return this.circles.some((c) => Math.hypot(c.x - center.x, c.y - center.y) < c.r + radius);
  }

  containsPoint(point: Vec2Like): boolean {
    return this.overlapCircle(point, 0);
  }
}
