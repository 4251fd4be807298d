/**
 * How close the blend's rotations come to the weighted geodesic (Karcher) mean: the default
 * normalized linear average against the bars of DESIGN.md section 3, and the accurate mode
 * (Gauss-Newton steps) against 0.01 degrees.
 *
 * Each trial: six unit quaternions, each a random centre rotated by an angle uniform in
 * [0, s] about a uniformly random axis, with weights uniform in (0, 1]; 1000 trials per s
 * from a fixed seed. The ground truth is computed in float64 by tests/helpers/geodesic-mean
 * (iterated until the update is under 1e-12 rad) from the inputs as the blend sees them,
 * i.e. after rounding to the Float32 pose arrays. The blend's output is itself Float32,
 * which puts a floor of a few 1e-6 degrees under every error measured here (seen: about
 * 4e-6 deg p99); all bars are far above it.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { blendPoses, createBlendLayout, createBlendScratch, createPose, type Pose } from '../../../src/core/pose/index.ts';
import { createSkeletonDef } from '../../../src/core/skeleton/index.ts';
import { geodesicMean } from '../../helpers/geodesic-mean.ts';
import { deg, mulQuat, quatAngleDeg, randomRotationUpTo, randomUnitQuat } from '../../helpers/quat.ts';
import { mulberry32, uniformPositive } from '../../helpers/rng.ts';
import { quantile } from '../../helpers/stats.ts';

const N_INPUTS = 6;
const N_TRIALS = 1000;
/** Smallest accurateSteps in 2..5 that meets the 0.01-degree bar at every spread up to 90. */
const ACCURATE_STEPS = 2;

const skeleton = createSkeletonDef([{ name: 'joint', parent: null, t: [0, 0, 0] }]);

interface Trial {
  inputs: Pose[];
  weights: number[];
  mean: Float64Array;
}

/** The trials for spread sDeg, drawn from a seed of their own. */
function makeTrials(sDeg: number): Trial[] {
  const rng = mulberry32(0x5eed0000 + sDeg);
  const trials: Trial[] = [];
  const centre = new Float64Array(4), delta = new Float64Array(4), q = new Float64Array(4);
  for (let t = 0; t < N_TRIALS; t++) {
    randomUnitQuat(rng, centre);
    const inputs: Pose[] = [];
    const weights: number[] = [];
    const rounded = new Float64Array(4 * N_INPUTS);
    for (let i = 0; i < N_INPUTS; i++) {
      randomRotationUpTo(rng, deg(sDeg), delta);
      mulQuat(centre, 0, delta, 0, q);
      const pose = createPose(skeleton);
      pose.r.set(q);
      pose.has[0] = 1;
      inputs.push(pose);
      weights.push(uniformPositive(rng));
      for (let k = 0; k < 4; k++) rounded[4 * i + k] = pose.r[k];
    }
    trials.push({ inputs, weights, mean: geodesicMean(rounded, weights) });
  }
  return trials;
}

/** The p99 over trials of the angle (degrees) between the blend and the geodesic mean. */
function p99ErrorDeg(trials: readonly Trial[], accurateSteps: number): number {
  const masks = Array.from({ length: N_INPUTS }, () => new Uint8Array([1]));
  const layout = createBlendLayout(masks, masks.map(() => false), accurateSteps);
  const scratch = createBlendScratch(1);
  const out = createPose(skeleton);
  const errors: number[] = [];
  for (const trial of trials) {
    blendPoses(out, trial.inputs, trial.weights, layout, scratch, skeleton, false);
    errors.push(quatAngleDeg(out.r, 0, trial.mean, 0));
  }
  return quantile(errors, 0.99);
}

const trialsBySpread = new Map<number, Trial[]>();
function trialsFor(sDeg: number): Trial[] {
  let trials = trialsBySpread.get(sDeg);
  if (!trials) {
    trials = makeTrials(sDeg);
    trialsBySpread.set(sDeg, trials);
  }
  return trials;
}

const measured: Record<string, string> = {};

afterAll(() => {
  console.log(`[accuracy] p99 error vs geodesic mean, degrees: ${JSON.stringify(measured)}`);
});

describe('blend accuracy against the weighted geodesic mean (6 inputs, 1000 trials)', () => {
  it('the test trials are what they claim: inputs spread about a centre and weights in (0, 1]', () => {
    for (const sDeg of [15, 90]) {
      for (const trial of trialsFor(sDeg).slice(0, 50)) {
        for (let i = 0; i < N_INPUTS; i++) {
          expect(trial.weights[i]).toBeGreaterThan(0);
          expect(trial.weights[i]).toBeLessThanOrEqual(1);
          // two inputs lie within 2 s of each other, and the mean within s of some input
          expect(quatAngleDeg(trial.inputs[i].r, 0, trial.inputs[0].r, 0)).toBeLessThan(2 * sDeg + 1e-3);
        }
        let nearest = Infinity;
        for (const p of trial.inputs) nearest = Math.min(nearest, quatAngleDeg(p.r, 0, trial.mean, 0));
        expect(nearest).toBeLessThan(sDeg + 1e-3);
      }
    }
  });

  it.each([
    [15, 0.02],
    [30, 0.15],
    [60, 1.2],
    [90, 5],
  ])('the default blend (accurateSteps 0) is within the bar at spread %i degrees: p99 under %f degrees', (sDeg, barDeg) => {
    const p99 = p99ErrorDeg(trialsFor(sDeg), 0);
    measured[`default s=${sDeg}`] = p99.toExponential(3);
    expect(p99).toBeLessThan(barDeg);
  });

  it.each([15, 30, 45, 60, 75, 90])(
    `the accurate mode with accurateSteps = ${ACCURATE_STEPS} (the smallest of 2..5 that passes) is within 0.01 degrees (p99) at spread %i degrees`,
    (sDeg) => {
      const p99 = p99ErrorDeg(trialsFor(sDeg), ACCURATE_STEPS);
      measured[`accurate(${ACCURATE_STEPS}) s=${sDeg}`] = p99.toExponential(3);
      expect(p99).toBeLessThan(0.01);
    },
  );

  it('the accurate mode is more accurate than the default at every spread', () => {
    for (const sDeg of [15, 30, 60, 90]) {
      expect(p99ErrorDeg(trialsFor(sDeg), ACCURATE_STEPS)).toBeLessThan(p99ErrorDeg(trialsFor(sDeg), 0));
    }
  });
});
