/**
 * Pose buffers (DESIGN.md section 2). Struct of arrays over n joints:
 *   t   Float32Array(3n)  local translation, metres
 *   r   Float32Array(4n)  local rotation, x y z w
 *   has Uint8Array(n)     1 where the pose's owner writes the joint
 * 28 bytes of transform per joint. A pose always holds a valid transform for every joint:
 * joints it does not own hold the rest pose. Optional scalar channels (expression weights)
 * sit beside the joints with their own ownership flags.
 */
import type { SkeletonDef } from '../skeleton/index.ts';

/** A pose of n joints and c scalar channels. */
export interface Pose {
  readonly nJoints: number;
  readonly t: Float32Array;
  readonly r: Float32Array;
  readonly has: Uint8Array;
  readonly channels: Float32Array;
  readonly hasChannel: Uint8Array;
}

/** Optional backing storage for {@link createPose}: views into a larger buffer (a pose arena). */
export interface PoseStorage {
  t: Float32Array;
  r: Float32Array;
  has: Uint8Array;
  channels?: Float32Array;
  hasChannel?: Uint8Array;
}

/**
 * A pose at the rest of `skeleton` (every joint, `has` all zero), or over `storage` when
 * given. Bind-time: allocates unless storage is passed.
 */
export function createPose(skeleton: SkeletonDef, nChannels = 0, storage?: PoseStorage): Pose {
  const n = skeleton.parents.length;
  const pose: Pose = {
    nJoints: n,
    t: storage?.t ?? new Float32Array(3 * n),
    r: storage?.r ?? new Float32Array(4 * n),
    has: storage?.has ?? new Uint8Array(n),
    channels: storage?.channels ?? new Float32Array(nChannels),
    hasChannel: storage?.hasChannel ?? new Uint8Array(nChannels),
  };
  if (pose.t.length !== 3 * n || pose.r.length !== 4 * n || pose.has.length !== n) {
    throw new Error('[pose] storage does not match the skeleton');
  }
  setRestPose(pose, skeleton);
  return pose;
}

/** Writes the rest pose into every joint of `pose`. Allocates: no. */
export function setRestPose(pose: Pose, skeleton: SkeletonDef): void {
  pose.t.set(skeleton.restT);
  pose.r.set(skeleton.restR);
}

/** Copies every joint, ownership flag and channel of `src` into `out`. Allocates: no. */
export function copyPose(out: Pose, src: Pose): void {
  out.t.set(src.t);
  out.r.set(src.r);
  out.has.set(src.has);
  out.channels.set(src.channels);
  out.hasChannel.set(src.hasChannel);
}

/**
 * Copies the joints listed in `joints` (indices) from `src` into `out`, with their flags.
 * Allocates: no.
 */
export function copyPoseJoints(out: Pose, src: Pose, joints: Int16Array): void {
  const st = src.t, sr = src.r, ot = out.t, or = out.r;
  for (let k = 0; k < joints.length; k++) {
    const j = joints[k];
    const j3 = 3 * j, j4 = 4 * j;
    ot[j3] = st[j3]; ot[j3 + 1] = st[j3 + 1]; ot[j3 + 2] = st[j3 + 2];
    or[j4] = sr[j4]; or[j4 + 1] = sr[j4 + 1]; or[j4 + 2] = sr[j4 + 2]; or[j4 + 3] = sr[j4 + 3];
    out.has[j] = src.has[j];
  }
}

/**
 * Masked copy: copies the joints where `mask[j] === 1` from `src` into `out`. Allocates: no.
 */
export function copyPoseMasked(out: Pose, src: Pose, mask: Uint8Array): void {
  const st = src.t, sr = src.r, ot = out.t, or = out.r;
  for (let j = 0; j < mask.length; j++) {
    if (mask[j] !== 1) continue;
    const j3 = 3 * j, j4 = 4 * j;
    ot[j3] = st[j3]; ot[j3 + 1] = st[j3 + 1]; ot[j3 + 2] = st[j3 + 2];
    or[j4] = sr[j4]; or[j4 + 1] = sr[j4 + 1]; or[j4 + 2] = sr[j4 + 2]; or[j4 + 3] = sr[j4 + 3];
    out.has[j] = src.has[j];
  }
}

/** True when every float in the pose is finite. Allocates: no. */
export function isPoseFinite(pose: Pose): boolean {
  const t = pose.t, r = pose.r;
  for (let i = 0; i < t.length; i++) if (!Number.isFinite(t[i])) return false;
  for (let i = 0; i < r.length; i++) if (!Number.isFinite(r[i])) return false;
  return true;
}
