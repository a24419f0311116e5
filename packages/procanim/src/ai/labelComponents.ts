/**
 * Connected components of a padded walkability array, by iterative flood fill (4-neighbour).
 *
 * @internal
 */
export function labelComponents(
  walk: Uint8Array,
  stride: number,
  labels: Int32Array,
  stack: Int32Array,
): number {
  labels.fill(-1);
  let next = 0;
  const n = walk.length;
  for (let seed = 0; seed < n; seed++) {
    if (walk[seed] !== 1 || labels[seed] !== -1) continue;
    const label = next++;
    labels[seed] = label;
    let top = 0;
    stack[top++] = seed;
    while (top > 0) {
      const c = stack[--top]!;
      // The padded border is blocked, so c ± 1 and c ± stride never leave the array.
      const a = c - 1;
      const b = c + 1;
      const u = c - stride;
      const d = c + stride;
      if (walk[a] === 1 && labels[a] === -1) {
        labels[a] = label;
        stack[top++] = a;
      }
      if (walk[b] === 1 && labels[b] === -1) {
        labels[b] = label;
        stack[top++] = b;
      }
      if (walk[u] === 1 && labels[u] === -1) {
        labels[u] = label;
        stack[top++] = u;
      }
      if (walk[d] === 1 && labels[d] === -1) {
        labels[d] = label;
        stack[top++] = d;
      }
    }
  }
  return next;
}
