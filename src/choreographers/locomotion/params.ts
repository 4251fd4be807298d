/**
 * The locomotion choreographer's parameters (a zod schema with defaults and bounds), its
 * plain-data state and the order of its clip slots.
 */
import { z } from '../../core/zod.ts';

/**
 * The clip slots of the blend space, in the order of `state.weights`. Each slot's clip name
 * is a param (`<slot>Clip`), so an imported library can map its own clips.
 */
export const LOCOMOTION_SLOTS = [
  'idle', 'walk', 'run', 'walkBackward', 'strafeLeft', 'strafeRight', 'turnLeft', 'turnRight',
] as const;
/** One slot of {@link LOCOMOTION_SLOTS}. */
export type LocomotionSlot = (typeof LOCOMOTION_SLOTS)[number];
/** Index of the idle slot (the only one not phase-synchronized). */
export const IDLE_SLOT = 0;
/** Number of slots. */
export const SLOT_COUNT = LOCOMOTION_SLOTS.length;

const clipName = (name: string) => z.string().min(1).max(256).default(name);

/** Parameters of a locomotion node. */
export const LocomotionParamsSchema = z.strictObject({
  idleClip: clipName('idle'),
  walkClip: clipName('walk'),
  runClip: clipName('run'),
  walkBackwardClip: clipName('walk-backward'),
  strafeLeftClip: clipName('strafe-left'),
  strafeRightClip: clipName('strafe-right'),
  turnLeftClip: clipName('turn-left'),
  turnRightClip: clipName('turn-right'),
  /** Speed (m/s) above which `IsRunning` turns true. */
  runThreshold: z.number().finite().min(0).max(20).default(2.5),
  /** `IsRunning` turns false again below runThreshold - runHysteresis. */
  runHysteresis: z.number().finite().min(0).max(5).default(0.3),
  /** Time constant (s) of the blend weights following the velocity. */
  weightTimeS: z.number().finite().min(0.001).max(5).default(0.1),
  /**
   * Most the weights may move in a second (sum of the absolute changes): the bound that keeps
   * a velocity step from popping (at 60 Hz, 2/s moves at most 1.7% of the weight a frame).
   */
  maxWeightRate: z.number().finite().min(0.1).max(60).default(2),
  /** Above this speed (m/s) the turn-in-place clips get no weight. */
  turnMaxSpeed: z.number().finite().min(0).max(5).default(0.5),
  /** Bounds of the playback rate that matches the feet to the root's speed. */
  minRate: z.number().finite().min(0.05).max(1).default(0.5),
  maxRate: z.number().finite().min(1).max(4).default(2),
  /** Hold planted feet still in the world (foot locking). */
  footLock: z.boolean().default(true),
  /** Put the feet on the ground height field (leg IK onto the ground, hips lowered to reach). */
  groundIk: z.boolean().default(true),
  /** Time constant (s) of the critically damped spring that fades the lock's correction out from toe-off. */
  lockReleaseS: z.number().finite().min(0.005).max(1).default(0.06),
  /**
   * The most (m) a lock may hold a foot away from where the clips put it; beyond that (the
   * root moved in a way the clips cannot follow: a sudden velocity step, a teleport) the
   * lock gives way and slides along, never snaps.
   */
  maxLockDistance: z.number().finite().min(0.01).max(5).default(0.25),
  /**
   * Soft reach: the last share of a leg's length where the knee straightens smoothly (the
   * foot falls a little short rather than the knee snapping straight); the hips drop to keep
   * planted feet out of it.
   */
  softReach: z.number().finite().min(0).max(0.2).default(0.04),
  /**
   * Ground under a foot more than this (m) above or below the root is ignored (it is not the
   * ground the root stands on: a flat default under a raised navmesh, a roof).
   */
  maxGroundOffset: z.number().finite().min(0).max(5).default(0.5),
  /** Time constant (s) of a swinging foot following the ground height, and of the hips. */
  groundTimeS: z.number().finite().min(0.001).max(1).default(0.05),
});
/** Parsed locomotion parameters. */
export type LocomotionParams = z.infer<typeof LocomotionParamsSchema>;

/** The clip names of the params, by slot. Bind-time. */
export function slotClipNames(p: LocomotionParams): string[] {
  return [p.idleClip, p.walkClip, p.runClip, p.walkBackwardClip, p.strafeLeftClip, p.strafeRightClip, p.turnLeftClip, p.turnRightClip];
}

/** The locomotion choreographer's plain-data state. */
export interface LocomotionState {
  /** False until the first frame (weights then start at their targets). */
  started: boolean;
  /** The shared normalized cycle phase in [0, 1) the next frame samples. */
  phase: number;
  /** Idle clip time (s) the next frame samples (idle runs on its own clock). */
  idleTime: number;
  /** Smoothed blend weights by slot ({@link LOCOMOTION_SLOTS}), summing to 1. */
  weights: Float64Array;
  /** The root's horizontal speed last frame (m/s, sanitized). */
  speed: number;
  /** Whether `IsRunning` was last broadcast true. */
  running: boolean;
  /** Last finite root heading (rad) and position (world), to stand in for bad input. */
  heading: number;
  rootPosition: Float64Array;
  /** Per foot (left, right): 1 while the foot is in a contact phase. */
  contact: Uint8Array;
  /** Per foot, world x y z where the planted foot is held. */
  lock: Float64Array;
  /** Per foot, the world correction added to the clip's foot: x, z (lock), y (ground). */
  offset: Float64Array;
  /** Per foot, the rate of change of the horizontal correction while it is released (m/s; x, -, z). */
  offsetVelocity: Float64Array;
  /** How far the hips are lowered (m, <= 0). */
  hipsDrop: number;
  /** 'idle' | 'walking' | 'running' | 'turning'. */
  mode: string;
}
