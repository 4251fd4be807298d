import { describe, expect, it } from 'vitest';
import { createPose } from '../../../src/core/pose/index.ts';
import { createReferenceHumanoid, namedMask, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { blendOnce, fullMask, makeChain, makePose, maskOf, rotationOf, setRotation, setTranslation } from '../../helpers/pose-fixtures.ts';
import { axisAngleQuat, deg, quatAngleDeg } from '../../helpers/quat.ts';
import { mulberry32 } from '../../helpers/rng.ts';

/** Float32 storage: a blended translation is exact to about 1e-7 relative. */
const T_TOL = 1e-6;

function tDiff(a: ArrayLike<number>, ao: number, b: readonly number[]): number {
  return Math.max(Math.abs(a[ao] - b[0]), Math.abs(a[ao + 1] - b[1]), Math.abs(a[ao + 2] - b[2]));
}

/** A pose of `skeleton` with joint j at translation t and rotation q for every listed joint. */
function poseWith(skeleton: SkeletonDef, joints: readonly number[], t: readonly number[], q: ArrayLike<number>) {
  const pose = createPose(skeleton);
  for (const j of joints) {
    setTranslation(pose, j, t);
    setRotation(pose, j, q);
    pose.has[j] = 1;
  }
  return pose;
}

describe('blendPoses: weights are normalized over the inputs that own each joint', () => {
  const skel = makeChain({ n: 1 });
  const a = poseWith(skel, [0], [0, 0, 0], [0, 0, 0, 1]);
  const b = poseWith(skel, [0], [1, 2, 3], [0, 0, 0, 1]);
  const masks = [fullMask(1), fullMask(1)];

  it.each([[0.2, 0.2], [0.9, 0.9], [1, 1], [3, 3]])('equal weights %f and %f give the midpoint', (wa, wb) => {
    const out = blendOnce(skel, [a, b], [wa, wb], masks);
    expect(tDiff(out.t, 0, [0.5, 1, 1.5])).toBeLessThan(T_TOL);
  });

  it('weights 0.3 and 0.1 give three quarters of the way toward the first', () => {
    const out = blendOnce(skel, [a, b], [0.3, 0.1], masks);
    expect(tDiff(out.t, 0, [0.25, 0.5, 0.75])).toBeLessThan(T_TOL);
  });

  it('an input that lacks a joint does not dilute the others on that joint', () => {
    const chain = makeChain({ n: 2 });
    const angles = [deg(10), deg(40), deg(70)];
    const ts = [[0, 0, 0], [1, 0, 0], [0, 1, 0]];
    const inputs = [0, 1, 2].map((i) => poseWith(chain, [0, 1], ts[i], axisAngleQuat(0, 0, 1, angles[i])));
    const w = [0.5, 0.3, 0.25];
    // input 1 lacks joint 0
    const out = blendOnce(chain, inputs, w, [fullMask(2), maskOf(2, [1]), fullMask(2)]);
    // joint 0: over inputs 0 and 2 only; joint 1: over all three
    expect(tDiff(out.t, 0, [0, 0.25 / 0.75, 0])).toBeLessThan(T_TOL);
    expect(tDiff(out.t, 3, [0.3 / 1.05, 0.25 / 1.05, 0])).toBeLessThan(T_TOL);
    // rotations about one axis: the normalized sum has angle 2 atan2(sum w sin, sum w cos)
    const expectAngle = (owners: number[]) => {
      let s = 0, c = 0;
      for (const i of owners) { s += w[i] * Math.sin(angles[i] / 2); c += w[i] * Math.cos(angles[i] / 2); }
      return axisAngleQuat(0, 0, 1, 2 * Math.atan2(s, c));
    };
    expect(quatAngleDeg(out.r, 0, expectAngle([0, 2]), 0)).toBeLessThan(1e-4);
    expect(quatAngleDeg(out.r, 4, expectAngle([0, 1, 2]), 0)).toBeLessThan(1e-4);
  });

  it('positions are the weighted mean of the owners, for random weights and translations', () => {
    const chain = makeChain({ n: 4 });
    const rng = mulberry32(41);
    const inputs = [1, 2, 3].map((seed) => makePose(chain, { seed, translationJitter: 2 }));
    for (let trial = 0; trial < 20; trial++) {
      const w = [rng(), rng(), rng()];
      const out = blendOnce(chain, inputs, w, inputs.map(() => fullMask(4)));
      const sum = w[0] + w[1] + w[2];
      for (let k = 0; k < 12; k++) {
        const mean = (w[0] * inputs[0].t[k] + w[1] * inputs[1].t[k] + w[2] * inputs[2].t[k]) / sum;
        expect(Math.abs(out.t[k] - mean)).toBeLessThan(T_TOL * 4);
      }
    }
  });

  it('a joint owned by one input comes whole from it', () => {
    const chain = makeChain({ n: 3 });
    const a = makePose(chain, { seed: 5, mask: maskOf(3, [0, 1]) });
    const b = makePose(chain, { seed: 6, mask: maskOf(3, [0, 2]) });
    const out = blendOnce(chain, [a, b], [0.013, 0.7], [a.has, b.has]);
    expect(Array.from(out.t.subarray(3, 6))).toEqual(Array.from(a.t.subarray(3, 6)));
    expect(Array.from(out.t.subarray(6, 9))).toEqual(Array.from(b.t.subarray(6, 9)));
    // renormalizing a Float32 unit quaternion may move its last bit, not more
    for (let k = 0; k < 4; k++) {
      expect(Math.abs(out.r[4 + k] - a.r[4 + k])).toBeLessThan(1.2e-7);
      expect(Math.abs(out.r[8 + k] - b.r[8 + k])).toBeLessThan(1.2e-7);
    }
  });
});

describe('blendPoses: rotations', () => {
  const skel = makeChain({ n: 1 });

  it('antipodal quaternions of the same rotation (q and -q) average to that rotation', () => {
    const q = axisAngleQuat(0.6, 0, 0.8, deg(120));
    const negQ = Float64Array.from(q, (x) => -x);
    for (const w of [[0.5, 0.5], [0.3, 0.7], [0.999, 0.001]]) {
      for (const [first, second] of [[q, negQ], [negQ, q]]) {
        const out = blendOnce(skel, [poseWith(skel, [0], [0, 0, 0], first), poseWith(skel, [0], [0, 0, 0], second)], w, [fullMask(1), fullMask(1)]);
        expect(quatAngleDeg(out.r, 0, q, 0)).toBeLessThan(1e-4);
      }
    }
  });

  it('the hemisphere reference is the previous output when refValid is true, else the first owner', () => {
    // q1 and q2 are 200 degrees apart the long way, 160 the short way; dot(q1, q2) < 0
    const q1 = axisAngleQuat(0, 0, 1, deg(100));
    const q2 = axisAngleQuat(0, 0, 1, deg(-100));
    const inputs = [poseWith(skel, [0], [0, 0, 0], q1), poseWith(skel, [0], [0, 0, 0], q2)];
    const masks = [fullMask(1), fullMask(1)];
    // reference q1: q2 is flipped, the blend goes the short way, through 180 degrees
    const fromFirst = blendOnce(skel, inputs, [0.5, 0.5], masks);
    expect(quatAngleDeg(fromFirst.r, 0, axisAngleQuat(0, 0, 1, Math.PI), 0)).toBeLessThan(1e-4);
    // reference = the previous output, the identity: both lie in its hemisphere, no flip
    const prev = createPose(skel);
    const fromPrevious = blendOnce(skel, inputs, [0.5, 0.5], masks, { out: prev, refValid: true });
    expect(quatAngleDeg(fromPrevious.r, 0, [0, 0, 0, 1], 0)).toBeLessThan(1e-4);
    // and refValid false ignores whatever the output held before
    const ignored = blendOnce(skel, inputs, [0.5, 0.5], masks, { out: createPose(skel), refValid: false });
    expect(quatAngleDeg(ignored.r, 0, axisAngleQuat(0, 0, 1, Math.PI), 0)).toBeLessThan(1e-4);
  });
});

describe('blendPoses: guards', () => {
  const chain = makeChain({ n: 4 });
  const a = makePose(chain, { seed: 7, mask: maskOf(4, [0]) });
  const b = makePose(chain, { seed: 8, mask: maskOf(4, [0, 1]) });
  const c = makePose(chain, { seed: 9, mask: maskOf(4, [1, 2]) });
  const masks = [a.has, b.has, c.has];

  it.each([[[0, 0, 0]], [[NaN, NaN, NaN]], [[-1, 0, -0.5]], [[Infinity, 0, 0]]])(
    'weights %j give each joint its first owning input',
    (w) => {
      const out = blendOnce(chain, [a, b, c], w, masks);
      expect(Array.from(rotationOf(out, 0))).toEqual(Array.from(rotationOf(a, 0)));
      expect(Array.from(out.t.subarray(0, 3))).toEqual(Array.from(a.t.subarray(0, 3)));
      expect(Array.from(rotationOf(out, 1))).toEqual(Array.from(rotationOf(b, 1)));
      expect(Array.from(rotationOf(out, 2))).toEqual(Array.from(rotationOf(c, 2)));
      expect(Array.from(out.t.subarray(6, 9))).toEqual(Array.from(c.t.subarray(6, 9)));
    },
  );

  it('a joint that no input owns keeps the rest pose, blend after blend', () => {
    const out = createPose(chain);
    blendOnce(chain, [a, b, c], [0.2, 0.5, 0.3], masks, { out });
    blendOnce(chain, [c, b, a], [0.6, 0, 0.3], [c.has, b.has, a.has], { out, refValid: true });
    expect(Array.from(out.t.subarray(9, 12))).toEqual(Array.from(chain.restT.subarray(9, 12)));
    expect(Array.from(rotationOf(out, 3))).toEqual(Array.from(chain.restR.subarray(12, 16)));
    expect(quatAngleDeg(out.r, 4, b.r, 4)).toBeGreaterThan(1); // the owned joints did change
  });

  it('a zero weight on one input leaves it out while the others still blend', () => {
    const out = blendOnce(chain, [a, b, c], [0, 0.4, 0], masks);
    expect(quatAngleDeg(out.r, 0, b.r, 0)).toBeLessThan(1e-4);
    expect(quatAngleDeg(out.r, 4, b.r, 4)).toBeLessThan(1e-4);
  });
});

describe('blendPoses: the paper\'s Figure 3 blend (locomotion, sit, gesture)', () => {
  const skel = createReferenceHumanoid();
  const n = skel.parents.length;
  const h = skel.humanoid;
  const E = 0.001;

  /** A pose with small seeded variation everywhere and the given bends (axis, degrees). */
  function stylized(seed: number, bends: Record<string, [number, number, number, number]>, hipsDrop: number) {
    const pose = makePose(skel, { seed, maxAngleDeg: 25, translationJitter: 0.02 });
    for (const [bone, [x, y, z, angle]] of Object.entries(bends)) {
      setRotation(pose, (h as Record<string, number>)[bone], axisAngleQuat(x, y, z, deg(angle)));
    }
    pose.t[3 * h.hips! + 1] -= hipsDrop;
    return pose;
  }
  const locomotion = stylized(301, { leftUpperLeg: [1, 0, 0, 25], rightUpperLeg: [1, 0, 0, -25], leftUpperArm: [0, 0, 1, -70], rightUpperArm: [0, 0, 1, 70] }, 0);
  const sit = stylized(302, { leftUpperLeg: [1, 0, 0, -90], rightUpperLeg: [1, 0, 0, -90], leftLowerLeg: [1, 0, 0, 90], rightLowerLeg: [1, 0, 0, 90] }, 0.45);
  const gesture = stylized(303, { rightUpperArm: [0, 0, 1, -10], rightLowerArm: [0, 1, 0, 60], head: [1, 0, 0, 15] }, 0);
  const upper = namedMask(skel, 'upperBody');
  const masks = [fullMask(n), fullMask(n), upper];
  const weights = (ws: number, wg: number) => [(1 - ws) * (1 - wg), ws * (1 - wg), wg];

  it('the fixture poses differ by more than the tolerance at every joint', () => {
    for (let j = 0; j < n; j++) {
      expect(quatAngleDeg(sit.r, 4 * j, locomotion.r, 4 * j)).toBeGreaterThan(2);
      if (upper[j] === 1) expect(quatAngleDeg(gesture.r, 4 * j, locomotion.r, 4 * j)).toBeGreaterThan(2);
      if (upper[j] === 1) expect(quatAngleDeg(gesture.r, 4 * j, sit.r, 4 * j)).toBeGreaterThan(2);
    }
    expect(upper[h.hips!]).toBe(0);
    expect(upper[h.leftUpperLeg!]).toBe(0);
  });

  it.each([
    ['sit', 1 - E],
    ['locomotion', E],
  ])('with wg = 1 - e the upper body follows the gesture and the legs and hips follow %s', (name, ws) => {
    const follow = name === 'sit' ? sit : locomotion;
    const out = blendOnce(skel, [locomotion, sit, gesture], weights(ws, 1 - E), masks);
    for (let j = 0; j < n; j++) {
      const target = upper[j] === 1 ? gesture : follow;
      expect(quatAngleDeg(out.r, 4 * j, target.r, 4 * j)).toBeLessThan(0.5);
    }
    const hips = 3 * h.hips!;
    expect(tDiff(out.t, hips, Array.from(follow.t.subarray(hips, hips + 3)))).toBeLessThan(1e-3);
  });

  it('with wg = e the gesture is gone and the whole body follows sit at ws = 1 - e', () => {
    const out = blendOnce(skel, [locomotion, sit, gesture], weights(1 - E, E), masks);
    for (let j = 0; j < n; j++) expect(quatAngleDeg(out.r, 4 * j, sit.r, 4 * j)).toBeLessThan(0.5);
  });
});
