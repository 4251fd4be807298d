/**
 * Conversational gestures and object hand-offs: three distinct speech beats (each with a
 * `stroke` event at every accent, for lining up with speech), a phone held to the ear, and
 * handing an object over / taking one (right hand; `release` and `grab` mark the moment the
 * object changes hands, with the hand about 0.4 m in front of the body at waist height).
 */
import { DEG } from './keyed.ts';
import type { GestureSpec } from './gesture-clip.ts';
import { arm } from './upper-body.ts';

const PALMS_UP = { ArmFwd: 28 * DEG, ArmOut: 16 * DEG, Elbow: 78 * DEG, Forearm: -75 * DEG, WristFlex: -12 * DEG, Index: 6 * DEG, Fingers: 10 * DEG, Thumb: 6 * DEG };

/** Both hands open, palms up, offering an idea: two downward accents. */
const BEAT_OPEN_PALMS: GestureSpec = {
  duration: 2.2,
  keys: [
    { t: 0 },
    { t: 0.45, v: { ...arm('l', PALMS_UP), ...arm('r', PALMS_UP), spinePitch: 3 * DEG, neckPitch: -3 * DEG } },
    { t: 0.75, v: { ...arm('l', { ...PALMS_UP, Elbow: 62 * DEG, ArmOut: 20 * DEG }), ...arm('r', { ...PALMS_UP, Elbow: 62 * DEG, ArmOut: 20 * DEG }), headPitch: 5 * DEG } },
    { t: 1.05, v: { ...arm('l', PALMS_UP), ...arm('r', PALMS_UP), headPitch: 0 } },
    { t: 1.35, v: { ...arm('l', { ...PALMS_UP, Elbow: 60 * DEG, ArmOut: 22 * DEG }), ...arm('r', { ...PALMS_UP, Elbow: 60 * DEG, ArmOut: 22 * DEG }), headPitch: 4 * DEG } },
    { t: 2.2, reset: true },
  ],
  events: [{ name: 'stroke', time: 0.75 }, { name: 'stroke', time: 1.35 }],
};

const BLADE = { ArmFwd: 32 * DEG, ArmOut: 8 * DEG, ArmTwist: -10 * DEG, Elbow: 95 * DEG, Forearm: -5 * DEG, WristFlex: 0, Index: 5 * DEG, Fingers: 8 * DEG, Thumb: 20 * DEG };
const CHOP = { ...BLADE, Elbow: 62 * DEG, ArmFwd: 38 * DEG, WristFlex: 12 * DEG };

/** The right hand as a vertical blade chopping down three times: emphasis. */
const BEAT_CHOP: GestureSpec = {
  duration: 2.2,
  keys: [
    { t: 0 },
    { t: 0.4, v: { ...arm('r', BLADE), spineYaw: -4 * DEG } },
    { t: 0.6, v: { ...arm('r', CHOP), headPitch: 4 * DEG } },
    { t: 0.85, v: { ...arm('r', BLADE), headPitch: 0 } },
    { t: 1.05, v: { ...arm('r', CHOP), headPitch: 4 * DEG } },
    { t: 1.3, v: { ...arm('r', BLADE), headPitch: 0 } },
    { t: 1.5, v: { ...arm('r', CHOP), headPitch: 5 * DEG } },
    { t: 2.2, reset: true },
  ],
  events: [{ name: 'stroke', time: 0.6 }, { name: 'stroke', time: 1.05 }, { name: 'stroke', time: 1.5 }],
};

const SWEEP_IN = { ArmFwd: 48 * DEG, ArmOut: 0, Elbow: 70 * DEG, ArmTwist: 25 * DEG, Forearm: 85 * DEG, WristFlex: -5 * DEG, Index: 8 * DEG, Fingers: 12 * DEG, Thumb: 10 * DEG };
const SWEEP_OUT = { ...SWEEP_IN, ArmOut: 38 * DEG, ArmFwd: 40 * DEG, ArmTwist: -5 * DEG, Elbow: 40 * DEG };

/** The right hand, palm down, sweeping from the middle out to the side: "all of it". */
const BEAT_SWEEP: GestureSpec = {
  duration: 2.2,
  keys: [
    { t: 0 },
    { t: 0.55, v: { ...arm('r', SWEEP_IN), spineYaw: 6 * DEG, headYaw: 4 * DEG } },
    { t: 1.05, v: { ...arm('r', SWEEP_OUT), spineYaw: -8 * DEG, headYaw: -8 * DEG }, hold: true },
    { t: 1.45, hold: true },
    { t: 2.2, reset: true },
  ],
  events: [{ name: 'stroke', time: 0.8 }],
};

const AT_EAR = { ArmFwd: 50 * DEG, ArmOut: 6 * DEG, ArmTwist: 20 * DEG, Elbow: 156 * DEG, Forearm: -20 * DEG, WristFlex: 10 * DEG, WristSide: 10 * DEG, Index: 35 * DEG, Fingers: 50 * DEG, Thumb: 35 * DEG };

/** The right hand brings a phone to the ear, holds it there (a short call), lowers it. */
const PHONE_TO_EAR: GestureSpec = {
  duration: 3.4,
  keys: [
    { t: 0, v: arm('r', { Fingers: 50 * DEG, Index: 40 * DEG, Thumb: 35 * DEG }) },
    { t: 0.9, v: { ...arm('r', AT_EAR), headRoll: 7 * DEG, headYaw: -4 * DEG, neckPitch: 3 * DEG } },
    { t: 2.5, v: { headRoll: 5 * DEG, headYaw: 5 * DEG }, hold: true },
    { t: 3.4, v: { ...arm('r', { ArmFwd: 3 * DEG, ArmOut: 8 * DEG, ArmTwist: 0, Elbow: 14 * DEG, Forearm: 10 * DEG, WristFlex: 5 * DEG, WristSide: 0 }), headRoll: 0, headYaw: 0, neckPitch: 0 } },
  ],
  events: [{ name: 'phoneAtEar', time: 0.9 }, { name: 'phoneDown', time: 2.5 }],
};

const HOLDING = { Index: 45 * DEG, Fingers: 55 * DEG, Thumb: 35 * DEG };
const OFFERED = { ArmFwd: 56 * DEG, ArmOut: 4 * DEG, ArmTwist: 25 * DEG, Elbow: 24 * DEG, Forearm: -55 * DEG, WristFlex: -8 * DEG };
const LOOK_AT_HAND = { spinePitch: 6 * DEG, neckPitch: 10 * DEG, headYaw: -5 * DEG };

/** Holding an object in the right hand, reach out, let go (`release`), take the hand back. */
const HAND_OVER: GestureSpec = {
  duration: 2.4,
  keys: [
    { t: 0, v: arm('r', HOLDING) },
    { t: 0.35, v: arm('r', { ArmFwd: 20 * DEG, Elbow: 45 * DEG, Forearm: -30 * DEG }) },
    { t: 1.0, v: { ...arm('r', OFFERED), ...LOOK_AT_HAND } },
    { t: 1.2, v: arm('r', { Index: 8 * DEG, Fingers: 10 * DEG, Thumb: 5 * DEG }), hold: true },
    { t: 1.45, v: { neckPitch: 4 * DEG } },
    { t: 2.4, reset: true },
  ],
  events: [{ name: 'offer', time: 0.35 }, { name: 'release', time: 1.1 }],
};

/** Reach out with an open right hand, close it on the object (`grab`), bring it back holding it. */
const TAKE: GestureSpec = {
  duration: 2.4,
  keys: [
    { t: 0 },
    { t: 0.35, v: arm('r', { ArmFwd: 25 * DEG, Elbow: 45 * DEG, Forearm: -35 * DEG, Index: 4 * DEG, Fingers: 6 * DEG, Thumb: 4 * DEG }) },
    { t: 1.0, v: { ...arm('r', OFFERED), ...LOOK_AT_HAND }, hold: true },
    { t: 1.2, v: arm('r', HOLDING), hold: true },
    { t: 2.4, reset: true, v: arm('r', HOLDING) },
  ],
  events: [{ name: 'reach', time: 0.35 }, { name: 'grab', time: 1.1 }],
};

/** The conversational and hand-off gestures by clip name. */
export const CONVERSATION_GESTURES: Readonly<Record<string, GestureSpec>> = {
  'beat-open-palms': BEAT_OPEN_PALMS, 'beat-chop': BEAT_CHOP, 'beat-sweep': BEAT_SWEEP,
  'phone-to-ear': PHONE_TO_EAR, 'hand-over': HAND_OVER, take: TAKE,
};
