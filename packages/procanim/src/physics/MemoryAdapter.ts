/**
 * A pure, in-memory {@link PhysicsAdapter} over boxes, convex polygons, circles and segments: no physics
 * engine, no DOM, so it runs in tests and inside web workers. Queries are exact (the same geometry as the
 * planck adapter) and allocate nothing; each query scans every shape after a bounding-box rejection, which is
 * right for the few hundred shapes of a merged tile level.
 */
import type { Vec2Like } from '../math/Vec2';
import {
  circleVsPolygon,
  distSqPointSegment,
  rayResult,
  rayVsCircle,
  rayVsPolygon,
  rayVsSegment,
} from './geometry';
import type { PhysicsAdapter, QueryFilter, RayHit } from './PhysicsAdapter';

/** Options shared by every shape added to a {@link MemoryAdapter}. */
export interface MemoryShapeOptions {
  /** Rotation in radians about the shape's centre (boxes only). [default: 0] */
  angle?: number;
  /** A sensor takes part in queries only when the adapter was made with `includeSensors`. [default: false] */
  sensor?: boolean;
  /** Anything the caller wants to find again in a filter (a tile id, an entity). */
  userData?: unknown;
}

/** A shape held by a {@link MemoryAdapter}; it is the handle that filters receive. */
export class MemoryShape {
  /** World-space bounds, for the cheap rejection before the exact test. */
  minX = 0;
  minY = 0;
  maxX = 0;
  maxY = 0;
  /** Polygon: local vertices (counter-clockwise) and outward normals; placed by tx, ty, cos, sin. */
  readonly vertices: Vec2Like[] = [];
  readonly normals: Vec2Like[] = [];
  tx = 0;
  ty = 0;
  cos = 1;
  sin = 0;
  /** Circle radius, or 0. */
  radius = 0;

  constructor(
    readonly kind: 'polygon' | 'circle' | 'segment',
    readonly sensor: boolean,
    readonly userData: unknown,
  ) {}
}

function requireFinite(what: string, name: string, v: number): void {
  if (!Number.isFinite(v))
    throw new Error(`MemoryAdapter.${what}: '${name}' must be a finite number, got ${v}`);
}

/**
 * @example
 * const physics = new MemoryAdapter();
 * physics.addBox(0, -0.5, 10, 0.5); // a floor 20 m wide, top at y = 0
 * const hit = createRayHit();
 * physics.rayCast({ x: 1, y: 2 }, { x: 1, y: -2 }, hit); // true; hit.point = (1, 0), hit.normal = (0, 1)
 */
export class MemoryAdapter implements PhysicsAdapter<MemoryShape> {
  /** Every shape, in the order added. */
  readonly shapes: MemoryShape[] = [];
  private readonly includeSensors: boolean;

  /** @param options.includeSensors whether sensor shapes take part in queries. [default: false] */
  constructor(options: { includeSensors?: boolean } = {}) {
    this.includeSensors = options.includeSensors ?? false;
  }

  /** Adds a box centred at (x, y) with the given half extents, optionally rotated. */
  addBox(
    x: number,
    y: number,
    halfWidth: number,
    halfHeight: number,
    options: MemoryShapeOptions = {},
  ): MemoryShape {
    for (const [k, v] of [
      ['x', x],
      ['y', y],
      ['halfWidth', halfWidth],
      ['halfHeight', halfHeight],
    ] as const)
      requireFinite('addBox', k, v);
    if (halfWidth <= 0 || halfHeight <= 0)
      throw new Error(`MemoryAdapter.addBox: half extents must be > 0, got ${halfWidth} × ${halfHeight}`);
    return this.addPolygonLocal(
      [
        { x: -halfWidth, y: -halfHeight },
        { x: halfWidth, y: -halfHeight },
        { x: halfWidth, y: halfHeight },
        { x: -halfWidth, y: halfHeight },
      ],
      x,
      y,
      options,
    );
  }

  /** Adds a convex polygon from world-space vertices (either winding); throws if it is not convex. */
  addPolygon(vertices: readonly Vec2Like[], options: MemoryShapeOptions = {}): MemoryShape {
    if (vertices.length < 3)
      throw new Error(`MemoryAdapter.addPolygon: needs ≥ 3 vertices, got ${vertices.length}`);
    vertices.forEach((v, i) => {
      requireFinite('addPolygon', `vertices[${i}].x`, v.x);
      requireFinite('addPolygon', `vertices[${i}].y`, v.y);
    });
    return this.addPolygonLocal(
      vertices.map((v) => ({ x: v.x, y: v.y })),
      0,
      0,
      options,
    );
  }

  /** Adds a solid circle. */
  addCircle(x: number, y: number, radius: number, options: MemoryShapeOptions = {}): MemoryShape {
    requireFinite('addCircle', 'x', x);
    requireFinite('addCircle', 'y', y);
    requireFinite('addCircle', 'radius', radius);
    if (radius <= 0) throw new Error(`MemoryAdapter.addCircle: 'radius' must be > 0, got ${radius}`);
    const s = new MemoryShape('circle', options.sensor ?? false, options.userData);
    s.tx = x;
    s.ty = y;
    s.radius = radius;
    s.minX = x - radius;
    s.maxX = x + radius;
    s.minY = y - radius;
    s.maxY = y + radius;
    this.shapes.push(s);
    return s;
  }

  /** Adds a two-sided segment (an edge of merged tiles, a ledge); it has no inside. */
  addSegment(x1: number, y1: number, x2: number, y2: number, options: MemoryShapeOptions = {}): MemoryShape {
    for (const [k, v] of [
      ['x1', x1],
      ['y1', y1],
      ['x2', x2],
      ['y2', y2],
    ] as const)
      requireFinite('addSegment', k, v);
    const s = new MemoryShape('segment', options.sensor ?? false, options.userData);
    s.vertices.push({ x: x1, y: y1 }, { x: x2, y: y2 });
    s.minX = Math.min(x1, x2);
    s.maxX = Math.max(x1, x2);
    s.minY = Math.min(y1, y2);
    s.maxY = Math.max(y1, y2);
    this.shapes.push(s);
    return s;
  }

  /** Removes a shape; returns whether it was held. */
  remove(shape: MemoryShape): boolean {
    const i = this.shapes.indexOf(shape);
    if (i < 0) return false;
    this.shapes.splice(i, 1);
    return true;
  }

  /** Removes every shape. */
  clear(): void {
    this.shapes.length = 0;
  }

  rayCast(from: Vec2Like, to: Vec2Like, out: RayHit, filter?: QueryFilter<MemoryShape>): boolean {
    const px = from.x;
    const py = from.y;
    const dx = to.x - px;
    const dy = to.y - py;
    if (!Number.isFinite(px + py + dx + dy) || (dx === 0 && dy === 0)) return false;
    let best = 1;
    let hit = false;
    let nx = 0;
    let ny = 0;
    for (let i = 0; i < this.shapes.length; i++) {
      const s = this.shapes[i]!;
      if (!this.accepts(s, filter)) continue;
      // Slab test of the segment (clipped to the best hit so far) against the shape's bounds.
      const ex = px + dx * best;
      const ey = py + dy * best;
      if (Math.max(px, ex) < s.minX || Math.min(px, ex) > s.maxX) continue;
      if (Math.max(py, ey) < s.minY || Math.min(py, ey) > s.maxY) continue;
      let t: number;
      if (s.kind === 'polygon') {
        t = rayVsPolygon(
          px,
          py,
          dx,
          dy,
          best,
          s.vertices,
          s.normals,
          s.vertices.length,
          s.tx,
          s.ty,
          s.cos,
          s.sin,
        );
      } else if (s.kind === 'circle') {
        t = rayVsCircle(px, py, dx, dy, best, s.tx, s.ty, s.radius);
      } else {
        const a = s.vertices[0]!;
        const b = s.vertices[1]!;
        t = rayVsSegment(px, py, dx, dy, best, a.x, a.y, b.x, b.y);
      }
      if (t >= 0 && (t < best || !hit)) {
        best = t;
        hit = true;
        nx = rayResult.nx;
        ny = rayResult.ny;
      }
    }
    if (!hit) return false;
    out.fraction = best;
    out.point.x = px + dx * best;
    out.point.y = py + dy * best;
    out.normal.x = nx;
    out.normal.y = ny;
    return true;
  }

  overlapCircle(center: Vec2Like, radius: number, filter?: QueryFilter<MemoryShape>): boolean {
    const cx = center.x;
    const cy = center.y;
    if (!Number.isFinite(cx + cy + radius) || radius < 0) return false;
    for (let i = 0; i < this.shapes.length; i++) {
      const s = this.shapes[i]!;
      if (cx + radius < s.minX || cx - radius > s.maxX || cy + radius < s.minY || cy - radius > s.maxY)
        continue;
      if (!this.accepts(s, filter)) continue;
      if (this.overlaps(s, cx, cy, radius)) return true;
    }
    return false;
  }

  containsPoint(point: Vec2Like, filter?: QueryFilter<MemoryShape>): boolean {
    const x = point.x;
    const y = point.y;
    if (!Number.isFinite(x + y)) return false;
    for (let i = 0; i < this.shapes.length; i++) {
      const s = this.shapes[i]!;
      // Segments have no inside.
      if (s.kind === 'segment' || x < s.minX || x > s.maxX || y < s.minY || y > s.maxY) continue;
      if (!this.accepts(s, filter)) continue;
      if (this.overlaps(s, x, y, 0)) return true;
    }
    return false;
  }

  private accepts(s: MemoryShape, filter: QueryFilter<MemoryShape> | undefined): boolean {
    if (s.sensor && !this.includeSensors) return false;
    return filter === undefined || filter(s);
  }

  private overlaps(s: MemoryShape, cx: number, cy: number, r: number): boolean {
    if (s.kind === 'polygon') {
      return circleVsPolygon(cx, cy, r, s.vertices, s.normals, s.vertices.length, s.tx, s.ty, s.cos, s.sin);
    }
    if (s.kind === 'circle') {
      const dx = cx - s.tx;
      const dy = cy - s.ty;
      const rr = s.radius + r;
      return dx * dx + dy * dy <= rr * rr;
    }
    const a = s.vertices[0]!;
    const b = s.vertices[1]!;
    return distSqPointSegment(cx, cy, a.x, a.y, b.x, b.y) <= r * r;
  }

  private addPolygonLocal(local: Vec2Like[], x: number, y: number, options: MemoryShapeOptions): MemoryShape {
    const angle = options.angle ?? 0;
    if (!Number.isFinite(angle))
      throw new Error(`MemoryAdapter: 'angle' must be a finite number, got ${angle}`);
    // Shoelace area: negative means clockwise; store counter-clockwise so normals point outward.
    let area = 0;
    for (let i = 0; i < local.length; i++) {
      const a = local[i]!;
      const b = local[(i + 1) % local.length]!;
      area += a.x * b.y - a.y * b.x;
    }
    if (area === 0) throw new Error('MemoryAdapter: polygon has zero area');
    if (area < 0) local.reverse();
    const s = new MemoryShape('polygon', options.sensor ?? false, options.userData);
    const n = local.length;
    for (let i = 0; i < n; i++) {
      const a = local[i]!;
      const b = local[(i + 1) % n]!;
      const c = local[(i + 2) % n]!;
      if ((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x) < 0)
        throw new Error(`MemoryAdapter: polygon is not convex at vertex ${(i + 1) % n}`);
      const len = Math.sqrt((b.x - a.x) ** 2 + (b.y - a.y) ** 2);
      if (len === 0) throw new Error(`MemoryAdapter: polygon has a repeated vertex at ${i}`);
      s.vertices.push(a);
      s.normals.push({ x: (b.y - a.y) / len, y: -(b.x - a.x) / len });
    }
    s.tx = x;
    s.ty = y;
    s.cos = Math.cos(angle);
    s.sin = Math.sin(angle);
    s.minX = Infinity;
    s.minY = Infinity;
    s.maxX = -Infinity;
    s.maxY = -Infinity;
    for (const v of s.vertices) {
      const wx = x + s.cos * v.x - s.sin * v.y;
      const wy = y + s.sin * v.x + s.cos * v.y;
      s.minX = Math.min(s.minX, wx);
      s.maxX = Math.max(s.maxX, wx);
      s.minY = Math.min(s.minY, wy);
      s.maxY = Math.max(s.maxY, wy);
    }
    return this.pushShape(s);
  }

  private pushShape(s: MemoryShape): MemoryShape {
    this.shapes.push(s);
    return s;
  }
}
