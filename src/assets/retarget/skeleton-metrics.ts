/**
 * Rest-pose measurements the retargeter scales by: leg length (the thigh and shin bones,
 * and hips to ankle vertically), ankle and hips height. Skeletons are taken to stand on
 * y = 0 at rest, facing +Z, as the importers and the built-in humanoid leave them.
 * Bake-time code: allocates.
 */
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { restWorld64 } from './clip-frames.ts';

/** Rest leg measurements, metres. */
export interface LegMetrics {
  /** Mean vertical distance from the hips joint down to the foot (ankle) joints. */
  readonly legLength: number;
  /** Mean rest height of the foot (ankle) joints above y = 0. */
  readonly ankleHeight: number;
  /** Rest height of the hips joint. */
  readonly hipsHeight: number;
  /**
   * Mean length of the leg chain, upper leg to lower leg to foot joint (straight-line bone
   * lengths, whatever the rest pose bends); `legLength` where a lower leg is missing. What
   * the retargeter scales strides and the hips motion by: a rig whose hips joint sits below
   * its hip joints (RobotExpressive's `Body`) or whose rest knees are bent has a vertical
   * hips-to-ankle distance that says little about its legs.
   */
  readonly chainLength: number;
}

/**
 * The skeleton's rest leg metrics, or null when it has no hips or no foot (or the feet are
 * not below the hips).
 */
export function legMetrics(skeleton: SkeletonDef): LegMetrics | null {
  const hips = skeleton.humanoid.hips;
  if (hips === undefined) return null;
  const world = restWorld64(skeleton).worldT;
  const hipsHeight = world[3 * hips + 1];
  const h = skeleton.humanoid;
  let sum = 0, ankles = 0, n = 0, chain = 0, nChains = 0;
  for (const [upper, lower, foot] of [[h.leftUpperLeg, h.leftLowerLeg, h.leftFoot], [h.rightUpperLeg, h.rightLowerLeg, h.rightFoot]]) {
    if (foot === undefined) continue;
    sum += hipsHeight - world[3 * foot + 1];
    ankles += world[3 * foot + 1];
    n++;
    if (upper !== undefined && lower !== undefined) {
      chain += distance(world, upper, lower) + distance(world, lower, foot);
      nChains++;
    }
  }
  if (n === 0 || !(sum / n > 1e-6)) return null;
  const chainLength = nChains > 0 && chain / nChains > 1e-6 ? chain / nChains : sum / n;
  return { legLength: sum / n, ankleHeight: ankles / n, hipsHeight, chainLength };
}

function distance(world: Float64Array, a: number, b: number): number {
  return Math.hypot(world[3 * b] - world[3 * a], world[3 * b + 1] - world[3 * a + 1], world[3 * b + 2] - world[3 * a + 2]);
}
