/**
 * Fixtures and probes for the built-in clip tests: a second humanoid with other proportions
 * and joint names, and forward kinematics of a clip at a frame or a time.
 */
import { bindClip, sampleClip, type BoundClip, type ClipDef } from '../../../src/core/clip/index.ts';
import { createPose, type Pose } from '../../../src/core/pose/index.ts';
import {
  computeWorldTransforms, createSkeletonDef, type HumanoidBoneName, type JointSpec, type SkeletonDef,
} from '../../../src/core/skeleton/index.ts';

type V3 = readonly [number, number, number];

/**
 * A 1.55 m humanoid unlike the reference one: its own joint names (mapped through `bone`),
 * a longer torso and shorter legs, wider hips, a lower ankle, a shorter foot, arms a little
 * below the horizontal, three-joint fingers on the index and middle finger, a thumb with a
 * metacarpal, no upperChest, a non-humanoid root above the hips (an armature 0.3 m up) and a
 * non-humanoid joint in the right hand (a prop socket).
 */
export function createShortHumanoid(): SkeletonDef {
  const joints: JointSpec[] = [];
  const add = (name: string, parent: string | null, t: V3, bone?: HumanoidBoneName): void => {
    joints.push(bone ? { name, parent, t, bone } : { name, parent, t });
  };
  add('Armature', null, [0, 0.3, 0]);
  add('Pelvis', 'Armature', [0, 0.56, 0], 'hips');
  add('Spine1', 'Pelvis', [0, 0.11, 0.005], 'spine');
  add('Spine2', 'Spine1', [0, 0.16, -0.01], 'chest');
  add('Neck', 'Spine2', [0, 0.2, -0.01], 'neck');
  add('Head', 'Neck', [0, 0.09, 0.01], 'head');
  for (const [s, x] of [['L', 1], ['R', -1]] as const) {
    const side = s === 'L' ? 'left' : 'right';
    const b = (n: string): HumanoidBoneName => `${side}${n}` as HumanoidBoneName;
    add(`Eye${s}`, 'Head', [0.03 * x, 0.06, 0.07], b('Eye'));
    add(`Thigh${s}`, 'Pelvis', [0.1 * x, -0.06, 0.005], b('UpperLeg'));
    add(`Calf${s}`, `Thigh${s}`, [0, -0.37, 0.01], b('LowerLeg'));
    add(`Foot${s}`, `Calf${s}`, [0, -0.35, -0.015], b('Foot'));
    add(`Toe${s}`, `Foot${s}`, [0, -0.05, 0.1], b('Toes'));
    add(`Clavicle${s}`, 'Spine2', [0.025 * x, 0.17, -0.015], b('Shoulder'));
    add(`UpperArm${s}`, `Clavicle${s}`, [0.13 * x, -0.005, 0], b('UpperArm'));
    add(`Forearm${s}`, `UpperArm${s}`, [0.25 * x, -0.02, 0], b('LowerArm'));
    add(`Hand${s}`, `Forearm${s}`, [0.22 * x, -0.015, 0], b('Hand'));
    add(`Thumb0${s}`, `Hand${s}`, [0.02 * x, -0.005, 0.025], b('ThumbMetacarpal'));
    add(`Thumb1${s}`, `Thumb0${s}`, [0.025 * x, 0, 0.015], b('ThumbProximal'));
    add(`Thumb2${s}`, `Thumb1${s}`, [0.02 * x, 0, 0.01], b('ThumbDistal'));
    for (const [f, z] of [['Index', 0.018], ['Middle', -0.004]] as const) {
      add(`${f}1${s}`, `Hand${s}`, [0.08 * x, 0, z], b(`${f}Proximal`));
      add(`${f}2${s}`, `${f}1${s}`, [0.035 * x, 0, 0], b(`${f}Intermediate`));
      add(`${f}3${s}`, `${f}2${s}`, [0.025 * x, 0, 0], b(`${f}Distal`));
    }
  }
  add('PropSocket', 'HandR', [-0.06, -0.03, 0.02]);
  return createSkeletonDef(joints);
}

/** Forward kinematics of one clip on one skeleton: sample, then model-space transforms. */
export interface ClipProbe {
  readonly clip: ClipDef;
  readonly skeleton: SkeletonDef;
  readonly bound: BoundClip;
  readonly pose: Pose;
  readonly worldT: Float32Array;
  readonly worldR: Float32Array;
  /** Samples the clip at `time` seconds (a rest pose underneath) and runs forward kinematics. */
  at(time: number): void;
  /** Frame k exactly (time k / fps). */
  frame(k: number): void;
  /** A joint's model-space position after the last call (a new array). */
  pos(joint: number): [number, number, number];
}

/** A probe for `clip` on `skeleton`. */
export function createClipProbe(clip: ClipDef, skeleton: SkeletonDef): ClipProbe {
  const bound = bindClip(clip, skeleton);
  const pose = createPose(skeleton);
  const n = skeleton.parents.length;
  const worldT = new Float32Array(3 * n), worldR = new Float32Array(4 * n);
  const probe: ClipProbe = {
    clip, skeleton, bound, pose, worldT, worldR,
    at(time) {
      pose.t.set(skeleton.restT);
      pose.r.set(skeleton.restR);
      sampleClip(bound, { time }, pose);
      computeWorldTransforms(skeleton, pose.t, pose.r, worldT, worldR);
    },
    frame(k) {
      // write frame k directly, without interpolation
      pose.t.set(skeleton.restT);
      pose.r.set(skeleton.restR);
      const nc = clip.joints.length;
      for (let c = 0; c < nc; c++) {
        const j = bound.targets[c];
        if (j < 0) continue;
        pose.r.set(clip.r.subarray(4 * (k * nc + c), 4 * (k * nc + c) + 4), 4 * j);
        if (clip.t) pose.t.set(clip.t.subarray(3 * (k * nc + c), 3 * (k * nc + c) + 3), 3 * j);
      }
      computeWorldTransforms(skeleton, pose.t, pose.r, worldT, worldR);
    },
    pos(j) {
      return [worldT[3 * j], worldT[3 * j + 1], worldT[3 * j + 2]];
    },
  };
  return probe;
}

/** The model-space rest positions of a skeleton (3 per joint). */
export function restWorld(skeleton: SkeletonDef): Float32Array {
  const n = skeleton.parents.length;
  const wt = new Float32Array(3 * n), wr = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, wt, wr);
  return wt;
}
