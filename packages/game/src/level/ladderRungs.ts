/**
 * Where a ladder's rungs are, in metres from the ladder rectangle's top. The tile painter draws them here and
 * the player's rig puts hands and feet on them, so both read these numbers.
 */

/** The first rung's top, below the ladder's top. */
export const RUNG_FIRST = 0.3;
/** Distance from one rung's top to the next. */
export const RUNG_SPACING = 0.45;
/** A rung's thickness. */
export const RUNG_THICKNESS = 0.08;
