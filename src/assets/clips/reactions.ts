/**
 * Whole-body one-shots on the spot: a jump in place (vertical, no travel) and a flinch.
 *
 * Jump (1.8 s): crouch with the arms swinging back, push off rolling onto the balls of the
 * feet, 0.4 s of flight (a ballistic hips path, about 0.2 m up), land on the balls of the
 * feet, absorb and stand. Events `takeoff`, `land` and a footstep per foot at landing; its
 * foot contacts are the two ground phases of each foot.
 */
import type { ClipDef } from '../../core/clip/index.ts';
import { createBodyTrack, neutralBodyPose, writeBody, type BodyPose } from './body.ts';
import { bump, DEG, hermite, smoothstep } from './keyed.ts';
import { createFootTarget, type FootTarget } from './leg-ik.ts';
import { recordClip } from './recorder.ts';
import type { ClipRig, Side } from './rig.ts';
import { rotateX } from './rot.ts';
import { stanceCeiling, standingHipsHeight } from './stance.ts';
import { arm } from './upper-body.ts';

const FPS = 30;
const GRAVITY = 9.81;

const CROUCH_END = 0.4;
const TAKEOFF = 0.6;
const FLIGHT = 0.4;
const LAND = TAKEOFF + FLIGHT;
const ABSORB_END = LAND + 0.2;
const JUMP_DURATION = 1.8;
/** Rolling onto the balls of the feet before take-off, and back onto the heels after landing. */
const ROLL = 0.12;
const ROLL_ANGLE = 35 * DEG;

const _v = new Float64Array(3);

/** A foot with its ball at rest and the heel raised by `pitch`. */
function rolledFoot(rig: ClipRig, side: Side, pitch: number, target: FootTarget): FootTarget {
  const leg = rig.legs[side];
  rotateX(_v, 0, leg.toeOffset, 0, pitch);
  for (let a = 0; a < 3; a++) target.ankle[a] = leg.restBall[a] - _v[a];
  target.yaw = 0; target.pitch = pitch; target.toeBend = -pitch;
  return target;
}

/** Builds the jump. Bind-time: allocates. */
export function createJumpClip(rig: ClipRig): ClipDef {
  const s = rig.scale;
  const stand = standingHipsHeight(rig);
  const crouch = stand - 0.16 * s;
  const absorb = stand - 0.12 * s;
  const feet: [FootTarget, FootTarget] = [createFootTarget(), createFootTarget()];
  // take-off height: the legs (nearly) straight over feet rolled onto their balls
  rolledFoot(rig, 0, ROLL_ANGLE, feet[0]);
  rolledFoot(rig, 1, ROLL_ANGLE, feet[1]);
  const takeoffY = stanceCeiling(rig, Float64Array.of(0, 0, 0), Float64Array.of(0, 0, 0, 1), 0.99, feet);
  const v0 = (GRAVITY * FLIGHT) / 2;
  const hipsY = (t: number): number => {
    if (t < CROUCH_END) return stand + (crouch - stand) * smoothstep(t / CROUCH_END);
    if (t < TAKEOFF) return hermite(crouch, 0, takeoffY, v0 * (TAKEOFF - CROUCH_END), (t - CROUCH_END) / (TAKEOFF - CROUCH_END));
    if (t < LAND) { const u = t - TAKEOFF; return takeoffY + v0 * u - 0.5 * GRAVITY * u * u; }
    if (t < ABSORB_END) return hermite(takeoffY, -v0 * (ABSORB_END - LAND), absorb, 0, (t - LAND) / (ABSORB_END - LAND));
    return absorb + (stand - absorb) * smoothstep((t - ABSORB_END) / (JUMP_DURATION - ABSORB_END));
  };
  const footAt = (side: Side, t: number, target: FootTarget): void => {
    if (t < TAKEOFF - ROLL) rolledFoot(rig, side, 0, target);
    else if (t < TAKEOFF) rolledFoot(rig, side, ROLL_ANGLE * smoothstep((t - (TAKEOFF - ROLL)) / ROLL), target);
    else if (t < LAND) {
      // in the air: the rolled foot follows the hips, knees tucking up a little
      rolledFoot(rig, side, ROLL_ANGLE, target);
      const u = (t - TAKEOFF) / FLIGHT;
      target.ankle[1] += hipsY(t) - takeoffY + 0.1 * s * bump(u, 0.5);
      target.toeBend = -ROLL_ANGLE * (1 - bump(u, 0.5));
    } else if (t < LAND + ROLL) rolledFoot(rig, side, ROLL_ANGLE * (1 - smoothstep((t - LAND) / ROLL)), target);
    else rolledFoot(rig, side, 0, target);
  };
  const swingBack = { ArmFwd: -45 * DEG, Elbow: 25 * DEG, ArmOut: 12 * DEG };
  const swingUp = { ArmFwd: 110 * DEG, Elbow: 25 * DEG, ArmOut: 15 * DEG };
  const track = createBodyTrack(neutralBodyPose(stand), [
    { t: 0 },
    { t: CROUCH_END, v: { hipsPitch: 18 * DEG, hipsZ: -0.04 * s, spinePitch: 14 * DEG, neckPitch: -18 * DEG, ...arm('l', swingBack), ...arm('r', swingBack) } },
    { t: TAKEOFF, v: { hipsPitch: 2 * DEG, hipsZ: 0, spinePitch: -2 * DEG, neckPitch: 0, ...arm('l', swingUp), ...arm('r', swingUp) } },
    { t: LAND, v: { hipsPitch: 4 * DEG, spinePitch: 4 * DEG, ...arm('l', { ArmFwd: 50 * DEG, Elbow: 30 * DEG }), ...arm('r', { ArmFwd: 50 * DEG, Elbow: 30 * DEG }) } },
    { t: ABSORB_END, v: { hipsPitch: 14 * DEG, hipsZ: -0.03 * s, spinePitch: 12 * DEG, neckPitch: -12 * DEG, ...arm('l', { ArmFwd: 35 * DEG }), ...arm('r', { ArmFwd: 35 * DEG }) } },
    { t: JUMP_DURATION, reset: true },
  ]);
  const pose = neutralBodyPose(0) as BodyPose;
  const rec = recordClip(rig, 'jump', FPS, JUMP_DURATION, (r, t) => {
    track.sample(t, pose);
    pose.hipsY = hipsY(t);
    footAt(0, t, feet[0]);
    footAt(1, t, feet[1]);
    writeBody(rig, pose, r, feet);
  });
  return rec.finish({
    loop: false,
    events: [
      { name: 'takeoff', time: TAKEOFF }, { name: 'land', time: LAND },
      { name: 'footstepLeft', time: LAND }, { name: 'footstepRight', time: LAND },
    ],
    footContacts: [
      { foot: 'left', start: 0, end: TAKEOFF }, { foot: 'right', start: 0, end: TAKEOFF },
      { foot: 'left', start: LAND, end: JUMP_DURATION }, { foot: 'right', start: LAND, end: JUMP_DURATION },
    ],
  });
}

const FLINCH_DURATION = 1.3;
/** The moment the flinch is most pulled in. */
const RECOIL = 0.12;

/**
 * Flinch (1.3 s): a sudden recoil from something in front and to the right: the torso pulls
 * back and turns away, the head ducks away, both forearms come up to guard, the knees dip;
 * then a slower recovery. Event `recoil` at the peak. Feet stay planted.
 */
export function createFlinchClip(rig: ClipRig): ClipDef {
  const s = rig.scale;
  const stand = standingHipsHeight(rig);
  const guard = { ArmFwd: 65 * DEG, ArmOut: 22 * DEG, ArmTwist: -20 * DEG, Elbow: 115 * DEG, Forearm: -10 * DEG, Shrug: 10 * DEG, WristFlex: -15 * DEG, Fingers: 35 * DEG, Index: 30 * DEG };
  const LOWERING = { ArmFwd: 25 * DEG, ArmOut: 12 * DEG, ArmTwist: 0, Elbow: 50 * DEG, Forearm: 10 * DEG, Shrug: 2 * DEG, WristFlex: 0 };
  const recoil: Partial<BodyPose> = {
    hipsY: stand - 0.05 * s, hipsZ: -0.03 * s, hipsPitch: -3 * DEG, hipsYaw: 6 * DEG,
    spinePitch: -10 * DEG, spineYaw: 14 * DEG, spineRoll: 4 * DEG, neckPitch: 14 * DEG, headYaw: 22 * DEG, headPitch: 8 * DEG, headRoll: 6 * DEG,
    ...arm('l', guard), ...arm('r', { ...guard, ArmFwd: 75 * DEG, Elbow: 105 * DEG }),
  };
  const track = createBodyTrack(neutralBodyPose(stand), [
    { t: 0 },
    { t: RECOIL, v: recoil, hold: true },
    { t: 0.3, v: { hipsY: stand - 0.055 * s, spinePitch: -8 * DEG } },
    { t: 0.7, v: { hipsY: stand - 0.025 * s, hipsZ: -0.01 * s, spineYaw: 6 * DEG, headYaw: 10 * DEG, ...arm('l', LOWERING), ...arm('r', LOWERING) } },
    { t: FLINCH_DURATION, reset: true },
  ]);
  const pose = neutralBodyPose(0) as BodyPose;
  const rec = recordClip(rig, 'flinch', FPS, FLINCH_DURATION, (r, t) => writeBody(rig, track.sample(t, pose), r));
  return rec.finish({ loop: false, events: [{ name: 'recoil', time: RECOIL }] });
}
