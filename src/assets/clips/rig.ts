/**
 * What the clip authors need to know about a skeleton, measured once from its rest pose:
 * leg and arm segments, ankle and toe heights, finger curl axes, the spine chain. Every clip
 * is generated from these numbers, so proportions come from the skeleton, never from
 * constants (lengths in the clips are written as multiples of {@link ClipRig.scale}).
 *
 * Assumes what the built-in and reference humanoids guarantee: identity rest rotations,
 * a T-pose facing +Z with Y up, metres, and the rest pose standing on the floor y = 0.
 */
import { computeWorldTransforms, type HumanoidBoneName, type SkeletonDef } from '../../core/skeleton/index.ts';

/** Which side: 0 = left (+X), 1 = right (-X). */
export type Side = 0 | 1;

/** One leg, measured at rest (vectors in the character frame, metres). */
export interface LegRig {
  readonly upperLeg: number;
  readonly lowerLeg: number;
  readonly foot: number;
  /** The toes joint, or -1. */
  readonly toes: number;
  /** Hip joint offset from the hips joint (the upper leg's rest translation). */
  readonly hipOffset: Float64Array;
  /** Hip to knee (the lower leg's rest translation) and knee to ankle (the foot's). */
  readonly thigh: Float64Array;
  readonly shin: Float64Array;
  readonly thighLength: number;
  readonly shinLength: number;
  /** Ankle (foot joint) to the ball of the foot (the toes joint, or a stand-in). */
  readonly toeOffset: Float64Array;
  /** Ankle to the heel's contact point (not a joint: a point on the sole below and behind). */
  readonly heelOffset: Float64Array;
  /** Rest height of the foot joint above the floor (the ankle height). */
  readonly ankleHeight: number;
  /** Rest position of the foot joint and of the ball of the foot, character frame. */
  readonly restAnkle: Float64Array;
  readonly restBall: Float64Array;
}

/** A finger joint and the axis (its parent's frame) that curls it toward the palm. */
export interface FingerRig {
  readonly joint: number;
  readonly axis: Float64Array;
  /** 0 for an index finger joint, 1 for the other fingers, 2 for the thumb. */
  readonly group: 0 | 1 | 2;
}

/** One arm, measured at rest. */
export interface ArmRig {
  readonly shoulder: number;
  readonly upperArm: number;
  readonly lowerArm: number;
  readonly hand: number;
  /** Angle (radians) of the rest upper arm above the horizontal (negative: below). */
  readonly restElevation: number;
  readonly upperArmLength: number;
  readonly lowerArmLength: number;
  readonly fingers: readonly FingerRig[];
}

/** The measured skeleton. */
export interface ClipRig {
  readonly skeleton: SkeletonDef;
  readonly nJoints: number;
  /** Rest model-space positions (3 per joint). */
  readonly restWorldT: Float64Array;
  readonly hips: number;
  readonly hipsHeight: number;
  /**
   * Rest position of the hips' parent (zero when the hips are the root): joints above the
   * hips stay at rest, so the hips' local translation is its character-frame position less this.
   */
  readonly hipsBase: Float64Array;
  /** The spine chain present, hips excluded, bottom up (spine, chest, upperChest). */
  readonly spineChain: readonly number[];
  readonly neck: number;
  readonly head: number;
  readonly legs: readonly [LegRig, LegRig];
  readonly arms: readonly [ArmRig, ArmRig];
  /** Hip joint height at rest (mean of both sides): the leg's reach from the floor. */
  readonly legHeight: number;
  /** Size relative to the 1.75 m reference humanoid (legHeight / 0.94). */
  readonly scale: number;
}

const SIDE_PREFIX = ['left', 'right'] as const;

function bone(skeleton: SkeletonDef, name: string): number {
  return (skeleton.humanoid as Record<string, number | undefined>)[name] ?? -1;
}

function need(skeleton: SkeletonDef, name: HumanoidBoneName): number {
  const j = bone(skeleton, name);
  if (j < 0) throw new Error(`[clips] the skeleton has no "${name}" bone; built-in clips need it`);
  return j;
}

function restVec(skeleton: SkeletonDef, j: number): Float64Array {
  return Float64Array.of(skeleton.restT[3 * j], skeleton.restT[3 * j + 1], skeleton.restT[3 * j + 2]);
}

function len(v: Float64Array): number {
  return Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

function measureLeg(skeleton: SkeletonDef, world: Float64Array, side: Side): LegRig {
  const p = SIDE_PREFIX[side];
  const upperLeg = need(skeleton, `${p}UpperLeg`);
  const lowerLeg = need(skeleton, `${p}LowerLeg`);
  const foot = need(skeleton, `${p}Foot`);
  const toes = bone(skeleton, `${p}Toes`);
  const thigh = restVec(skeleton, lowerLeg);
  const shin = restVec(skeleton, foot);
  const ankleHeight = world[3 * foot + 1];
  if (!(ankleHeight > 0)) throw new Error('[clips] the rest pose must stand on the floor (foot joints above y = 0)');
  // Without a toes joint, a stand-in ball of the foot in the reference humanoid's proportions.
  const toeOffset = toes >= 0 ? restVec(skeleton, toes) : Float64Array.of(0, -0.6 * ankleHeight, 1.3 * ankleHeight);
  const ballForward = Math.max(0.05 * ankleHeight, toeOffset[2]);
  const heelOffset = Float64Array.of(0, -ankleHeight, -0.35 * ballForward);
  const restAnkle = Float64Array.of(world[3 * foot], world[3 * foot + 1], world[3 * foot + 2]);
  const restBall = Float64Array.of(restAnkle[0] + toeOffset[0], restAnkle[1] + toeOffset[1], restAnkle[2] + toeOffset[2]);
  return {
    upperLeg, lowerLeg, foot, toes, hipOffset: restVec(skeleton, upperLeg), thigh, shin,
    thighLength: len(thigh), shinLength: len(shin), toeOffset, heelOffset, ankleHeight, restAnkle, restBall,
  };
}

const FINGERS = ['Index', 'Middle', 'Ring', 'Little'] as const;
const FINGER_PARTS = ['Proximal', 'Intermediate', 'Distal'] as const;
const THUMB_PARTS = ['Metacarpal', 'Proximal', 'Distal'] as const;

/** The curl axis of a finger joint: its rest direction crossed with the palm normal (-Y). */
function curlAxis(dir: Float64Array): Float64Array {
  // d x (0, -1, 0) = (d.z, 0, -d.x)
  const ax = dir[2], az = -dir[0];
  const l = Math.sqrt(ax * ax + az * az);
  return l > 1e-9 ? Float64Array.of(ax / l, 0, az / l) : Float64Array.of(0, 0, 1);
}

function measureFingers(skeleton: SkeletonDef, side: Side, hand: number): FingerRig[] {
  const p = SIDE_PREFIX[side];
  const out: FingerRig[] = [];
  const add = (name: string, group: 0 | 1 | 2): void => {
    const j = bone(skeleton, name);
    if (j < 0) return;
    // the finger's direction: from this joint toward its first child, else its own offset
    let dir = restVec(skeleton, j);
    for (let c = j + 1; c < skeleton.parents.length; c++) {
      if (skeleton.parents[c] === j) { dir = restVec(skeleton, c); break; }
    }
    if (len(dir) < 1e-9) dir = restVec(skeleton, hand);
    out.push({ joint: j, axis: curlAxis(dir), group });
  };
  for (const f of FINGERS) for (const part of FINGER_PARTS) add(`${p}${f}${part}`, f === 'Index' ? 0 : 1);
  for (const part of THUMB_PARTS) add(`${p}Thumb${part}`, 2);
  return out;
}

function measureArm(skeleton: SkeletonDef, side: Side): ArmRig {
  const p = SIDE_PREFIX[side];
  const upperArm = need(skeleton, `${p}UpperArm`);
  const lowerArm = need(skeleton, `${p}LowerArm`);
  const hand = need(skeleton, `${p}Hand`);
  const upper = restVec(skeleton, lowerArm);
  const lower = restVec(skeleton, hand);
  const horizontal = Math.sqrt(upper[0] * upper[0] + upper[2] * upper[2]);
  return {
    shoulder: bone(skeleton, `${p}Shoulder`), upperArm, lowerArm, hand,
    restElevation: Math.atan2(upper[1], horizontal),
    upperArmLength: len(upper), lowerArmLength: len(lower),
    fingers: measureFingers(skeleton, side, hand),
  };
}

/**
 * Measures `skeleton` for clip generation. Throws (a programmer error) when a bone the clips
 * need is missing (hips, spine, head, the legs down to the feet, the arms down to the hands),
 * when a rest rotation is not the identity, or when the rest feet are not above the floor.
 * Joints above the hips (an armature root) are allowed and stay at rest. Bind-time: allocates.
 */
export function createClipRig(skeleton: SkeletonDef): ClipRig {
  const n = skeleton.parents.length;
  for (let j = 0; j < n; j++) {
    const o = 4 * j;
    if (Math.abs(skeleton.restR[o]) + Math.abs(skeleton.restR[o + 1]) + Math.abs(skeleton.restR[o + 2]) > 1e-6) {
      throw new Error(`[clips] joint "${skeleton.jointNames[j]}" has a rest rotation; built-in clips need identity rest rotations`);
    }
  }
  const localT = Float32Array.from(skeleton.restT);
  const wt = new Float32Array(3 * n), wr = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, localT, skeleton.restR, wt, wr);
  const restWorldT = Float64Array.from(wt);
  const hips = need(skeleton, 'hips');
  const above = skeleton.parents[hips];
  const hipsBase = above < 0 ? new Float64Array(3) : restWorldT.slice(3 * above, 3 * above + 3);
  const spineChain = (['spine', 'chest', 'upperChest'] as const).map((b) => bone(skeleton, b)).filter((j) => j >= 0);
  if (spineChain.length === 0) need(skeleton, 'spine');
  const legs: [LegRig, LegRig] = [measureLeg(skeleton, restWorldT, 0), measureLeg(skeleton, restWorldT, 1)];
  const legHeight = 0.5 * (restWorldT[3 * legs[0].upperLeg + 1] + restWorldT[3 * legs[1].upperLeg + 1]);
  return {
    skeleton, nJoints: n, restWorldT, hips, hipsHeight: restWorldT[3 * hips + 1], hipsBase, spineChain,
    neck: bone(skeleton, 'neck'), head: need(skeleton, 'head'),
    legs, arms: [measureArm(skeleton, 0), measureArm(skeleton, 1)],
    legHeight, scale: legHeight / 0.94,
  };
}
