/**
 * Stitches oriented tile-edge segments into polylines, so each becomes one planck `Chain`: a chain knows its
 * neighbouring edges (ghost vertices), which keeps a sliding body from catching on the joint between two edges.
 */
import type { Vec2Like } from 'procanim';
import type { Segment } from './tileEdges';

/** A polyline of tile edges, metres. A closed one does not repeat its first vertex at the end. */
export interface EdgeChain {
  vertices: Vec2Like[];
  closed: boolean;
}

const key = (x: number, y: number): number => x * 65536 + y;

/**
 * Follows each segment's end to a segment starting there. Inside the map every vertex has as many segments
 * leaving as arriving, so walls close into loops; where a wall meets the map border (which has no edges) the
 * run is open, so open runs are walked first, from their starts. Where two solid tiles touch only at a corner,
 * two segments leave the same vertex; the sharpest right turn on screen (toward the solid) is taken, so the
 * chain hugs one piece of wall instead of crossing to the other.
 *
 * @param segments from `mergeTileEdges`
 * @example
 * for (const c of stitchChains(mergeTileEdges(level.solid, level.width, level.height)))
 *   body.createFixture(new Chain(c.vertices, c.closed));
 */
export function stitchChains(segments: readonly Segment[]): EdgeChain[] {
  const outgoing = new Map<number, number[]>();
  const balance = new Map<number, number>(); // leaving − arriving, per vertex
  segments.forEach((s, i) => {
    const a = key(s.ax, s.ay);
    const b = key(s.bx, s.by);
    const list = outgoing.get(a);
    if (list) list.push(i);
    else outgoing.set(a, [i]);
    balance.set(a, (balance.get(a) ?? 0) + 1);
    balance.set(b, (balance.get(b) ?? 0) - 1);
  });
  const used = new Uint8Array(segments.length);
  const chains: EdgeChain[] = [];

  const walk = (first: number): Vec2Like[] => {
    const vertices: Vec2Like[] = [];
    let i = first;
    for (;;) {
      used[i] = 1;
      const s = segments[i]!;
      vertices.push({ x: s.ax, y: s.ay });
      const dx = s.bx - s.ax;
      const dy = s.by - s.ay;
      let best = -1;
      let bestTurn = -Infinity;
      for (const j of outgoing.get(key(s.bx, s.by)) ?? []) {
        if (used[j]) continue;
        const t = segments[j]!;
        // y down: a positive cross product is a clockwise (right) turn on screen.
        const turn = Math.sign(dx * (t.by - t.ay) - dy * (t.bx - t.ax));
        if (turn > bestTurn) {
          bestTurn = turn;
          best = j;
        }
      }
      if (best < 0) {
        const closes = s.bx === vertices[0]!.x && s.by === vertices[0]!.y;
        if (!closes) vertices.push({ x: s.bx, y: s.by });
        return vertices;
      }
      i = best;
    }
  };

  // Open runs start where more segments leave than arrive.
  for (let i = 0; i < segments.length; i++) {
    const s = segments[i]!;
    const k = key(s.ax, s.ay);
    if (used[i] || (balance.get(k) ?? 0) <= 0) continue;
    balance.set(k, balance.get(k)! - 1);
    chains.push({ vertices: walk(i), closed: false });
  }
  for (let i = 0; i < segments.length; i++) if (!used[i]) chains.push({ vertices: walk(i), closed: true });
  return chains;
}
