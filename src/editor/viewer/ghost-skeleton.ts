/**
 * The geometry of a ghost skeleton (the paper's Figure 2): one choreographer's shadow pose,
 * through forward kinematics into model space, then placed at the character's root (position,
 * and heading about +Y, 0 facing +Z) in world space. Only the shadow's own joints (its mask)
 * are drawn: a segment from a joint to its parent where both are in the mask, and a point
 * at every masked joint. Pure: runs in Node; nothing here allocates.
 */
import { computeWorldTransforms, type SkeletonDef } from '../../core/skeleton/index.ts';

/** A character's root placement (the world's RootState fits). */
export interface RootPlacement {
  readonly position: ArrayLike<number>;
  readonly heading: number;
}

/** A pose's local transforms (the core Pose fits). */
export interface LocalPose {
  readonly t: Float32Array;
  readonly r: Float32Array;
}

/**
 * Model-space transforms of `pose` into `modelT` (3 per joint) and `modelR` (4 per joint).
 * Allocates: no.
 */
export function shadowModelTransforms(skeleton: SkeletonDef, pose: LocalPose, modelT: Float32Array, modelR: Float32Array): void {
  computeWorldTransforms(skeleton, pose.t, pose.r, modelT, modelR);
}

/** Writes joint j's model-space point, placed at `root`, into out[o..o+3]. Allocates: no. */
export function placeAtRoot(modelT: Float32Array, j: number, root: RootPlacement, out: Float32Array, o: number): void {
  const c = Math.cos(root.heading), s = Math.sin(root.heading);
  const x = modelT[3 * j], y = modelT[3 * j + 1], z = modelT[3 * j + 2];
  out[o] = root.position[0] + c * x + s * z;
  out[o + 1] = root.position[1] + y;
  out[o + 2] = root.position[2] - s * x + c * z;
}

/**
 * The ghost's segments in world space: 6 floats each (joint's parent, then the joint) into
 * `out`, for every joint whose parent is also in `mask`; returns how many. `out` holds at
 * least 6 per joint. Allocates: no.
 */
export function ghostSegments(skeleton: SkeletonDef, mask: Uint8Array, modelT: Float32Array, root: RootPlacement, out: Float32Array): number {
  const parents = skeleton.parents;
  let n = 0;
  for (let j = 0; j < parents.length; j++) {
    const p = parents[j];
    if (p < 0 || mask[j] === 0 || mask[p] === 0) continue;
    placeAtRoot(modelT, p, root, out, 6 * n);
    placeAtRoot(modelT, j, root, out, 6 * n + 3);
    n++;
  }
  return n;
}

/** The ghost's joints in world space: 3 floats each into `out`, for every joint in `mask`; returns how many. Allocates: no. */
export function ghostJoints(mask: Uint8Array, modelT: Float32Array, root: RootPlacement, out: Float32Array): number {
  let n = 0;
  for (let j = 0; j < mask.length; j++) {
    if (mask[j] === 0) continue;
    placeAtRoot(modelT, j, root, out, 3 * n);
    n++;
  }
  return n;
}
