/**
 * Gestures with the arms and the head: wave, point, beckon, shrug, nod, head shake. Each
 * starts and ends in the neutral upper body. The right hand does the one-handed ones.
 */
import { DEG } from './keyed.ts';
import type { GestureSpec } from './gesture-clip.ts';
import { plateau } from './gesture-clip.ts';
import { arm } from './upper-body.ts';

const TAU = 2 * Math.PI;

/** Right hand up beside the head, palm forward, the forearm swinging side to side at 2.2 Hz. */
const WAVE: GestureSpec = {
  duration: 2.4,
  keys: [
    { t: 0 },
    { t: 0.5, v: { ...arm('r', { ArmOut: 72 * DEG, ArmFwd: 18 * DEG, ArmTwist: -80 * DEG, Elbow: 100 * DEG, Forearm: -15 * DEG, WristFlex: -10 * DEG, Index: 4 * DEG, Fingers: 6 * DEG, Thumb: 8 * DEG }), spineRoll: -3 * DEG, headRoll: 4 * DEG, headYaw: -4 * DEG } },
    { t: 1.85, hold: true },
    { t: 2.4, reset: true },
  ],
  layer: (t, p) => {
    const w = plateau(t, 0.45, 1.9, 0.2);
    const s = Math.sin(TAU * 2.2 * (t - 0.5));
    p.rArmTwist += 20 * DEG * w * s;
    p.rWristSide += 8 * DEG * w * s;
  },
};

/** The right index finger pointing straight ahead at shoulder height. Event `pointing` on arrival. */
const POINT: GestureSpec = {
  duration: 2.2,
  keys: [
    { t: 0 },
    { t: 0.5, v: { ...arm('r', { ArmFwd: 80 * DEG, ArmOut: 10 * DEG, Elbow: 6 * DEG, Forearm: 70 * DEG, WristFlex: 0, Index: 0, Fingers: 85 * DEG, Thumb: 40 * DEG }), spineYaw: -6 * DEG, neckPitch: -2 * DEG, headYaw: -4 * DEG } },
    { t: 1.5, hold: true },
    { t: 2.2, reset: true },
  ],
  events: [{ name: 'pointing', time: 0.5 }],
};

/** "Come here": the right forearm up and forward, palm up, the fingers curling in twice. */
const BECKON: GestureSpec = {
  duration: 2.4,
  keys: [
    { t: 0 },
    { t: 0.45, v: { ...arm('r', { ArmFwd: 35 * DEG, ArmOut: 12 * DEG, Elbow: 85 * DEG, Forearm: -75 * DEG, WristFlex: -10 * DEG, Index: 10 * DEG, Fingers: 15 * DEG, Thumb: 10 * DEG }), headRoll: 5 * DEG, neckPitch: -3 * DEG } },
    { t: 1.95, hold: true },
    { t: 2.4, reset: true },
  ],
  layer: (t, p) => {
    const w = plateau(t, 0.45, 1.95, 0.15);
    const c = 0.5 - 0.5 * Math.cos(TAU * 1.5 * (t - 0.45)); // three curls
    p.rIndex += 70 * DEG * w * c;
    p.rFingers += 65 * DEG * w * c;
    p.rWristFlex += 25 * DEG * w * c;
    p.rElbow += 10 * DEG * w * c;
  },
};

const SHRUG_ARM = { Shrug: 14 * DEG, ArmOut: 22 * DEG, ArmFwd: 12 * DEG, Elbow: 80 * DEG, Forearm: -80 * DEG, WristFlex: -10 * DEG, Index: 4 * DEG, Fingers: 6 * DEG, Thumb: 4 * DEG };

/** Both shoulders up, forearms out with the palms up, the head tipped. */
const SHRUG: GestureSpec = {
  duration: 1.8,
  keys: [
    { t: 0 },
    { t: 0.55, v: { ...arm('l', SHRUG_ARM), ...arm('r', SHRUG_ARM), headRoll: 8 * DEG, neckPitch: -4 * DEG, spinePitch: -2 * DEG } },
    { t: 1.0, hold: true },
    { t: 1.8, reset: true },
  ],
};

/** Two nods, the second smaller. */
const NOD: GestureSpec = {
  duration: 1.4,
  keys: [
    { t: 0 },
    { t: 0.3, v: { headPitch: 14 * DEG, neckPitch: 5 * DEG } },
    { t: 0.6, v: { headPitch: -2 * DEG, neckPitch: 0 } },
    { t: 0.88, v: { headPitch: 10 * DEG, neckPitch: 3 * DEG } },
    { t: 1.4, reset: true },
  ],
};

/** Three swings of the head, dying away. */
const HEAD_SHAKE: GestureSpec = {
  duration: 1.7,
  keys: [
    { t: 0 },
    { t: 0.25, v: { headYaw: 20 * DEG, neckYaw: 8 * DEG } },
    { t: 0.58, v: { headYaw: -20 * DEG, neckYaw: -8 * DEG } },
    { t: 0.9, v: { headYaw: 16 * DEG, neckYaw: 6 * DEG } },
    { t: 1.2, v: { headYaw: -10 * DEG, neckYaw: -3 * DEG } },
    { t: 1.7, reset: true },
  ],
};

/** The arm-and-head gestures by clip name. */
export const GESTURES: Readonly<Record<string, GestureSpec>> = {
  wave: WAVE, point: POINT, beckon: BECKON, shrug: SHRUG, nod: NOD, 'head-shake': HEAD_SHAKE,
};
