import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { blendPoses, createBlendLayout, createBlendScratch, createPose, isPoseFinite, type Pose } from '../../../src/core/pose/index.ts';
import { makeChain, makePose } from '../../helpers/pose-fixtures.ts';
import { quatLength } from '../../helpers/quat.ts';
import { mulberry32 } from '../../helpers/rng.ts';

const N_JOINTS = 6;
const MAX_INPUTS = 4;
const chain = makeChain({ n: N_JOINTS, restR: [0, Math.sin(0.3), 0, Math.cos(0.3)] });

/** A random pose: any rotation (either sign), translations up to a metre off rest. */
function randomPose(seed: number): Pose {
  const pose = makePose(chain, { seed, maxAngleDeg: 180, translationJitter: 1 });
  const rng = mulberry32(seed ^ 0x9e3779b9);
  for (let j = 0; j < N_JOINTS; j++) {
    if (rng() < 0.5) for (let k = 0; k < 4; k++) pose.r[4 * j + k] = -pose.r[4 * j + k];
  }
  return pose;
}

const weight = fc.oneof(fc.constantFrom(0), fc.double({ min: 0, max: 1, noNaN: true }), fc.constantFrom(1));
const input = fc.record({
  seed: fc.integer({ min: 0, max: 2 ** 31 - 1 }),
  mask: fc.array(fc.boolean(), { minLength: N_JOINTS, maxLength: N_JOINTS }),
  additive: fc.boolean(),
  w: weight,
});
const scenario = fc.record({
  inputs: fc.array(input, { minLength: 1, maxLength: MAX_INPUTS }),
  accurateSteps: fc.integer({ min: 0, max: 3 }),
  frames: fc.integer({ min: 1, max: 3 }),
});

describe('blendPoses: property', () => {
  it('for any weights in [0, 1], masks and poses, no NaN leaves a blend and every output quaternion is unit length', () => {
    fc.assert(
      fc.property(scenario, ({ inputs, accurateSteps, frames }) => {
        const masks = inputs.map((i) => Uint8Array.from(i.mask, (b) => (b ? 1 : 0)));
        const layout = createBlendLayout(masks, inputs.map((i) => i.additive), accurateSteps);
        const poses = inputs.map((i) => randomPose(i.seed));
        const weights = inputs.map((i) => i.w);
        const out = createPose(chain);
        const scratch = createBlendScratch(N_JOINTS);
        // later frames use the previous output as the hemisphere reference
        for (let f = 0; f < frames; f++) {
          blendPoses(out, poses, weights, layout, scratch, chain, f > 0);
          expect(isPoseFinite(out)).toBe(true);
          for (let j = 0; j < N_JOINTS; j++) expect(Math.abs(quatLength(out.r, 4 * j) - 1)).toBeLessThan(1e-5);
        }
      }),
      { seed: 20140401, numRuns: 300 },
    );
  });
});
