import { Chain, solveFabrik, solveTwoBone } from 'procanim';

// A leg facing right on a y-down screen: base angle π/2 points down, and the knee only bends the shin back
// (toward larger angles), so the knee points forward.
const leg = new Chain({
  root: { x: 0, y: 0 },
  lengths: [0.45, 0.45],
  baseAngle: Math.PI / 2,
  limits: [
    { min: -1.2, max: 1.2 },
    { min: 0, max: 2.6 },
  ],
});
const legOptions = { softness: 0.05 }; // options objects are made once and reused: a solve allocates nothing
export const step = solveTwoBone(leg, { x: 0.2, y: 0.8 }, legOptions); // { solved, reached, error, iterations }
export const knee = leg.position(1); // { x, y } (pass an `out` object in a frame loop)

// The character turns round: the same rig mirrored, and every solve the mirror image of facing right.
leg.setMirrored(true);
solveTwoBone(leg, { x: -0.2, y: 0.8 }, legOptions);
export const mirroredKnee = leg.position(1); // ≈ { x: -knee.x, y: knee.y }

// A tail of six bones, each joint within ±0.6 rad of its parent, solved every frame from the last pose.
const tail = new Chain({
  root: { x: 0, y: 0 },
  lengths: [0.2, 0.2, 0.2, 0.2, 0.2, 0.2],
  limits: Array.from({ length: 6 }, () => ({ min: -0.6, max: 0.6 })),
});
const target = { x: 0.5, y: 0.6 };
const tailOptions = { iterations: 10, tolerance: 0.001 };
export const frames: number[] = [];
for (let frame = 0; frame < 5; frame++) {
  target.x += 0.01; // the target drifts; warm starts take one to three iterations
  frames.push(solveFabrik(tail, target, tailOptions).iterations);
}
export const tailReached = tail.result.reached && tail.withinLimits();
