/**
 * Forward kinematics: local transforms to model-space transforms and matrices.
 * Allocates: no (all of them).
 */
import { m4FromTR, m4InvertRigid, m4MultiplyAffine } from '../math/mat4.ts';
import { qMultiply, qRotateVec3 } from '../math/quat.ts';
import type { SkeletonDef } from './skeleton-def.ts';

/** Pose storage: float32 for poses, float64 where a pipeline bakes in double precision. */
export type FloatArray = Float32Array | Float64Array;

/**
 * Model-space translations (3 per joint) and rotations (4 per joint) from local ones.
 * Writes `worldT` and `worldR`; reads `localT` and `localR`. Roots stay as they are.
 */
export function computeWorldTransforms(
  skeleton: SkeletonDef, localT: FloatArray, localR: FloatArray,
  worldT: FloatArray, worldR: FloatArray,
): void {
  const parents = skeleton.parents;
  for (let j = 0; j < parents.length; j++) worldTransformOf(parents, j, localT, localR, worldT, worldR);
}

/** One joint's model-space transform from its parent's (already computed) and its local one. */
function worldTransformOf(parents: ArrayLike<number>, j: number, localT: FloatArray, localR: FloatArray, worldT: FloatArray, worldR: FloatArray): void {
  const p = parents[j];
  const j3 = 3 * j, j4 = 4 * j;
  if (p < 0) {
    worldT[j3] = localT[j3]; worldT[j3 + 1] = localT[j3 + 1]; worldT[j3 + 2] = localT[j3 + 2];
    worldR[j4] = localR[j4]; worldR[j4 + 1] = localR[j4 + 1]; worldR[j4 + 2] = localR[j4 + 2]; worldR[j4 + 3] = localR[j4 + 3];
    return;
  }
  const p3 = 3 * p, p4 = 4 * p;
  qRotateVec3(worldT, j3, worldR, p4, localT, j3);
  worldT[j3] += worldT[p3]; worldT[j3 + 1] += worldT[p3 + 1]; worldT[j3 + 2] += worldT[p3 + 2];
  qMultiply(worldR, j4, worldR, p4, localR, j4);
}

/**
 * `joints` and every ancestor of them, ascending (a joint's parent precedes it in a
 * skeleton's order): the joints {@link computeWorldTransformsOf} must visit. Bind-time.
 */
export function ancestorClosure(skeleton: SkeletonDef, joints: ArrayLike<number>): Int16Array {
  const keep = new Uint8Array(skeleton.parents.length);
  for (let i = 0; i < joints.length; i++) {
    for (let j = joints[i]; j >= 0 && keep[j] === 0; j = skeleton.parents[j]) keep[j] = 1;
  }
  const out: number[] = [];
  keep.forEach((k, j) => { if (k === 1) out.push(j); });
  return Int16Array.from(out);
}

/**
 * computeWorldTransforms for the joints of `chain` only (an {@link ancestorClosure}): the
 * same values for them, bit for bit; other joints of `worldT` / `worldR` are left as they are.
 */
export function computeWorldTransformsOf(
  skeleton: SkeletonDef, chain: Int16Array, localT: FloatArray, localR: FloatArray,
  worldT: FloatArray, worldR: FloatArray,
): void {
  const parents = skeleton.parents;
  for (let i = 0; i < chain.length; i++) worldTransformOf(parents, chain[i], localT, localR, worldT, worldR);
}

/**
 * Model-space matrices (16 floats per joint, column-major) from local transforms.
 * Writes `worldM`; `scratchM` is one 16-float scratch matrix the caller owns.
 */
export function computeWorldMatrices(
  skeleton: SkeletonDef, localT: Float32Array, localR: Float32Array,
  worldM: Float32Array, scratchM: Float32Array,
): void {
  const parents = skeleton.parents;
  const n = parents.length;
  for (let j = 0; j < n; j++) {
    const p = parents[j];
    if (p < 0) {
      m4FromTR(worldM, 16 * j, localT, 3 * j, localR, 4 * j);
    } else {
      m4FromTR(scratchM, 0, localT, 3 * j, localR, 4 * j);
      m4MultiplyAffine(worldM, 16 * j, worldM, 16 * p, scratchM, 0);
    }
  }
}

/**
 * Skinning matrices: `skinM[j] = worldM[j] * inverseBind[j]` (16 floats each), the values a
 * bone texture holds. Writes `skinM`.
 */
export function computeSkinningMatrices(
  nJoints: number, worldM: Float32Array, inverseBind: Float32Array, skinM: Float32Array,
): void {
  for (let j = 0; j < nJoints; j++) m4MultiplyAffine(skinM, 16 * j, worldM, 16 * j, inverseBind, 16 * j);
}

/**
 * Inverse bind matrices of the rest pose (16 floats per joint), for skinning a mesh bound at
 * rest. Bind-time: allocates its result.
 */
export function computeRestInverseBind(skeleton: SkeletonDef): Float32Array {
  const n = skeleton.parents.length;
  const world = new Float32Array(16 * n);
  computeWorldMatrices(skeleton, skeleton.restT, skeleton.restR, world, new Float32Array(16));
  const inv = new Float32Array(16 * n);
  for (let j = 0; j < n; j++) m4InvertRigid(inv, 16 * j, world, 16 * j);
  return inv;
}
