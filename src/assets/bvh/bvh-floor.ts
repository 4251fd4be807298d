/**
 * Standing the rest skeleton on the motion's floor. A BVH rest pose is offsets only, with the
 * root usually at the origin, so how high the rest skeleton stands is not in the file; the
 * motion says it. The motion's floor is taken to be y = 0 (as capture software records it),
 * and the rest skeleton is lifted so that its lowest joint stands as high as the lowest joint
 * does while a foot is planted. (The End Sites under the feet are direction markers, not
 * soles: the CMU pirouette's toe End Sites sit 7 cm above the floor when it stands still,
 * while its ankles sit at 8 cm, a human ankle height.) Import-time code: allocates.
 *
 * Per frame, the lowest joint (End Sites excluded) is found; while it is still (moving under
 * 0.1 m/s over 1/30 s) its height is a sample; the planted height is the samples' median.
 */
import { bindClip, sampleClip, type ClipDef } from '../../core/clip/index.ts';
import { createPose } from '../../core/pose/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../core/skeleton/index.ts';

/** A point moving slower than this (m/s) counts as planted. */
const STILL_SPEED = 0.1;
/** Fewer still frames than this give no estimate. */
const MIN_STILL_FRAMES = 3;

/** The planted height of the lowest joint (metres) and how many still frames gave it. */
export interface PlantedHeight {
  readonly height: number;
  readonly stillFrames: number;
}

function median(values: number[]): number {
  values.sort((a, b) => a - b);
  const m = values.length >> 1;
  return values.length % 2 === 1 ? values[m] : (values[m - 1] + values[m]) / 2;
}

/** The lowest joint of a world-position array that `exclude` does not mark. */
function lowestJoint(worldT: Float32Array, exclude: Uint8Array): number {
  let low = -1;
  for (let j = 0; j < exclude.length; j++) {
    if (exclude[j] === 1) continue;
    if (low < 0 || worldT[3 * j + 1] < worldT[3 * low + 1]) low = j;
  }
  return low;
}

/**
 * How high the lowest joint of `skeleton` (those `exclude` marks left out) stands while it is
 * planted in `clip`; null with too few still frames.
 */
export function plantedHeight(skeleton: SkeletonDef, clip: ClipDef, exclude: Uint8Array): PlantedHeight | null {
  const nf = clip.nFrames;
  const n = skeleton.parents.length;
  const bound = bindClip(clip, skeleton);
  const pose = createPose(skeleton);
  const worldR = new Float32Array(4 * n);
  const step = Math.max(1, Math.round(clip.fps / 30));
  // the last step + 1 frames' world positions, as a ring
  const ring: Float32Array[] = [];
  for (let i = 0; i <= step; i++) ring.push(new Float32Array(3 * n));
  const samples: number[] = [];
  const at = { time: 0 };
  for (let k = 0; k < nf; k++) {
    at.time = k / clip.fps;
    sampleClip(bound, at, pose);
    const worldT = ring[k % (step + 1)];
    computeWorldTransforms(skeleton, pose.t, pose.r, worldT, worldR);
    if (k < step) continue;
    const low = lowestJoint(worldT, exclude);
    if (low < 0) return null;
    const before = ring[(k - step) % (step + 1)];
    const dx = worldT[3 * low] - before[3 * low], dy = worldT[3 * low + 1] - before[3 * low + 1], dz = worldT[3 * low + 2] - before[3 * low + 2];
    if ((Math.sqrt(dx * dx + dy * dy + dz * dz) * clip.fps) / step < STILL_SPEED) samples.push(worldT[3 * low + 1]);
  }
  return samples.length >= MIN_STILL_FRAMES ? { height: median(samples), stillFrames: samples.length } : null;
}

/**
 * Sets the rest height of each root in `roots` so that the lowest rest joint of the skeleton
 * (outside `exclude`) stands at `height`. Writes `skeleton.restT`.
 */
export function standRestAt(skeleton: SkeletonDef, roots: readonly number[], exclude: Uint8Array, height: number): void {
  const n = skeleton.parents.length;
  const worldT = new Float32Array(3 * n), worldR = new Float32Array(4 * n);
  for (const root of roots) {
    computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, worldT, worldR);
    let lowest = Infinity;
    for (let j = 0; j < n; j++) {
      if (exclude[j] === 1) continue;
      let r = j;
      while (skeleton.parents[r] >= 0) r = skeleton.parents[r];
      if (r === root && worldT[3 * j + 1] < lowest) lowest = worldT[3 * j + 1];
    }
    if (Number.isFinite(lowest)) skeleton.restT[3 * root + 1] += height - lowest;
  }
}
