/**
 * Crossfades between two poses on a list of joints, for choreographers that fade between
 * clips inside their own shadow (gesture, sit): slerp along the shorter arc, the largest
 * rotation between two poses, and one rate-limited fade step whose weight alone never turns
 * a joint faster than a given rate. Allocates: no; numbers travel in arrays so no double is
 * boxed across a call.
 */
import { qSlerpAt } from '../math/index.ts';
import type { Pose } from './pose.ts';

const RAD_TO_DEG = 180 / Math.PI;

/**
 * Writes slerp(a, b, w[wo]) into `out` on `joints` (rotations along the shorter arc,
 * translations lerped). The weight comes in an array so that no double is boxed.
 */
export function slerpPoses(out: Pose, a: Pose, b: Pose, joints: Int16Array, w: Float64Array, wo = 0): void {
  const t = w[wo];
  const ar = a.r, br = b.r, or = out.r, at = a.t, bt = b.t, ot = out.t;
  for (let k = 0; k < joints.length; k++) {
    const j = joints[k], j4 = 4 * j, j3 = 3 * j;
    qSlerpAt(or, j4, ar, j4, br, j4, w, wo);
    ot[j3] = at[j3] + (bt[j3] - at[j3]) * t;
    ot[j3 + 1] = at[j3 + 1] + (bt[j3 + 1] - at[j3 + 1]) * t;
    ot[j3 + 2] = at[j3 + 2] + (bt[j3 + 2] - at[j3 + 2]) * t;
  }
}

/** The largest rotation angle in degrees between a and b over `joints`, written to out[o]. */
export function maxAngleDeg(a: Pose, b: Pose, joints: Int16Array, out: Float64Array, o = 0): void {
  const ar = a.r, br = b.r;
  let best = 0;
  for (let k = 0; k < joints.length; k++) {
    const j4 = 4 * joints[k];
    const d = Math.abs(ar[j4] * br[j4] + ar[j4 + 1] * br[j4 + 1] + ar[j4 + 2] * br[j4 + 2] + ar[j4 + 3] * br[j4 + 3]);
    const angle = 2 * Math.acos(d > 1 ? 1 : d) * RAD_TO_DEG;
    if (angle > best) best = angle;
  }
  out[o] = best;
}

/** Copies rotations and translations of `joints` from src into the flat arrays t and r. */
export function copyJointsOut(t: Float32Array, r: Float32Array, src: Pose, joints: Int16Array): void {
  for (let k = 0; k < joints.length; k++) {
    const j = joints[k], j3 = 3 * j, j4 = 4 * j;
    t[j3] = src.t[j3]; t[j3 + 1] = src.t[j3 + 1]; t[j3 + 2] = src.t[j3 + 2];
    r[j4] = src.r[j4]; r[j4 + 1] = src.r[j4 + 1]; r[j4 + 2] = src.r[j4 + 2]; r[j4 + 3] = src.r[j4 + 3];
  }
}

/** Slots of the scratch array {@link crossfadeStep} reads and writes. */
export const XF_DT = 0;
export const XF_FADE_TIME = 1;
export const XF_MAX_RATE_DEG_S = 2;
/** Written: the largest rotation between the two poses (degrees). */
export const XF_ANGLE = 3;
/** Written: the smoothstep weight of `b` this frame. */
export const XF_WEIGHT = 4;
/** Scratch array length for {@link crossfadeStep}. */
export const XF_SIZE = 5;

/**
 * One frame of a smoothstep crossfade from `a` to `b`, written into `out` on `joints`:
 * advances the progress `num[progress]` by dt / fadeTime (from `xf`), but never so far that
 * the weight alone turns a joint by more than maxRateDegS * dt this frame (smoothstep's slope
 * is at most 1.5), so a fade between distant poses takes longer rather than pop. Writes the
 * new progress, the weight to `num[weight]` and `xf[XF_WEIGHT]`.
 */
export function crossfadeStep(out: Pose, a: Pose, b: Pose, joints: Int16Array, num: Float64Array, progress: number, weight: number, xf: Float64Array): void {
  const fade = xf[XF_FADE_TIME];
  let dp = xf[XF_DT] / (fade > 1e-4 ? fade : 1e-4);
  maxAngleDeg(a, b, joints, xf, XF_ANGLE);
  const angle = xf[XF_ANGLE];
  const limit = angle > 1e-6 ? (xf[XF_MAX_RATE_DEG_S] * xf[XF_DT]) / (1.5 * angle) : 1;
  if (dp > limit) dp = limit;
  const p = num[progress] + dp >= 1 ? 1 : num[progress] + dp;
  num[progress] = p;
  num[weight] = xf[XF_WEIGHT] = p * p * (3 - 2 * p);
  slerpPoses(out, a, b, joints, xf, XF_WEIGHT);
}
