/**
 * A whole-body pose for keyframed clips standing on both feet (sit, flinch, jump): the
 * upper-body angles plus the hips' position (metres, character frame) and rotation
 * (radians), written through the stance IK so the feet stay where they are put.
 */
import { createKeyedTrack, type Key, type KeyedTrack } from './keyed.ts';
import type { FootTarget } from './leg-ik.ts';
import type { ClipRecorder } from './recorder.ts';
import type { ClipRig } from './rig.ts';
import { qYawPitchRoll } from './rot.ts';
import { writeStance } from './stance.ts';
import { neutralUpperPose, UPPER_FIELDS, writeUpperBody, type UpperField, type UpperPose } from './upper-body.ts';

/** The hips' fields: position and yaw / pitch / roll (conventions of rot.ts). */
export const HIPS_FIELDS = ['hipsX', 'hipsY', 'hipsZ', 'hipsYaw', 'hipsPitch', 'hipsRoll'] as const;

/** Every field of a {@link BodyPose}. */
export const BODY_FIELDS = [...UPPER_FIELDS, ...HIPS_FIELDS] as const;

/** One field of a {@link BodyPose}. */
export type BodyField = UpperField | (typeof HIPS_FIELDS)[number];

/** The upper body and the hips. */
export type BodyPose = UpperPose & Record<(typeof HIPS_FIELDS)[number], number>;

/** A neutral body with the hips upright at (0, hipsY, 0). */
export function neutralBodyPose(hipsY: number): BodyPose {
  return { ...neutralUpperPose(), hipsX: 0, hipsY, hipsZ: 0, hipsYaw: 0, hipsPitch: 0, hipsRoll: 0 };
}

/** A keyed track over body poses, starting from `base`. */
export function createBodyTrack(base: BodyPose, keys: readonly Key<BodyField>[]): KeyedTrack<BodyField> {
  return createKeyedTrack<BodyField>(BODY_FIELDS, base, keys);
}

const _t = new Float64Array(3);
const _r = new Float64Array(4);

/**
 * Writes `pose` into the recorder's scratch frame: the hips, both legs by IK (feet flat at
 * rest, or `feet`), and the upper body. Allocates: no.
 */
export function writeBody(rig: ClipRig, pose: BodyPose, rec: ClipRecorder, feet?: readonly [FootTarget, FootTarget]): void {
  _t[0] = pose.hipsX; _t[1] = pose.hipsY; _t[2] = pose.hipsZ;
  qYawPitchRoll(_r, 0, pose.hipsYaw, pose.hipsPitch, pose.hipsRoll);
  rec.setHips(_t, _r);
  writeStance(rig, _t, _r, rec.localR, feet);
  writeUpperBody(rig, pose, rec.localR);
}
