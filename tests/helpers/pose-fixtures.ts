/**
 * Fixture builders for skeleton and pose tests, with defaults: a chain skeleton, random
 * poses from a seed, and a one-call blend that builds the layout and scratch.
 */
import { blendPoses, createBlendLayout, createBlendScratch, createPose, type Pose } from '../../src/core/pose/index.ts';
import { createSkeletonDef, type JointSpec, type SkeletonDef } from '../../src/core/skeleton/index.ts';
import { randomRotationUpTo } from './quat.ts';
import { mulberry32, uniform } from './rng.ts';

/** Options for {@link makeChain}. */
export interface ChainOptions {
  /** Number of joints. Default 3. */
  n?: number;
  /** Rest rotation of every joint, x y z w. Default identity. */
  restR?: readonly [number, number, number, number];
}

/** A chain skeleton j0 <- j1 <- ... with 0.1 m bones along +Y. */
export function makeChain(options: ChainOptions = {}): SkeletonDef {
  const n = options.n ?? 3;
  const joints: JointSpec[] = [];
  for (let j = 0; j < n; j++) {
    const spec: JointSpec = { name: `j${j}`, parent: j === 0 ? null : `j${j - 1}`, t: [0, j === 0 ? 1 : 0.1, 0] };
    if (options.restR) spec.r = options.restR;
    joints.push(spec);
  }
  return createSkeletonDef(joints);
}

/** Options for {@link makePose}. */
export interface PoseOptions {
  /** Seed for the random rotations and translations. Default 1. */
  seed?: number;
  /** Largest rotation away from rest, degrees; 0 leaves rest rotations. Default 60. */
  maxAngleDeg?: number;
  /** Largest translation offset from rest per axis, metres. Default 0.05. */
  translationJitter?: number;
  /** Joints the pose owns (its `has`); default all. Unowned joints stay at rest. */
  mask?: Uint8Array;
}

/**
 * A pose of `skeleton` whose owned joints are the rest pose rotated by a random rotation
 * (uniform axis, angle up to maxAngleDeg) and moved by a random offset.
 */
export function makePose(skeleton: SkeletonDef, options: PoseOptions = {}): Pose {
  const rng = mulberry32(options.seed ?? 1);
  const maxAngle = ((options.maxAngleDeg ?? 60) * Math.PI) / 180;
  const jitter = options.translationJitter ?? 0.05;
  const pose = createPose(skeleton);
  const delta = new Float64Array(4);
  for (let j = 0; j < pose.nJoints; j++) {
    if (options.mask && options.mask[j] !== 1) continue;
    pose.has[j] = 1;
    randomRotationUpTo(rng, maxAngle, delta);
    setRotation(pose, j, mulRest(skeleton, j, delta));
    for (let a = 0; a < 3; a++) pose.t[3 * j + a] = skeleton.restT[3 * j + a] + uniform(rng, -jitter, jitter);
  }
  return pose;
}

function mulRest(skeleton: SkeletonDef, j: number, d: Float64Array): number[] {
  const r = skeleton.restR, o = 4 * j;
  const ax = r[o], ay = r[o + 1], az = r[o + 2], aw = r[o + 3];
  return [
    aw * d[0] + ax * d[3] + ay * d[2] - az * d[1],
    aw * d[1] + ay * d[3] + az * d[0] - ax * d[2],
    aw * d[2] + az * d[3] + ax * d[1] - ay * d[0],
    aw * d[3] - ax * d[0] - ay * d[1] - az * d[2],
  ];
}

/** Writes rotation q (x y z w, any array) into joint j of the pose. */
export function setRotation(pose: Pose, j: number, q: ArrayLike<number>): void {
  pose.r.set([q[0], q[1], q[2], q[3]], 4 * j);
}

/** Writes translation t into joint j of the pose. */
export function setTranslation(pose: Pose, j: number, t: ArrayLike<number>): void {
  pose.t.set([t[0], t[1], t[2]], 3 * j);
}

/** The 4 rotation floats of joint j, as a new array. */
export function rotationOf(pose: Pose, j: number): Float32Array {
  return pose.r.slice(4 * j, 4 * j + 4);
}

/** The 3 translation floats of joint j, as a new array. */
export function translationOf(pose: Pose, j: number): Float32Array {
  return pose.t.slice(3 * j, 3 * j + 3);
}

/** Options for {@link blendOnce}. */
export interface BlendOnceOptions {
  /** Per input: additive. Default none. */
  additive?: readonly boolean[];
  /** Gauss-Newton steps of the accurate mode. Default 0. */
  accurateSteps?: number;
  /** The output pose; default a fresh rest pose. */
  out?: Pose;
  /** Whether out.r holds the previous output (hemisphere reference). Default false. */
  refValid?: boolean;
}

/** Builds a layout from the masks, blends once and returns the output pose. */
export function blendOnce(
  skeleton: SkeletonDef, inputs: readonly Pose[], weights: readonly number[],
  masks: readonly Uint8Array[], options: BlendOnceOptions = {},
): Pose {
  const layout = createBlendLayout(masks, options.additive ?? masks.map(() => false), options.accurateSteps ?? 0);
  const out = options.out ?? createPose(skeleton);
  blendPoses(out, inputs, weights, layout, createBlendScratch(out.nJoints), skeleton, options.refValid ?? false);
  return out;
}

/** A mask of n joints with the listed joints set. */
export function maskOf(n: number, joints: readonly number[]): Uint8Array {
  const m = new Uint8Array(n);
  for (const j of joints) m[j] = 1;
  return m;
}

/** A mask of n joints, each set with probability p, drawn from `rng`. */
export function randomMask(rng: () => number, n: number, p: number): Uint8Array {
  const m = new Uint8Array(n);
  for (let j = 0; j < n; j++) m[j] = rng() < p ? 1 : 0;
  return m;
}

/** A mask of n joints, all set. */
export function fullMask(n: number): Uint8Array {
  return new Uint8Array(n).fill(1);
}
