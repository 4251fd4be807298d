/**
 * A clip played on a skeleton and measured frame by frame: the heights of the hips, the
 * head and each foot's sole, and where the feet are. What `npm run inspect -- --retarget`
 * reports and what the import tests hold to their bounds. Bake-time code: allocates its
 * result once, then loops without allocating.
 *
 * Heights are metres above y = 0, the floor every importer and the built-in humanoid
 * stand on at rest. A foot's **sole height** is the lower of its ankle (the `foot` joint)
 * and its ball (the `toes` joint, where mapped), each less its rest height: 0 while the
 * foot stands as it does at rest, still 0 when the heel lifts and the ball stays down.
 */
import { bindClip, sampleClip, type ClipDef } from '../../core/clip/index.ts';
import { createPose } from '../../core/pose/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../core/skeleton/index.ts';

/** Per-frame measurements of a clip on a skeleton; every array has `nFrames` entries (x3 for positions). */
export interface ClipTrace {
  /** Sampling rate, Hz. */
  readonly fps: number;
  readonly nFrames: number;
  /** The hips joint's height. */
  readonly hipsY: Float64Array;
  /** The hips joint's model-space position, 3 floats per frame. */
  readonly hips: Float64Array;
  /** The head joint's height (the neck's where the skeleton has no head joint). */
  readonly headY: Float64Array;
  /** Per foot (0 left, 1 right): the ankle's model-space position, 3 floats per frame. */
  readonly ankle: readonly [Float64Array, Float64Array];
  /** Per foot: the ball's (toes joint) position, or the ankle's without toes, 3 floats per frame. */
  readonly ball: readonly [Float64Array, Float64Array];
  /** Per foot: the sole height (see the module comment). */
  readonly sole: readonly [Float64Array, Float64Array];
  /** The lower of the two soles per frame. */
  readonly lowestSole: Float64Array;
  /** Rest heights of the hips, the head (or neck) and the ankles. */
  readonly rest: { readonly hipsY: number; readonly headY: number; readonly ankleY: readonly [number, number] };
  /** False where a position came out NaN or infinite (the rest are then unreliable). */
  readonly finite: boolean;
}

/** Options for {@link traceClip}. */
export interface TraceOptions {
  /** Sampling rate, Hz. Default 30. */
  fps?: number;
}

/** The joints a trace reads; throws a programmer error where the skeleton lacks them. */
function traceJoints(skeleton: SkeletonDef): { hips: number; head: number; feet: [number, number]; balls: [number, number] } {
  const h = skeleton.humanoid;
  const head = h.head ?? h.neck;
  if (h.hips === undefined || head === undefined || h.leftFoot === undefined || h.rightFoot === undefined) {
    throw new Error('[merge] traceClip needs a skeleton with hips, a head or neck and both feet');
  }
  return { hips: h.hips, head, feet: [h.leftFoot, h.rightFoot], balls: [h.leftToes ?? h.leftFoot, h.rightToes ?? h.rightFoot] };
}

/**
 * Plays `clip` on `skeleton` from its rest pose at `options.fps` (default 30 Hz) over the
 * clip's duration, first frame to last (a loop is not wrapped), and measures each frame.
 * The skeleton needs hips, a head or neck and both feet in its humanoid map (else throws).
 */
export function traceClip(skeleton: SkeletonDef, clip: ClipDef, options: TraceOptions = {}): ClipTrace {
  const fps = options.fps ?? 30;
  const j = traceJoints(skeleton);
  const duration = clip.nFrames > 1 ? (clip.nFrames - 1) / clip.fps : 0;
  const nFrames = Math.floor(duration * fps + 1e-6) + 1;
  const n = skeleton.parents.length;
  const bound = bindClip({ ...clip, loop: false }, skeleton);
  const pose = createPose(skeleton);
  const at = { time: 0 };
  const worldT = new Float32Array(3 * n), worldR = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, worldT, worldR);
  const restBall = [worldT[3 * j.balls[0] + 1], worldT[3 * j.balls[1] + 1]];
  const rest = { hipsY: worldT[3 * j.hips + 1], headY: worldT[3 * j.head + 1], ankleY: [worldT[3 * j.feet[0] + 1], worldT[3 * j.feet[1] + 1]] as const };
  const trace = {
    fps, nFrames,
    hipsY: new Float64Array(nFrames), hips: new Float64Array(3 * nFrames), headY: new Float64Array(nFrames),
    ankle: [new Float64Array(3 * nFrames), new Float64Array(3 * nFrames)] as const,
    ball: [new Float64Array(3 * nFrames), new Float64Array(3 * nFrames)] as const,
    sole: [new Float64Array(nFrames), new Float64Array(nFrames)] as const,
    lowestSole: new Float64Array(nFrames), rest, finite: true,
  };
  for (let k = 0; k < nFrames; k++) {
    pose.t.set(skeleton.restT);
    pose.r.set(skeleton.restR);
    at.time = k / fps;
    sampleClip(bound, at, pose);
    computeWorldTransforms(skeleton, pose.t, pose.r, worldT, worldR);
    for (let i = 0; i < worldT.length; i++) if (!Number.isFinite(worldT[i])) trace.finite = false;
    trace.hipsY[k] = worldT[3 * j.hips + 1];
    for (let e = 0; e < 3; e++) trace.hips[3 * k + e] = worldT[3 * j.hips + e];
    trace.headY[k] = worldT[3 * j.head + 1];
    let lowest = Infinity;
    for (let f = 0; f < 2; f++) {
      const a = 3 * j.feet[f], b = 3 * j.balls[f];
      for (let e = 0; e < 3; e++) { trace.ankle[f][3 * k + e] = worldT[a + e]; trace.ball[f][3 * k + e] = worldT[b + e]; }
      const sole = Math.min(worldT[a + 1] - rest.ankleY[f], worldT[b + 1] - restBall[f]);
      trace.sole[f][k] = sole;
      if (sole < lowest) lowest = sole;
    }
    trace.lowestSole[k] = lowest;
  }
  return trace;
}

/** [min, max] of the values. */
export function valueRange(values: Float64Array): [number, number] {
  let lo = Infinity, hi = -Infinity;
  for (let i = 0; i < values.length; i++) { if (values[i] < lo) lo = values[i]; if (values[i] > hi) hi = values[i]; }
  return [lo, hi];
}
