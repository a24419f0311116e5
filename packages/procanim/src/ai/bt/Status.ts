/** The three results of ticking a behaviour-tree node. Plain numbers, so a tick allocates nothing. */
export const Status = {
  Success: 1,
  Failure: 2,
  /** Not finished: the node resumes on the next tick. */
  Running: 3,
} as const;
export type Status = (typeof Status)[keyof typeof Status];

/** `'SUCCESS' | 'FAILURE' | 'RUNNING'` for a status (`'IDLE'` for a node not ticked since it last finished). */
export function statusName(status: number): 'SUCCESS' | 'FAILURE' | 'RUNNING' | 'IDLE' {
  return status === Status.Success
    ? 'SUCCESS'
    : status === Status.Failure
      ? 'FAILURE'
      : status === Status.Running
        ? 'RUNNING'
        : 'IDLE';
}

/** Whether `v` is one of the three statuses (anything else returned by user code counts as failure). @internal */
export function isStatus(v: unknown): v is Status {
  return v === Status.Success || v === Status.Failure || v === Status.Running;
}
