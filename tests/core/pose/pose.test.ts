import { describe, expect, it } from 'vitest';
import {
  copyPose, copyPoseJoints, copyPoseMasked, createPose, isPoseFinite, setRestPose,
} from '../../../src/core/pose/index.ts';
import { createReferenceHumanoid, maskFromList, maskJointList } from '../../../src/core/skeleton/index.ts';
import { makeChain, makePose, maskOf } from '../../helpers/pose-fixtures.ts';
import { axisAngleQuat } from '../../helpers/quat.ts';

const rest = axisAngleQuat(0, 0, 1, 0.4);
const chain = makeChain({ n: 4, restR: [rest[0], rest[1], rest[2], rest[3]] });

describe('createPose', () => {
  it('holds the rest pose of every joint and owns none', () => {
    const pose = createPose(chain);
    expect(pose.nJoints).toBe(4);
    expect(Array.from(pose.t)).toEqual(Array.from(chain.restT));
    expect(Array.from(pose.r)).toEqual(Array.from(chain.restR));
    expect(Array.from(pose.has)).toEqual([0, 0, 0, 0]);
    expect(pose.channels.length).toBe(0);
  });

  it('holds the reference humanoid\'s rest at all 32 joints, 28 bytes of transform each', () => {
    const skel = createReferenceHumanoid();
    const pose = createPose(skel, 3);
    expect(pose.nJoints).toBe(32);
    expect(pose.t.byteLength + pose.r.byteLength).toBe(28 * 32);
    expect(Array.from(pose.t)).toEqual(Array.from(skel.restT));
    expect(pose.channels.length).toBe(3);
    expect(pose.hasChannel.length).toBe(3);
  });

  it('does not share buffers with the skeleton', () => {
    const pose = createPose(chain);
    pose.t[0] = 42;
    pose.r[0] = 42;
    expect(chain.restT[0]).not.toBe(42);
    expect(chain.restR[0]).not.toBe(42);
  });

  it('writes into given storage views and rejects storage of the wrong size', () => {
    const arena = new ArrayBuffer(4 * (3 * 4 + 4 * 4) + 4);
    const t = new Float32Array(arena, 0, 12);
    const r = new Float32Array(arena, 48, 16);
    const has = new Uint8Array(arena, 112, 4);
    const pose = createPose(chain, 0, { t, r, has });
    expect(pose.t).toBe(t);
    expect(Array.from(r)).toEqual(Array.from(chain.restR));
    expect(() => createPose(chain, 0, { t: new Float32Array(3), r, has })).toThrow(/\[pose\]/);
  });

  it('setRestPose puts a moved pose back at rest', () => {
    const pose = makePose(chain, { seed: 3 });
    expect(Array.from(pose.r)).not.toEqual(Array.from(chain.restR));
    setRestPose(pose, chain);
    expect(Array.from(pose.r)).toEqual(Array.from(chain.restR));
    expect(Array.from(pose.t)).toEqual(Array.from(chain.restT));
  });
});

describe('pose copies', () => {
  const src = makePose(chain, { seed: 4, mask: maskOf(4, [0, 2, 3]) });

  it('copyPoseMasked copies only the masked joints, with their flags', () => {
    const out = makePose(chain, { seed: 5, mask: maskOf(4, [1]) });
    const before = { t: out.t.slice(), r: out.r.slice() };
    copyPoseMasked(out, src, maskOf(4, [1, 2]));
    // joint 2 from src, owned there
    expect(Array.from(out.t.subarray(6, 9))).toEqual(Array.from(src.t.subarray(6, 9)));
    expect(Array.from(out.r.subarray(8, 12))).toEqual(Array.from(src.r.subarray(8, 12)));
    expect(out.has[2]).toBe(1);
    // joint 1 from src too, which does not own it: its flag comes along as 0
    expect(Array.from(out.r.subarray(4, 8))).toEqual(Array.from(src.r.subarray(4, 8)));
    expect(out.has[1]).toBe(0);
    // joints 0 and 3 untouched
    for (const j of [0, 3]) {
      expect(Array.from(out.t.subarray(3 * j, 3 * j + 3))).toEqual(Array.from(before.t.subarray(3 * j, 3 * j + 3)));
      expect(Array.from(out.r.subarray(4 * j, 4 * j + 4))).toEqual(Array.from(before.r.subarray(4 * j, 4 * j + 4)));
      expect(out.has[j]).toBe(0);
    }
  });

  it('copyPoseJoints copies the listed joints and no others', () => {
    const out = createPose(chain);
    copyPoseJoints(out, src, Int16Array.of(3, 0));
    for (const j of [0, 3]) {
      expect(Array.from(out.t.subarray(3 * j, 3 * j + 3))).toEqual(Array.from(src.t.subarray(3 * j, 3 * j + 3)));
      expect(Array.from(out.r.subarray(4 * j, 4 * j + 4))).toEqual(Array.from(src.r.subarray(4 * j, 4 * j + 4)));
      expect(out.has[j]).toBe(1);
    }
    for (const j of [1, 2]) {
      expect(Array.from(out.r.subarray(4 * j, 4 * j + 4))).toEqual(Array.from(chain.restR.subarray(4 * j, 4 * j + 4)));
      expect(out.has[j]).toBe(0);
    }
  });

  it('a masked copy and a copy of the mask\'s joint list agree on the humanoid', () => {
    const skel = createReferenceHumanoid();
    const from = makePose(skel, { seed: 6 });
    const { mask, unknown } = maskFromList(skel, ['@leftArm', 'head']);
    expect(unknown).toEqual([]);
    const a = createPose(skel), b = createPose(skel);
    copyPoseMasked(a, from, mask);
    copyPoseJoints(b, from, maskJointList(mask));
    expect(Array.from(a.r)).toEqual(Array.from(b.r));
    expect(Array.from(a.t)).toEqual(Array.from(b.t));
    expect(Array.from(a.has)).toEqual(Array.from(mask));
  });

  it('copyPose copies everything, channels included', () => {
    const a = createPose(chain, 2);
    a.channels[1] = 0.7;
    a.hasChannel[1] = 1;
    const out = makePose(chain, { seed: 7 });
    const pose = makePose(chain, { seed: 8 });
    copyPose(out, pose);
    expect(Array.from(out.r)).toEqual(Array.from(pose.r));
    const c = createPose(chain, 2);
    copyPose(c, a);
    expect(c.channels[1]).toBe(Math.fround(0.7));
    expect(c.hasChannel[1]).toBe(1);
  });

  it('isPoseFinite catches a NaN or infinite value anywhere', () => {
    const pose = createPose(chain);
    expect(isPoseFinite(pose)).toBe(true);
    pose.r[13] = NaN;
    expect(isPoseFinite(pose)).toBe(false);
    pose.r[13] = 0;
    pose.t[2] = Infinity;
    expect(isPoseFinite(pose)).toBe(false);
  });
});
