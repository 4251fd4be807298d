/**
 * Sitting down on, sitting on and standing up from a seat 0.45 m high.
 *
 * Geometry (character frame of all three clips, the root where the character stood):
 * the character stands with its back to the seat, feet flat at their rest places; the
 * seat point, the point on the seat surface below the hips when seated, is
 * (0, SEAT_HEIGHT, -seatBack): behind the root by about a thigh's length. Seated, the hips
 * joint is `hipsAboveSeat` above the seat point: the hip joints' drop below the hips joint
 * plus 8 cm (reference size) of buttock below the hip joints. The feet never move.
 */
import type { ClipDef } from '../../core/clip/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { createBodyTrack, neutralBodyPose, writeBody, type BodyField, type BodyPose } from './body.ts';
import { idleUpper } from './idle.ts';
import { DEG, type Key } from './keyed.ts';
import { recordClip } from './recorder.ts';
import { createClipRig, type ClipRig } from './rig.ts';
import { standingHipsHeight } from './stance.ts';
import { arm } from './upper-body.ts';

/** The seat height the sit clips are made for, metres above the floor. */
export const SEAT_HEIGHT = 0.45;

/** Where the seat is for a skeleton, in the sit clips' character frame (metres). */
export interface SitGeometry {
  readonly seatHeight: number;
  /** The seat point: on the seat surface, below the seated hips joint. */
  readonly seatPoint: readonly [number, number, number];
  /** Seated, the hips joint's height above the seat point. */
  readonly hipsAboveSeat: number;
  /** Seated, the hips joint's height above the floor: seatHeight + hipsAboveSeat. */
  readonly seatedHipsHeight: number;
}

function geometry(rig: ClipRig): SitGeometry {
  const hipsAboveSeat = rig.hipsHeight - rig.legHeight + 0.08 * rig.scale;
  const back = 0.95 * 0.5 * (rig.legs[0].thighLength + rig.legs[1].thighLength);
  return { seatHeight: SEAT_HEIGHT, seatPoint: [0, SEAT_HEIGHT, -back], hipsAboveSeat, seatedHipsHeight: SEAT_HEIGHT + hipsAboveSeat };
}

/** The sit clips' seat geometry for `skeleton` (see the module comment). Bind-time: allocates. */
export function sitGeometry(skeleton: SkeletonDef): SitGeometry {
  return geometry(createClipRig(skeleton));
}

const FPS = 30;
const SIT_DURATION = 2.0;
/** When the hips touch the seat while sitting down. */
const TOUCH = 1.3;

/** Hands resting on the thighs, torso upright over a pelvis tilted back a little. */
function seatedPose(rig: ClipRig, g: SitGeometry): Partial<BodyPose> {
  const hands = { ArmOut: 10 * DEG, ArmFwd: 12 * DEG, ArmTwist: 12 * DEG, Elbow: 58 * DEG, Forearm: 75 * DEG, WristFlex: -5 * DEG };
  return {
    hipsY: g.seatedHipsHeight, hipsZ: g.seatPoint[2], hipsPitch: -6 * DEG, spinePitch: 9 * DEG, neckPitch: 2 * DEG,
    ...arm('l', hands), ...arm('r', hands),
  };
}

/** The sit-down keys (time forward); stand-up plays them backward. */
function sitKeys(rig: ClipRig, g: SitGeometry): Key<BodyField>[] {
  const stand = standingHipsHeight(rig);
  const back = g.seatPoint[2];
  const reachOut = { ArmFwd: 30 * DEG, Elbow: 30 * DEG, ArmOut: 12 * DEG };
  return [
    { t: 0 },
    { t: 0.35, v: { hipsY: stand - 0.03 * rig.scale, hipsZ: 0.08 * back, hipsPitch: 14 * DEG, spinePitch: 10 * DEG, neckPitch: -8 * DEG } },
    {
      t: 0.85, v: {
        hipsY: 0.55 * stand + 0.45 * g.seatedHipsHeight, hipsZ: 0.6 * back, hipsPitch: 30 * DEG, spinePitch: 18 * DEG,
        neckPitch: -20 * DEG, ...arm('l', reachOut), ...arm('r', reachOut),
      },
    },
    { t: TOUCH, v: { hipsY: g.seatedHipsHeight, hipsZ: back, hipsPitch: 18 * DEG, spinePitch: 16 * DEG, neckPitch: -14 * DEG } },
    { t: SIT_DURATION, v: seatedPose(rig, g) },
  ];
}

/** Sit down (2 s): lean forward, lower the hips back onto the seat, sit up. Event `seated`. */
export function createSitDownClip(rig: ClipRig): ClipDef {
  const g = geometry(rig);
  const track = createBodyTrack(neutralBodyPose(standingHipsHeight(rig)), sitKeys(rig, g));
  const pose = neutralBodyPose(0);
  const rec = recordClip(rig, 'sit-down', FPS, SIT_DURATION, (r, t) => writeBody(rig, track.sample(t, pose), r));
  return rec.finish({ loop: false, events: [{ name: 'seated', time: TOUCH }] });
}

/** Stand up (2 s): sit-down played backward. Event `seatLeft` when the hips leave the seat. */
export function createStandUpClip(rig: ClipRig): ClipDef {
  const g = geometry(rig);
  const track = createBodyTrack(neutralBodyPose(standingHipsHeight(rig)), sitKeys(rig, g));
  const pose = neutralBodyPose(0);
  const rec = recordClip(rig, 'stand-up', FPS, SIT_DURATION, (r, t) => writeBody(rig, track.sample(SIT_DURATION - t, pose), r));
  return rec.finish({ loop: false, events: [{ name: 'seatLeft', time: SIT_DURATION - TOUCH }] });
}

const SIT_IDLE_DURATION = 8;

/** Sitting (8 s loop): the seated pose with breathing and a drifting gaze. */
export function createSitIdleClip(rig: ClipRig): ClipDef {
  const g = geometry(rig);
  const base = { ...neutralBodyPose(0), ...seatedPose(rig, g) } as BodyPose;
  const pose = { ...base };
  const rec = recordClip(rig, 'sit-idle', FPS, SIT_IDLE_DURATION, (r, t) => {
    Object.assign(pose, base);
    idleUpper(t, SIT_IDLE_DURATION, pose);
    writeBody(rig, pose, r);
  });
  return rec.finish({ loop: true });
}
