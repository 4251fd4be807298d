import { describe, expect, it } from 'vitest';
import { createPose } from '../../../src/core/pose/index.ts';
import { blendOnce, fullMask, makeChain, makePose, maskOf, setRotation, setTranslation } from '../../helpers/pose-fixtures.ts';
import { axisAngleQuat, deg, mulQuat, quatAngleDeg } from '../../helpers/quat.ts';

/** A rest rotation that is not the identity, so rest^-1 matters. */
const REST_R = axisAngleQuat(1, 0, 0, deg(30));
const chain = makeChain({ n: 2, restR: [REST_R[0], REST_R[1], REST_R[2], REST_R[3]] });
const OFFSET = [0.1, 0, -0.2];
const DELTA = axisAngleQuat(0, 1, 0, deg(40));

/** The additive input: joint 1 at rest * DELTA and rest.t + OFFSET. */
function makeAdditive() {
  const pose = createPose(chain);
  setRotation(pose, 1, mulQuat(chain.restR, 4, DELTA, 0));
  setTranslation(pose, 1, [chain.restT[3] + OFFSET[0], chain.restT[4] + OFFSET[1], chain.restT[5] + OFFSET[2]]);
  pose.has[1] = 1;
  return pose;
}

const base = makePose(chain, { seed: 51 });
const additive = makeAdditive();
const masks = [fullMask(2), maskOf(2, [1])];
const flags = [false, true];

function tDiff(a: ArrayLike<number>, ao: number, b: readonly number[]): number {
  return Math.max(Math.abs(a[ao] - b[0]), Math.abs(a[ao + 1] - b[1]), Math.abs(a[ao + 2] - b[2]));
}

function baseT(j: number, scale: number): number[] {
  return [0, 1, 2].map((a) => base.t[3 * j + a] + scale * OFFSET[a]);
}

describe('blendPoses: additive inputs', () => {
  it('at weight 1 adds rest^-1 * q on top of the base, and the whole translation offset', () => {
    const out = blendOnce(chain, [base, additive], [0.6, 1], masks, { additive: flags });
    expect(quatAngleDeg(out.r, 4, mulQuat(base.r, 4, DELTA, 0), 0)).toBeLessThan(1e-4);
    expect(tDiff(out.t, 3, baseT(1, 1))).toBeLessThan(1e-6);
  });

  it('at weight 0.5 adds half the angle about the same axis, and half the offset', () => {
    const out = blendOnce(chain, [base, additive], [0.6, 0.5], masks, { additive: flags });
    const half = axisAngleQuat(0, 1, 0, deg(20));
    expect(quatAngleDeg(out.r, 4, mulQuat(base.r, 4, half, 0), 0)).toBeLessThan(1e-4);
    expect(Math.abs(quatAngleDeg(out.r, 4, base.r, 4) - 20)).toBeLessThan(1e-4);
    expect(tDiff(out.t, 3, baseT(1, 0.5))).toBeLessThan(1e-6);
  });

  it('at weight 0 changes nothing', () => {
    const out = blendOnce(chain, [base, additive], [0.6, 0], masks, { additive: flags });
    expect(quatAngleDeg(out.r, 4, base.r, 4)).toBeLessThan(1e-4);
    expect(tDiff(out.t, 3, baseT(1, 0))).toBeLessThan(1e-6);
  });

  it('a weight above 1 counts as 1', () => {
    const out = blendOnce(chain, [base, additive], [0.6, 7], masks, { additive: flags });
    expect(quatAngleDeg(out.r, 4, mulQuat(base.r, 4, DELTA, 0), 0)).toBeLessThan(1e-4);
  });

  it('leaves the joints it does not own alone', () => {
    const out = blendOnce(chain, [base, additive], [0.6, 1], masks, { additive: flags });
    expect(quatAngleDeg(out.r, 0, base.r, 0)).toBeLessThan(1e-4);
    expect(tDiff(out.t, 0, baseT(0, 0))).toBeLessThan(1e-6);
  });

  it('does not take part in the normalization of the other inputs', () => {
    const other = makePose(chain, { seed: 52 });
    const withAdd = blendOnce(chain, [base, additive, other], [0.3, 0.001, 0.3], [...masks, fullMask(2)], { additive: [false, true, false] });
    const without = blendOnce(chain, [base, other], [0.3, 0.3], [fullMask(2), fullMask(2)]);
    expect(quatAngleDeg(withAdd.r, 0, without.r, 0)).toBeLessThan(1e-4);
    const expectedAdd = mulQuat(without.r, 4, axisAngleQuat(0, 1, 0, deg(0.04)), 0);
    expect(quatAngleDeg(withAdd.r, 4, expectedAdd, 0)).toBeLessThan(1e-4);
  });

  it('on a joint that only it owns, adds onto the rest pose, the same on every frame', () => {
    const out = createPose(chain);
    const onlyRoot = [maskOf(2, [0]), maskOf(2, [1])];
    const expectedR = mulQuat(chain.restR, 4, DELTA, 0);
    const expectedT = [0, 1, 2].map((a) => chain.restT[3 + a] + OFFSET[a]);
    for (let frame = 0; frame < 3; frame++) {
      blendOnce(chain, [base, additive], [0.6, 1], onlyRoot, { additive: flags, out, refValid: frame > 0 });
      expect(quatAngleDeg(out.r, 4, expectedR, 0)).toBeLessThan(1e-4);
      expect(tDiff(out.t, 3, expectedT)).toBeLessThan(1e-6);
    }
  });
});

describe('the additive power', () => {
  it('scaling an additive rotation by its weight stays within 0.05 degrees of the exact slerp from the identity', () => {
    const chain = makeChain({ n: 1 });
    let worst = 0;
    for (let angleDeg = 0; angleDeg <= 170; angleDeg += 5) {
      for (let w = 0; w <= 1.0001; w += 0.05) {
        const base = makePose(chain, { maxAngleDeg: 0 });
        const add = makePose(chain, { maxAngleDeg: 0 });
        const half = (angleDeg * Math.PI) / 360;
        const axis = [0.48, -0.6, 0.64];
        add.r.set([axis[0] * Math.sin(half), axis[1] * Math.sin(half), axis[2] * Math.sin(half), Math.cos(half)], 0);
        const out = blendOnce(chain, [base, add], [1, w], [fullMask(1), fullMask(1)], { additive: [false, true] });
        const exactHalf = half * w;
        const exact = new Float64Array([axis[0] * Math.sin(exactHalf), axis[1] * Math.sin(exactHalf), axis[2] * Math.sin(exactHalf), Math.cos(exactHalf)]);
        worst = Math.max(worst, quatAngleDeg(out.r, 0, exact, 0));
      }
    }
    expect(worst).toBeLessThan(0.05);
  });
});
