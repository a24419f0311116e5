/**
 * The player's body plan in metres (y down), measured from the body centre of the {@link PlayerController}'s
 * capsule (1.5 m tall, soles 0.75 m below the centre). One place for every length, so the logic, the drawing
 * and the tests agree.
 */

/** Thigh and shin, hip to ankle. Reach 0.68 m. */
export const THIGH = 0.34;
export const SHIN = 0.34;
/** Upper arm and forearm, shoulder to wrist. Reach 0.5 m. */
export const UPPER_ARM = 0.26;
export const FOREARM = 0.24;
/** Ankle above the sole, m: the leg's IK goal is the ground point raised by this. */
export const ANKLE_HEIGHT = 0.045;
/** Hip above the soles when standing, m (knees a little soft: 0.66 of the leg's 0.68 reach). */
export const HIP_HEIGHT = 0.66 + ANKLE_HEIGHT;
/** Pelvis to shoulders along the torso. */
export const TORSO = 0.4;
/** Pelvis to the base of the skull along the torso. */
export const NECK = 0.47;
/** Pelvis to the centre of the head along the torso. */
export const HEAD_CENTRE = 0.6;
export const HEAD_RADIUS = 0.105;
/** The most the pelvis comes down (the bob) to keep planted feet in reach, m. */
export const MAX_BOB = 0.1;
/** Horizontal spread of the feet under the hips when standing, either side of the pelvis, m. */
export const STANCE = 0.07;
/** The far shoulder sits this much behind the near one (depth cue), m. */
export const SHOULDER_DEPTH = 0.035;

/** Flashlight: the near hand holds it this far behind the lens; the far hand this far behind the near one. */
export const LAMP_LENGTH = 0.13;
export const LAMP_GRIP_GAP = 0.07;
/** Distance from the near shoulder to the near hand while aiming (the elbow stays a little bent). */
export const AIM_REACH = 0.42;
