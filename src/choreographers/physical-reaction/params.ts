/**
 * The physical reaction's params and messages schemas, shared by the Rapier type and the
 * pass-through type registered when Rapier is unavailable (so graphs validate either way).
 */
import { z } from '../../core/zod.ts';

const Vec3 = z.tuple([z.number(), z.number(), z.number()]);

/** Parameters of a physical reaction node. */
export const PhysicalReactionParamsSchema = z.strictObject({
  /** upperBody: hips and legs follow the input; fullBody: legs react too, the feet stay pinned. */
  mode: z.enum(['upperBody', 'fullBody']).default('upperBody'),
  /** Seconds over which the ragdoll's weight fades from 1 back to 0 (smoothstep). */
  recoverTime: z.number().finite().min(0.05).max(10).default(1),
  /** Joint motor stiffness pulling each joint back toward the pose at impact (1/s^2, acceleration-based). */
  stiffness: z.number().finite().min(0).max(10000).default(25),
  /** Joint motor damping (1/s). */
  damping: z.number().finite().min(0).max(1000).default(8),
  /** Total body mass in kg, shared among the bodies by segment. */
  mass: z.number().finite().min(1).max(500).default(70),
  /** Capsule radius as a fraction of its bone's length (clamped to 2..15 cm). */
  radiusScale: z.number().finite().min(0.02).max(1).default(0.22),
  /** Swing and twist limits of the spherical joints, about the pose at impact. */
  swingLimitDeg: z.number().finite().min(1).max(170).default(60),
  twistLimitDeg: z.number().finite().min(1).max(170).default(30),
  /** Elbow and knee flexion limits (from the straight rest limb; positive bends). */
  elbowMinDeg: z.number().finite().min(-30).max(180).default(0),
  elbowMaxDeg: z.number().finite().min(-30).max(180).default(145),
  kneeMinDeg: z.number().finite().min(-30).max(180).default(0),
  kneeMaxDeg: z.number().finite().min(-30).max(180).default(150),
  /** Gravity on the ragdoll, as a fraction of 9.81 m/s^2. */
  gravityScale: z.number().finite().min(0).max(2).default(1),
  /** Rapier steps per frame: shorter steps hold the joint limits and the motors more tightly. */
  substeps: z.number().int().min(1).max(16).default(4),
});
/** Parsed physical reaction parameters. */
export type PhysicalReactionParams = z.infer<typeof PhysicalReactionParamsSchema>;

/** Messages: `impulse` { point (world m), impulse (world N s), joint? (the body to hit) }. */
export const PhysicalReactionMessages = {
  impulse: z.strictObject({
    point: Vec3,
    impulse: z.tuple([z.number().min(-10000).max(10000), z.number().min(-10000).max(10000), z.number().min(-10000).max(10000)]),
    joint: z.string().max(128).optional(),
  }),
} as const;
