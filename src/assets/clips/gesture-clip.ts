/**
 * Upper-body gesture clips: keyframed {@link UpperPose}s (plus an optional procedural layer
 * for oscillations) from the neutral pose back to it. They never touch the hips or the legs:
 * the recorder is told to throw if they do, so a gesture blends over any lower body. A
 * gesture lists every upper-body joint it holds away from rest, the relaxed arms of a nod
 * included: played on an upper-body shadow, no joint of it falls back to the T-pose.
 */
import type { ClipDef, ClipEvent } from '../../core/clip/index.ts';
import { namedMask } from '../../core/skeleton/index.ts';
import { createKeyedTrack, smoothstep, type Key } from './keyed.ts';
import { recordClip } from './recorder.ts';
import type { ClipRig } from './rig.ts';
import { neutralUpperPose, UPPER_FIELDS, writeUpperBody, type UpperField, type UpperPose } from './upper-body.ts';

/** What a gesture is made of. */
export interface GestureSpec {
  readonly duration: number;
  readonly keys: readonly Key<UpperField>[];
  /** Adds oscillations on top of the keyed pose at time t (optional). */
  readonly layer?: (t: number, pose: UpperPose) => void;
  readonly events?: readonly ClipEvent[];
}

const FPS = 30;

/** 0 before `a`, 1 between `a + ramp` and `b - ramp`, 0 after `b`, smooth in between. */
export function plateau(t: number, a: number, b: number, ramp: number): number {
  return smoothstep((t - a) / ramp) * (1 - smoothstep((t - (b - ramp)) / ramp));
}

/** Builds one gesture clip. Bind-time: allocates. */
export function createGestureClip(rig: ClipRig, name: string, spec: GestureSpec): ClipDef {
  const track = createKeyedTrack<UpperField>(UPPER_FIELDS, neutralUpperPose(), spec.keys);
  const pose = neutralUpperPose();
  const rec = recordClip(rig, name, FPS, spec.duration, (r, t) => {
    track.sample(t, pose);
    spec.layer?.(t, pose);
    writeUpperBody(rig, pose, r.localR);
  });
  return rec.finish({
    loop: false, forbidden: namedMask(rig.skeleton, 'lowerBody'),
    ...(spec.events ? { events: spec.events } : {}),
  });
}
