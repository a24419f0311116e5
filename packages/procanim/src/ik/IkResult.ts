/**
 * What a solve reports. Solvers write into a caller-owned object (by default the chain's own `result`), so a
 * solve allocates nothing.
 */
export interface IkResult {
  /** `false` when the solve was refused (a NaN or infinite target): the pose was left unchanged. */
  solved: boolean;
  /** The effector ended within `tolerance` of the target. */
  reached: boolean;
  /** Distance from the effector to the target after the solve (`Infinity` when not solved). */
  error: number;
  /** Solver iterations used (1 for the analytic two-bone solve, 0 when nothing had to move). */
  iterations: number;
}

/** Creates a result object to reuse across solves. */
export function createIkResult(): IkResult {
  return { solved: false, reached: false, error: Number.POSITIVE_INFINITY, iterations: 0 };
}

/** @internal Fills `out` and returns it. */
export function writeResult(
  out: IkResult,
  solved: boolean,
  reached: boolean,
  error: number,
  iterations: number,
): IkResult {
  out.solved = solved;
  out.reached = reached;
  out.error = error;
  out.iterations = iterations;
  return out;
}
