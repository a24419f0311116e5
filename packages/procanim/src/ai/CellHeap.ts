/**
 * The open set of {@link PathSearch}: a binary min-heap of cell indices with a position index per cell, so a
 * cell's key can be lowered in place (no duplicate entries, no node objects). Each entry's f and g sit beside
 * it, so comparisons read the heap's own memory instead of scattered cells.
 *
 * @internal
 */
export class CellHeap {
  /** Entries in use. */
  size = 0;
  private readonly cells: Int32Array;
  private readonly fs: Float64Array;
  private readonly gs: Float64Array;
  /** Slot of each cell while it is in the heap. */
  private readonly slot: Int32Array;

  constructor(capacity: number) {
    this.cells = new Int32Array(capacity);
    this.fs = new Float64Array(capacity);
    this.gs = new Float64Array(capacity);
    this.slot = new Int32Array(capacity);
  }

  push(c: number, f: number, g: number): void {
    this.up(this.size++, c, f, g);
  }

  /** Lowers the key of cell `c`, which must be in the heap. */
  decrease(c: number, f: number, g: number): void {
    this.up(this.slot[c]!, c, f, g);
  }

  /** Removes and returns the first cell (the heap must not be empty). */
  pop(): number {
    const top = this.cells[0]!;
    const last = --this.size;
    if (last > 0) this.down(this.cells[last]!, this.fs[last]!, this.gs[last]!);
    return top;
  }

  /**
   * Moves entry (c, f, g) up from slot i. Order: lower f first; on equal f the deeper node (larger g) first,
   * which ends searches sooner.
   */
  private up(i: number, c: number, f: number, g: number): void {
    const { cells, fs, gs, slot } = this;
    while (i > 0) {
      const p = (i - 1) >> 1;
      const pf = fs[p]!;
      if (pf < f || (pf === f && gs[p]! >= g)) break;
      const pc = cells[p]!;
      cells[i] = pc;
      fs[i] = pf;
      gs[i] = gs[p]!;
      slot[pc] = i;
      i = p;
    }
    cells[i] = c;
    fs[i] = f;
    gs[i] = g;
    slot[c] = i;
  }

  /** Sifts entry (c, f, g) down from the root. */
  private down(c: number, f: number, g: number): void {
    const { cells, fs, gs, slot } = this;
    const size = this.size;
    let i = 0;
    for (;;) {
      let k = 2 * i + 1;
      if (k >= size) break;
      let kf = fs[k]!;
      let kg = gs[k]!;
      if (k + 1 < size) {
        const rf = fs[k + 1]!;
        const rg = gs[k + 1]!;
        if (rf < kf || (rf === kf && rg > kg)) {
          k++;
          kf = rf;
          kg = rg;
        }
      }
      if (f < kf || (f === kf && g >= kg)) break;
      const kc = cells[k]!;
      cells[i] = kc;
      fs[i] = kf;
      gs[i] = kg;
      slot[kc] = i;
      i = k;
    }
    cells[i] = c;
    fs[i] = f;
    gs[i] = g;
    slot[c] = i;
  }
}
