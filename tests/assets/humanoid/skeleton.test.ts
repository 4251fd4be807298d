import { describe, expect, it } from 'vitest';
import { computeWorldTransforms, createReferenceHumanoid, HUMANOID_BONES, type HumanoidBoneName, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { qFromAxisAngle } from '../../../src/core/math/index.ts';
import { createBuiltinSkeleton } from '../../../src/assets/index.ts';

/** The bones issue 3 asks of the built-in humanoid (both sides). */
const REQUIRED: readonly HumanoidBoneName[] = [
  'hips', 'spine', 'chest', 'upperChest', 'neck', 'head', 'leftEye', 'rightEye',
  ...(['left', 'right'] as const).flatMap((s) => [
    'Shoulder', 'UpperArm', 'LowerArm', 'Hand', 'ThumbProximal', 'ThumbDistal', 'IndexProximal',
    'IndexIntermediate', 'MiddleProximal', 'MiddleIntermediate', 'UpperLeg', 'LowerLeg', 'Foot', 'Toes',
  ].map((b) => `${s}${b}` as HumanoidBoneName)),
];

function worldPositions(skeleton: SkeletonDef, localR = skeleton.restR): Float32Array {
  const n = skeleton.parents.length;
  const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, localR, t, r);
  return t;
}

function at(skeleton: SkeletonDef, world: Float32Array, bone: HumanoidBoneName): [number, number, number] {
  const j = skeleton.humanoid[bone]!;
  return [world[3 * j], world[3 * j + 1], world[3 * j + 2]];
}

describe('createBuiltinSkeleton', () => {
  const skeleton = createBuiltinSkeleton();
  const world = worldPositions(skeleton);

  it('has the 36 canonical bones the built-in humanoid needs, each joint named by its bone', () => {
    expect(skeleton.jointNames).toHaveLength(36);
    expect([...skeleton.jointNames].sort()).toEqual([...REQUIRED].sort());
    for (const bone of REQUIRED) expect(skeleton.jointNames[skeleton.humanoid[bone]!]).toBe(bone);
    for (const name of skeleton.jointNames) expect(HUMANOID_BONES).toContain(name);
  });

  it('lists every parent before its children, with one root (the hips)', () => {
    const roots = [...skeleton.parents].filter((p) => p < 0);
    expect(roots).toHaveLength(1);
    expect(skeleton.parents[skeleton.humanoid.hips!]).toBe(-1);
    skeleton.parents.forEach((p, j) => expect(p).toBeLessThan(j));
  });

  it('has identity rest rotations, so the rest pose is offsets only', () => {
    for (let j = 0; j < skeleton.parents.length; j++) {
      expect([...skeleton.restR.subarray(4 * j, 4 * j + 4)]).toEqual([0, 0, 0, 1]);
    }
  });

  it('stands in a T-pose facing +Z with Y up: arms along +-X at one height, toes and eyes forward', () => {
    const [ux, uy] = at(skeleton, world, 'leftUpperArm');
    const [hx, hy] = at(skeleton, world, 'leftHand');
    expect(hx - ux).toBeGreaterThan(0.5);
    expect(Math.abs(hy - uy)).toBeLessThan(1e-6);
    expect(at(skeleton, world, 'rightHand')[0]).toBeCloseTo(-hx, 6);
    expect(at(skeleton, world, 'leftToes')[2]).toBeGreaterThan(at(skeleton, world, 'leftFoot')[2] + 0.08);
    expect(at(skeleton, world, 'leftEye')[2]).toBeGreaterThan(at(skeleton, world, 'head')[2] + 0.05);
    expect(at(skeleton, world, 'head')[1]).toBeGreaterThan(at(skeleton, world, 'hips')[1] + 0.5);
  });

  it('puts the ankles a few centimetres above the floor, the soles being at y = 0', () => {
    const ankle = at(skeleton, world, 'leftFoot')[1];
    expect(ankle).toBeGreaterThan(0.05);
    expect(ankle).toBeLessThan(0.1);
    expect(at(skeleton, world, 'leftToes')[1]).toBeGreaterThan(0);
  });

  it('follows anthropometric ratios of the height: hips near 0.53 H, knees near 0.285 H, shoulders near 0.81 H', () => {
    for (const height of [1.55, 1.75, 1.95]) {
      const s = createBuiltinSkeleton({ height });
      const w = worldPositions(s);
      expect(at(s, w, 'leftUpperLeg')[1] / height).toBeCloseTo(0.525, 2);
      expect(at(s, w, 'leftLowerLeg')[1] / height).toBeCloseTo(0.285, 2);
      expect(at(s, w, 'leftUpperArm')[1] / height).toBeCloseTo(0.81, 2);
      expect(at(s, w, 'leftEye')[1] / height).toBeGreaterThan(0.92);
      expect(at(s, w, 'leftEye')[1]).toBeLessThan(height);
    }
  });

  it('widens shoulders and hips with build but keeps the limbs their length', () => {
    const narrow = createBuiltinSkeleton({ build: 0.8 });
    const broad = createBuiltinSkeleton({ build: 1.3 });
    const wn = worldPositions(narrow), wb = worldPositions(broad);
    expect(at(broad, wb, 'leftUpperArm')[0]).toBeGreaterThan(at(narrow, wn, 'leftUpperArm')[0] * 1.5);
    expect(at(broad, wb, 'leftUpperLeg')[0]).toBeGreaterThan(at(narrow, wn, 'leftUpperLeg')[0] * 1.5);
    const j = broad.humanoid.leftLowerArm!;
    expect(broad.restT[3 * j]).toBeCloseTo(narrow.restT[3 * j], 6);
  });

  it('gives a smaller head a larger share of a child-sized body', () => {
    const child = createBuiltinSkeleton({ height: 1.3, headRatio: 0.16 });
    const w = worldPositions(child);
    const headTop = 1.3, chin = 1.3 * (1 - 0.16);
    expect(at(child, w, 'leftEye')[1]).toBeGreaterThan(chin);
    expect(at(child, w, 'leftEye')[1]).toBeLessThan(headTop);
    expect(at(child, w, 'neck')[1]).toBeLessThan(chin);
  });

  it('refuses heights and builds outside their ranges', () => {
    expect(() => createBuiltinSkeleton({ height: 0.2 })).toThrow(/\[humanoid\]/);
    expect(() => createBuiltinSkeleton({ build: 1.5 })).toThrow(/\[humanoid\]/);
  });

  it('turns a limb the same way as the reference humanoid under the same local rotation', () => {
    const reference = createReferenceHumanoid();
    for (const s of [skeleton, reference]) {
      const r = s.restR.slice();
      // raise the left upper arm 60 degrees about +Z
      qFromAxisAngle(r, 4 * s.humanoid.leftUpperArm!, 0, 0, 1, Math.PI / 3);
      const w = worldPositions(s, r);
      const a = at(s, w, 'leftUpperArm'), b = at(s, w, 'leftLowerArm');
      const len = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      expect((b[0] - a[0]) / len).toBeCloseTo(0.5, 5);
      expect((b[1] - a[1]) / len).toBeCloseTo(Math.sqrt(3) / 2, 5);
    }
  });
});
