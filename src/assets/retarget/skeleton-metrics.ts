/**
 * Rest-pose measurements the retargeter scales by: leg length (hips to ankle, vertically)
 * and ankle height. Skeletons are taken to stand on y = 0 at rest, facing +Z, as the
 * importers and the built-in humanoid leave them. Bake-time code: allocates.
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
  let sum = 0, ankles = 0, n = 0;
  for (const foot of [skeleton.humanoid.leftFoot, skeleton.humanoid.rightFoot]) {
    if (foot === undefined) continue;
    sum += hipsHeight - world[3 * foot + 1];
    ankles += world[3 * foot + 1];
    n++;
  }
  if (n === 0 || !(sum / n > 1e-6)) return null;
  return { legLength: sum / n, ankleHeight: ankles / n, hipsHeight };
}
