/**
 * The upper body as a handful of named angles (radians), and the function that turns them
 * into local joint rotations on a measured skeleton. Gestures, idles and the locomotion arm
 * swing are all authored in these terms, so they share one notion of "arms relaxed".
 *
 * Spine, neck and head: pitch (positive bends forward / nods down), yaw (positive turns
 * left), roll (positive leans right); the spine angles are shared among the spine joints
 * present. Each arm (prefix `l` or `r`; the right one is the mirror image of the left):
 * - Shrug raises the shoulder, Protract brings it forward;
 * - ArmOut is the abduction from hanging straight down (0) toward the side (90 degrees:
 *   horizontal, the T-pose), ArmFwd the flexion forward (90: pointing forward), ArmTwist
 *   the rotation about the upper arm (negative: external, turns the elbow's bend upward);
 * - Elbow flexes the elbow (the forearm comes forward from a hanging arm), Forearm pronates
 *   (positive turns the palm backward from facing the thigh);
 * - WristFlex bends the hand toward the palm, WristSide toward the thumb;
 * - Index, Fingers (middle, ring, little) and Thumb curl each joint of those fingers.
 */
import { qCopy, qFromAxisAngle } from '../../core/math/index.ts';
import { DEG, type Params } from './keyed.ts';
import type { ArmRig, ClipRig, Side } from './rig.ts';
import { qAppendAxis, qAxis, qLocal, qMirrorX, qYawPitchRoll } from './rot.ts';

const ARM_FIELDS = ['Shrug', 'Protract', 'ArmOut', 'ArmFwd', 'ArmTwist', 'Elbow', 'Forearm', 'WristFlex', 'WristSide', 'Index', 'Fingers', 'Thumb'] as const;
type ArmField = (typeof ARM_FIELDS)[number];

/** Every upper-body parameter name. */
export const UPPER_FIELDS = [
  'spinePitch', 'spineYaw', 'spineRoll', 'neckPitch', 'neckYaw', 'neckRoll', 'headPitch', 'headYaw', 'headRoll',
  ...ARM_FIELDS.map((f) => `l${f}` as const), ...ARM_FIELDS.map((f) => `r${f}` as const),
] as const;

/** One upper-body parameter name. */
export type UpperField = (typeof UPPER_FIELDS)[number];

/** An upper-body pose: every parameter, radians. */
export type UpperPose = Params<UpperField>;

/** Relaxed arms for one side: hanging a little away from the body, elbows and fingers soft. */
const RELAXED_ARM: Record<ArmField, number> = {
  Shrug: 0, Protract: 0, ArmOut: 8 * DEG, ArmFwd: 3 * DEG, ArmTwist: 0, Elbow: 14 * DEG, Forearm: 10 * DEG,
  WristFlex: 5 * DEG, WristSide: 0, Index: 12 * DEG, Fingers: 20 * DEG, Thumb: 12 * DEG,
};

/** Both arms in {@link RELAXED_ARM} form, under one prefix each: `arm('l', {...})`. */
export function arm(side: 'l' | 'r', values: Partial<Record<ArmField, number>>): Partial<UpperPose> {
  const out: Partial<UpperPose> = {};
  for (const [f, v] of Object.entries(values)) out[`${side}${f}` as UpperField] = v;
  return out;
}

/** The neutral upper body: upright, arms relaxed down (the start and end of every gesture). */
export function neutralUpperPose(): UpperPose {
  const pose = {} as UpperPose;
  for (const f of UPPER_FIELDS) pose[f] = 0;
  for (const f of ARM_FIELDS) {
    pose[`l${f}`] = RELAXED_ARM[f];
    pose[`r${f}`] = RELAXED_ARM[f];
  }
  return pose;
}

const _q = new Float64Array(4);
const _s = new Float64Array(4);
const _a = new Float64Array(4);

/** Left-equivalent arm rotations for one side's parameters, mirrored for the right side. */
function writeArm(rig: ClipRig, side: Side, p: UpperPose, localR: Float64Array): void {
  const armRig: ArmRig = rig.arms[side];
  const k = side === 0 ? 'l' : 'r';
  const put = (joint: number, q: Float64Array): void => {
    if (joint < 0) return;
    if (side === 1) qMirrorX(_a, 0, q, 0);
    else qCopy(_a, 0, q, 0);
    qCopy(localR, 4 * joint, _a, 0);
  };
  // shoulder S = Ry(-protract) * Rz(shrug)
  qAxis(_s, 0, 1, -p[`${k}Protract`]);
  qAppendAxis(_s, 0, _s, 0, 2, p[`${k}Shrug`]);
  if (armRig.shoulder >= 0) put(armRig.shoulder, _s);
  // upper arm, relative to the chest: Q = Rx(-fwd) * Rz(out - (90 deg + rest elevation)) * Rx(twist)
  qAxis(_q, 0, 0, -p[`${k}ArmFwd`]);
  qAppendAxis(_q, 0, _q, 0, 2, p[`${k}ArmOut`] - (Math.PI / 2 + armRig.restElevation));
  qAppendAxis(_q, 0, _q, 0, 0, p[`${k}ArmTwist`]);
  if (armRig.shoulder >= 0) qLocal(_q, 0, _s, 0, _q, 0);
  put(armRig.upperArm, _q);
  qAxis(_q, 0, 1, -p[`${k}Elbow`]);
  qAppendAxis(_q, 0, _q, 0, 0, p[`${k}Forearm`]);
  put(armRig.lowerArm, _q);
  qAxis(_q, 0, 2, -p[`${k}WristFlex`]);
  qAppendAxis(_q, 0, _q, 0, 1, -p[`${k}WristSide`]);
  put(armRig.hand, _q);
  // fingers curl about their own measured axes (already per side: not mirrored)
  for (const f of armRig.fingers) {
    const angle = f.group === 0 ? p[`${k}Index`] : f.group === 1 ? p[`${k}Fingers`] : p[`${k}Thumb`];
    qFromAxisAngle(_q, 0, f.axis[0], f.axis[1], f.axis[2], angle);
    qCopy(localR, 4 * f.joint, _q, 0);
  }
}

/**
 * Writes the upper-body pose into a scratch pose's local rotations (spine chain, neck, head,
 * shoulders, arms, hands, fingers present on the skeleton). Allocates: no.
 */
export function writeUpperBody(rig: ClipRig, p: UpperPose, localR: Float64Array): void {
  const chain = rig.spineChain;
  const share = 1 / chain.length;
  for (const j of chain) {
    qYawPitchRoll(_q, 0, p.spineYaw * share, p.spinePitch * share, p.spineRoll * share);
    qCopy(localR, 4 * j, _q, 0);
  }
  if (rig.neck >= 0) {
    qYawPitchRoll(_q, 0, p.neckYaw, p.neckPitch, p.neckRoll);
    qCopy(localR, 4 * rig.neck, _q, 0);
    qYawPitchRoll(_q, 0, p.headYaw, p.headPitch, p.headRoll);
  } else {
    qYawPitchRoll(_q, 0, p.headYaw + p.neckYaw, p.headPitch + p.neckPitch, p.headRoll + p.neckRoll);
  }
  qCopy(localR, 4 * rig.head, _q, 0);
  writeArm(rig, 0, p, localR);
  writeArm(rig, 1, p, localR);
}
