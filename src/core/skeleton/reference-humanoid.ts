/**
 * The reference humanoid: a 32-joint skeleton on the canonical bone names, in a T-pose facing
 * +Z with Y up, in metres (1.75 m tall). Tests, benchmarks and the demo page stand on it
 * until the asset pipeline supplies real characters; its joints are the ones the paper's
 * Figure 4 counts (32).
 */
import type { HumanoidBoneName } from './humanoid-bones.ts';
import { createSkeletonDef, type JointSpec, type SkeletonDef } from './skeleton-def.ts';

type V3 = readonly [number, number, number];

function j(bone: HumanoidBoneName, parent: HumanoidBoneName | null, t: V3): JointSpec {
  return { name: bone, parent, t, bone };
}

/** Mirrors a left-side joint to the right (x negated, names swapped). */
function mirror(spec: JointSpec): JointSpec {
  const swap = (s: string): string => s.replace(/^left/, 'right');
  const name = swap(spec.name) as HumanoidBoneName;
  return {
    name,
    parent: spec.parent === null ? null : swap(spec.parent),
    t: [-spec.t[0], spec.t[1], spec.t[2]],
    bone: name,
  };
}

/** Options for {@link createReferenceHumanoid}. */
export interface ReferenceHumanoidOptions {
  /** Standing height in metres; every offset scales with it. Default 1.75. */
  height?: number;
}

/** Builds the 32-joint reference humanoid. Bind-time: allocates. */
export function createReferenceHumanoid(options: ReferenceHumanoidOptions = {}): SkeletonDef {
  const s = (options.height ?? 1.75) / 1.75;
  const v = (x: number, y: number, z: number): V3 => [x * s, y * s, z * s];
  const left: JointSpec[] = [
    j('leftShoulder', 'upperChest', v(0.03, 0.12, -0.01)),
    j('leftUpperArm', 'leftShoulder', v(0.14, 0, 0)),
    j('leftLowerArm', 'leftUpperArm', v(0.28, 0, 0)),
    j('leftHand', 'leftLowerArm', v(0.25, 0, 0)),
    j('leftThumbProximal', 'leftHand', v(0.03, 0, 0.03)),
    j('leftThumbDistal', 'leftThumbProximal', v(0.03, 0, 0.01)),
    j('leftIndexProximal', 'leftHand', v(0.09, 0, 0.02)),
    j('leftMiddleProximal', 'leftHand', v(0.09, 0, -0.005)),
  ];
  const leftLeg: JointSpec[] = [
    j('leftUpperLeg', 'hips', v(0.09, -0.05, 0)),
    j('leftLowerLeg', 'leftUpperLeg', v(0, -0.42, 0)),
    j('leftFoot', 'leftLowerLeg', v(0, -0.42, 0)),
    j('leftToes', 'leftFoot', v(0, -0.06, 0.13)),
  ];
  // hips at 0.99 m: legs 0.05 + 0.42 + 0.42 + ankle height 0.06 + 0.04 sole = 0.99
  const joints: JointSpec[] = [
    j('hips', null, v(0, 0.99, 0)),
    j('spine', 'hips', v(0, 0.1, 0)),
    j('chest', 'spine', v(0, 0.12, 0)),
    j('upperChest', 'chest', v(0, 0.12, 0)),
    j('neck', 'upperChest', v(0, 0.17, 0)),
    j('head', 'neck', v(0, 0.1, 0)),
    j('leftEye', 'head', v(0.032, 0.07, 0.08)),
    mirror(j('leftEye', 'head', v(0.032, 0.07, 0.08))),
    ...leftLeg,
    ...leftLeg.map(mirror),
    ...left,
    ...left.map(mirror),
  ];
  return createSkeletonDef(joints);
}
