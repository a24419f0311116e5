/**
 * In-place ascending sort of the first `n` values of a Float64Array, allocating nothing (a `subarray().sort()`
 * would allocate a view per call). Quicksort with a median-of-three pivot, insertion sort below 16 values, and
 * recursion on the smaller side only, so the stack stays O(log n). NaN is not expected and not ordered.
 *
 * @example
 * const a = Float64Array.of(3, 1, 2, 9);
 * sortFloat64(a, 3); // a = [1, 2, 3, 9]
 */
export function sortFloat64(a: Float64Array, n: number): void {
  quicksort(a, 0, Math.min(n, a.length) - 1);
}

function quicksort(a: Float64Array, lo: number, hi: number): void {
  while (hi - lo >= 16) {
    const mid = (lo + hi) >> 1;
    // Median of three moved to a[mid], guarding against sorted and reversed input.
    if (a[mid]! < a[lo]!) swap(a, mid, lo);
    if (a[hi]! < a[lo]!) swap(a, hi, lo);
    if (a[hi]! < a[mid]!) swap(a, hi, mid);
    const pivot = a[mid]!;
    let i = lo;
    let j = hi;
    while (i <= j) {
      while (a[i]! < pivot) i++;
      while (a[j]! > pivot) j--;
      if (i <= j) {
        swap(a, i, j);
        i++;
        j--;
      }
    }
    if (j - lo < hi - i) {
      quicksort(a, lo, j);
      lo = i;
    } else {
      quicksort(a, i, hi);
      hi = j;
    }
  }
  for (let i = lo + 1; i <= hi; i++) {
    const v = a[i]!;
    let j = i - 1;
    while (j >= lo && a[j]! > v) {
      a[j + 1] = a[j]!;
      j--;
    }
    a[j + 1] = v;
  }
}

function swap(a: Float64Array, i: number, j: number): void {
  const t = a[i]!;
  a[i] = a[j]!;
  a[j] = t;
}
