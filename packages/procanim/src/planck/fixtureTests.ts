/**
 * Exact tests of one planck fixture child (circle, polygon, edge, chain segment) for {@link PlanckAdapter}, with
 * the shared geometry of the in-memory adapter. The query travels in a {@link PlanckQuery} object rather than in
 * numeric arguments: V8 boxes doubles passed to calls it does not inline, and these must not allocate.
 * @internal
 */
import type { Fixture, Shape, Transform } from 'planck';
import type { Vec2Like } from '../math/Vec2';
import {
  circleVsPolygon,
  distSqPointSegment,
  rayResult,
  rayVsCircle,
  rayVsPolygon,
  rayVsSegment,
} from '../physics/geometry';

/** The query in progress, in metres: ray p + t·d or circle (x, y, r), and the closest hit so far. @internal */
export class PlanckQuery {
  x = 0;
  y = 0;
  dx = 0;
  dy = 0;
  r = 0;
  best = 1;
  hit = false;
  nx = 0;
  ny = 0;
}

/** Shape internals read by the exact tests (declared by planck as hidden members). @internal */
interface ShapeInternals {
  m_p: Vec2Like;
  m_radius: number;
  m_vertex1: Vec2Like;
  m_vertex2: Vec2Like;
  m_vertices: Vec2Like[];
  m_normals: Vec2Like[];
  m_count: number;
}

/**
 * Exact ray test of one fixture child against the clipped ray; keeps the closest hit.
 * @internal
 */
export function rayFixture(q: PlanckQuery, fixture: Fixture, child: number): void {
  const px = q.x;
  const py = q.y;
  const dx = q.dx;
  const dy = q.dy;
  const shape = fixture.getShape() as Shape & ShapeInternals;
  const xf = fixture.getBody().getTransform();
  const best = q.best;
  let t = -1;
  switch (shape.getType()) {
    case 'circle': {
      const c = shape.m_p;
      t = rayVsCircle(px, py, dx, dy, best, wx(xf, c), wy(xf, c), shape.m_radius);
      break;
    }
    case 'polygon':
      t = rayVsPolygon(
        px,
        py,
        dx,
        dy,
        best,
        shape.m_vertices,
        shape.m_normals,
        shape.m_count,
        xf.p.x,
        xf.p.y,
        xf.q.c,
        xf.q.s,
      );
      break;
    case 'edge': {
      const a = shape.m_vertex1;
      const b = shape.m_vertex2;
      t = rayVsSegment(px, py, dx, dy, best, wx(xf, a), wy(xf, a), wx(xf, b), wy(xf, b));
      break;
    }
    case 'chain': {
      const a = shape.m_vertices[child]!;
      const b = shape.m_vertices[child + 1]!;
      t = rayVsSegment(px, py, dx, dy, best, wx(xf, a), wy(xf, a), wx(xf, b), wy(xf, b));
      break;
    }
  }
  if (t >= 0 && (t < best || !q.hit)) {
    q.best = t;
    q.hit = true;
    q.nx = rayResult.nx;
    q.ny = rayResult.ny;
  }
}
/**
 * Exact circle (radius 0: point) test of `q.x, q.y, q.r` against one fixture child, in metres. Edges and chains
 * have no inside.
 * @internal
 */
export function overlapsFixture(q: PlanckQuery, fixture: Fixture, child: number): boolean {
  const x = q.x;
  const y = q.y;
  const r = q.r;
  const shape = fixture.getShape() as Shape & ShapeInternals;
  const xf = fixture.getBody().getTransform();
  switch (shape.getType()) {
    case 'circle': {
      const c = shape.m_p;
      const ddx = x - wx(xf, c);
      const ddy = y - wy(xf, c);
      const rr = shape.m_radius + r;
      return ddx * ddx + ddy * ddy <= rr * rr;
    }
    case 'polygon':
      return circleVsPolygon(
        x,
        y,
        r,
        shape.m_vertices,
        shape.m_normals,
        shape.m_count,
        xf.p.x,
        xf.p.y,
        xf.q.c,
        xf.q.s,
      );
    case 'edge': {
      if (r <= 0) return false;
      const a = shape.m_vertex1;
      const b = shape.m_vertex2;
      return distSqPointSegment(x, y, wx(xf, a), wy(xf, a), wx(xf, b), wy(xf, b)) <= r * r;
    }
    case 'chain': {
      if (r <= 0) return false;
      const a = shape.m_vertices[child]!;
      const b = shape.m_vertices[child + 1]!;
      return distSqPointSegment(x, y, wx(xf, a), wy(xf, a), wx(xf, b), wy(xf, b)) <= r * r;
    }
  }
  return false;
}
function wx(xf: Transform, v: Vec2Like): number {
  return xf.p.x + xf.q.c * v.x - xf.q.s * v.y;
}

function wy(xf: Transform, v: Vec2Like): number {
  return xf.p.y + xf.q.s * v.x + xf.q.c * v.y;
}
