/**
 * Float64 helpers for baking clips: one clip frame written into a local pose, and forward
 * kinematics over float64 arrays (the retargeter composes long chains; float64 keeps a
 * clip retargeted onto its own skeleton equal to itself to well under 1e-5).
 * Bake-time code: the functions allocate nothing, their callers allocate the buffers.
 */
import type { BoundClip } from '../../core/clip/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../core/skeleton/index.ts';

/** Local transforms (3 + 4 floats per joint, float64) and their world counterparts. */
export interface PoseBuffers64 {
  readonly localT: Float64Array;
  readonly localR: Float64Array;
  readonly worldT: Float64Array;
  readonly worldR: Float64Array;
}

/** Buffers for `skeleton`'s joints, locals at rest. Allocates. */
export function createPoseBuffers64(skeleton: SkeletonDef): PoseBuffers64 {
  const n = skeleton.parents.length;
  const b = { localT: new Float64Array(3 * n), localR: new Float64Array(4 * n), worldT: new Float64Array(3 * n), worldR: new Float64Array(4 * n) };
  setRest64(b, skeleton);
  return b;
}

/** Writes the skeleton's rest into the local buffers. Allocates: no. */
export function setRest64(b: PoseBuffers64, skeleton: SkeletonDef): void {
  b.localT.set(skeleton.restT);
  b.localR.set(skeleton.restR);
}

/**
 * Writes frame k of `bound` (no interpolation) into the local buffers: rotations always,
 * translations when the clip has them. Joints the clip lacks keep what the buffers hold.
 * Allocates: no.
 */
export function writeClipFrame64(bound: BoundClip, k: number, b: PoseBuffers64): void {
  const clip = bound.clip;
  const nj = clip.joints.length;
  const targets = bound.targets;
  const r = clip.r, t = clip.t;
  for (let c = 0; c < nj; c++) {
    const j = targets[c];
    if (j < 0) continue;
    const i4 = (k * nj + c) * 4, j4 = 4 * j;
    const x = r[i4], y = r[i4 + 1], z = r[i4 + 2], w = r[i4 + 3];
    const len = Math.sqrt(x * x + y * y + z * z + w * w);
    const inv = len > 0 ? 1 / len : 0;
    if (inv === 0) {
      b.localR[j4] = 0; b.localR[j4 + 1] = 0; b.localR[j4 + 2] = 0; b.localR[j4 + 3] = 1;
    } else {
      b.localR[j4] = x * inv; b.localR[j4 + 1] = y * inv; b.localR[j4 + 2] = z * inv; b.localR[j4 + 3] = w * inv;
    }
    if (t !== undefined) {
      const i3 = (k * nj + c) * 3, j3 = 3 * j;
      b.localT[j3] = t[i3]; b.localT[j3 + 1] = t[i3 + 1]; b.localT[j3 + 2] = t[i3 + 2];
    }
  }
}

/** World transforms from the local buffers (parents before children). Allocates: no. */
export function forwardKinematics64(skeleton: SkeletonDef, b: PoseBuffers64): void {
  computeWorldTransforms(skeleton, b.localT, b.localR, b.worldT, b.worldR);
}

/** The rest pose's world transforms of `skeleton`, in float64. Allocates. */
export function restWorld64(skeleton: SkeletonDef): PoseBuffers64 {
  const b = createPoseBuffers64(skeleton);
  forwardKinematics64(skeleton, b);
  return b;
}
