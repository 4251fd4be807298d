/**
 * The gaze choreographer's parameters and messages: the chain (per joint: share, yaw and
 * pitch limits), the reaction time and the torso range while running; `gazeAt` and `stop`.
 */
import { z } from '../../core/zod.ts';

/** One joint of the gaze chain. Limits bound the offset the joint adds (see gaze.ts). */
export const GazeJointSchema = z.strictObject({
  /** Joint name or canonical bone name. */
  joint: z.string().min(1).max(128),
  /** Its share of the total turn (body joints; renormalized over those the skeleton has). Eyes ignore it. */
  share: z.number().finite().min(0).max(1).default(0),
  /** Largest yaw offset this joint adds, degrees, either way. */
  maxYawDeg: z.number().finite().min(0).max(180).default(30),
  /** Largest pitch offset this joint adds, degrees, up or down. */
  maxPitchDeg: z.number().finite().min(0).max(90).default(20),
});
/** One parsed gaze chain joint. */
export type GazeJoint = z.infer<typeof GazeJointSchema>;

/** The default chain: torso 10% each, neck 25%, head 45%, eyes take what is left within 30 degrees. */
export const DEFAULT_GAZE_CHAIN: readonly GazeJoint[] = [
  { joint: 'spine', share: 0.1, maxYawDeg: 15, maxPitchDeg: 10 },
  { joint: 'chest', share: 0.1, maxYawDeg: 15, maxPitchDeg: 10 },
  { joint: 'upperChest', share: 0.1, maxYawDeg: 15, maxPitchDeg: 10 },
  { joint: 'neck', share: 0.25, maxYawDeg: 35, maxPitchDeg: 25 },
  { joint: 'head', share: 0.45, maxYawDeg: 60, maxPitchDeg: 35 },
  { joint: 'leftEye', share: 0, maxYawDeg: 30, maxPitchDeg: 30 },
  { joint: 'rightEye', share: 0, maxYawDeg: 30, maxPitchDeg: 30 },
];

/** Parameters of a gaze node. */
export const GazeParamsSchema = z.strictObject({
  /** The chain, spine to eyes; joints the skeleton lacks are skipped. */
  chain: z.array(GazeJointSchema).min(1).max(16).default(() => DEFAULT_GAZE_CHAIN.map((j) => ({ ...j }))),
  /** Seconds to cover 90% of the angular distance to a new target. */
  reactionTime: z.number().finite().min(0.2).max(0.6).default(0.4),
  /** Scale of the torso joints' (spine, chest, upperChest) limits while IsRunning is true. */
  runningTorsoScale: z.number().finite().min(0).max(1).default(0.3),
  /** A target further round than this (degrees of yaw) counts as behind: the turn keeps its side. */
  behindDeg: z.number().finite().min(90).max(180).default(150),
});
/** Parsed gaze parameters. */
export type GazeParams = z.infer<typeof GazeParamsSchema>;

const Point = z.tuple([z.number(), z.number(), z.number()]);

/** The gaze's messages: `gazeAt` { target: world point }, `stop` {}. */
export const GAZE_MESSAGES = {
  gazeAt: z.strictObject({ target: Point }),
  stop: z.strictObject({}),
} as const;
