/** Forward kinematics over a joint chain: the same values as the whole-skeleton pass for its joints, bit for bit. */
import { expect, test } from 'vitest';
import { createBuiltinClips } from '../../../src/assets/clips/index.ts';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { createClipLibrary, sampleClip } from '../../../src/core/clip/index.ts';
import { createPose } from '../../../src/core/pose/index.ts';
import { ancestorClosure, computeWorldTransforms, computeWorldTransformsOf } from '../../../src/core/skeleton/index.ts';

test('ancestorClosure holds the joints and every ancestor, ascending', () => {
  const sk = createBuiltinSkeleton();
  const foot = sk.humanoid.leftFoot!;
  const chain = Array.from(ancestorClosure(sk, [foot]));
  const expected: number[] = [];
  for (let j = foot; j >= 0; j = sk.parents[j]) expected.unshift(j);
  expect(chain).toEqual(expected);
  expect(chain.length).toBeLessThan(sk.parents.length / 4);
});

test('computeWorldTransformsOf matches computeWorldTransforms on the chain bit for bit, and leaves the rest', () => {
  const sk = createBuiltinSkeleton();
  const clips = createClipLibrary(createBuiltinClips(sk));
  const pose = createPose(sk);
  sampleClip(clips.bound('walk', sk)!, { time: 0.37 }, pose);
  const n = sk.parents.length;
  const fullT = new Float64Array(3 * n), fullR = new Float64Array(4 * n);
  computeWorldTransforms(sk, pose.t, pose.r, fullT, fullR);
  const h = sk.humanoid;
  const chain = ancestorClosure(sk, [h.leftToes ?? h.leftFoot!, h.rightFoot!]);
  const t = new Float64Array(3 * n).fill(7), r = new Float64Array(4 * n).fill(7);
  computeWorldTransformsOf(sk, chain, pose.t, pose.r, t, r);
  const inChain = new Set(chain);
  for (let j = 0; j < n; j++) {
    const got = [...t.subarray(3 * j, 3 * j + 3), ...r.subarray(4 * j, 4 * j + 4)];
    if (inChain.has(j)) expect(got).toEqual([...fullT.subarray(3 * j, 3 * j + 3), ...fullR.subarray(4 * j, 4 * j + 4)]);
    else expect(got).toEqual([7, 7, 7, 7, 7, 7, 7]);
  }
});
