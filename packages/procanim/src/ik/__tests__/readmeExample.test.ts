import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { frames, knee, mirroredKnee, step, tailReached } from './readmeExample';

const here = dirname(fileURLToPath(import.meta.url));

describe('the README inverse kinematics example', () => {
  it('is this file, word for word', () => {
    const readme = readFileSync(resolve(here, '../../../../../README.md'), 'utf8');
    const section = readme.slice(readme.indexOf('### Inverse kinematics'));
    const block = /```ts\n([\s\S]*?)```/.exec(section)?.[1];
    expect(block).toBe(readFileSync(resolve(here, 'readmeExample.ts'), 'utf8'));
  });

  it('runs: the leg reaches, the mirrored knee is the mirror image, the tail follows within its limits', () => {
    expect(step.reached).toBe(true);
    // y-down, base pointing down, knee limit ≥ 0: the knee sits forward (+x) of the hip→foot line.
    expect(knee.x).toBeGreaterThan(0.2 * (knee.y / 0.8));
    expect(mirroredKnee.x).toBeCloseTo(-knee.x, 12);
    expect(mirroredKnee.y).toBeCloseTo(knee.y, 12);
    expect(tailReached).toBe(true);
    for (const it of frames.slice(1)) expect(it).toBeLessThanOrEqual(3);
  });
});
