/**
 * The reach choreographer's parameters and messages: arm side, tolerance, iterations, the
 * per-frame angular speed limit, relaxation, fade time and the joint limits; `reachFor` and
 * `stop`.
 */
import { z } from '../../core/zod.ts';

/** Joint limits, degrees, relative to the rest pose (see reach-limits.ts for the parameterization). */
export const ReachLimitsSchema = z.strictObject({
  /** Shoulder (clavicle): swing cone half-angle about its rest bone direction. */
  shoulderSwingDeg: z.number().finite().min(0).max(90).default(20),
  /** Shoulder twist about its bone, either way. */
  shoulderTwistDeg: z.number().finite().min(0).max(90).default(10),
  /** Upper arm: swing cone half-angle about its rest direction (out sideways in T-pose). */
  upperArmSwingDeg: z.number().finite().min(0).max(180).default(130),
  /** Upper arm twist about its bone, either way. */
  upperArmTwistDeg: z.number().finite().min(0).max(180).default(90),
  /** Elbow hinge range; 0 = straight, positive bends the forearm forward in T-pose. */
  elbowMinDeg: z.number().finite().min(0).max(180).default(0),
  elbowMaxDeg: z.number().finite().min(0).max(180).default(150),
});
/** Parsed reach limits. */
export type ReachLimits = z.infer<typeof ReachLimitsSchema>;

/** Parameters of a reach node. */
export const ReachParamsSchema = z.strictObject({
  side: z.enum(['left', 'right']).default('right'),
  /** Metres: the hand within this of the target counts as reached (and ends the iterations). */
  tolerance: z.number().finite().min(0.001).max(0.2).default(0.01),
  /** CCD sweeps per frame at most (the paper's 100). */
  maxIterations: z.number().int().min(1).max(100).default(100),
  /** Each joint turns at most this many degrees per second away from last frame's output. */
  maxJointSpeedDeg: z.number().finite().min(1).max(5000).default(360),
  /** Fraction of the way toward the comfortable pose each iteration takes before its CCD sweep. */
  relaxation: z.number().finite().min(0).max(0.5).default(0.02),
  /** Seconds `stop` takes to fade the effect out. */
  fadeTime: z.number().finite().min(0.01).max(5).default(0.3),
  limits: ReachLimitsSchema.default(() => ReachLimitsSchema.parse({})),
});
/** Parsed reach parameters. */
export type ReachParams = z.infer<typeof ReachParamsSchema>;

const Point = z.tuple([z.number(), z.number(), z.number()]);

/** The reach's messages: `reachFor` { target: world point }, `stop` {}. */
export const REACH_MESSAGES = {
  reachFor: z.strictObject({ target: Point }),
  stop: z.strictObject({}),
} as const;
