/**
 * Props and thrown balls as plain data (issue 6): zod schemas with defaults and bounds. A
 * prop is a scene object (id, kind, position, heading) that may be attached to a joint of a
 * character; a ball is a ballistic object launched from a point with a velocity.
 */
import { z } from '../../core/zod.ts';

const Id = z.string().min(1).max(128);
const Vec3 = z.tuple([z.number().finite().min(-1e4).max(1e4), z.number().finite().min(-1e4).max(1e4), z.number().finite().min(-1e4).max(1e4)]);

/** Where an attached prop sits: a joint of an actor, and an offset in that joint's frame (metres). */
export const PropAttachmentSchema = z.strictObject({
  actor: Id,
  /** A joint name of the character's skeleton, or a canonical humanoid bone name. */
  joint: Id,
  offset: Vec3.default([0, 0, 0]),
});
export type PropAttachment = z.infer<typeof PropAttachmentSchema>;

/** A prop: world position (metres), heading (radians about +Y, 0 faces +Z), an optional attachment. */
export const PropSchema = z.strictObject({
  id: Id,
  kind: z.string().min(1).max(64),
  position: Vec3.default([0, 0, 0]),
  heading: z.number().finite().min(-100).max(100).default(0),
  /** World rotation (x y z w); the heading's rotation about +Y until the prop is attached. */
  rotation: z.tuple([z.number().finite(), z.number().finite(), z.number().finite(), z.number().finite()]).optional(),
  attachedTo: PropAttachmentSchema.optional(),
});
export type PropDef = z.infer<typeof PropSchema>;
export type PropDefInput = z.input<typeof PropSchema>;

/** A throw: launch point and velocity, world metres and m/s. */
export const BallThrowSchema = z.strictObject({
  id: Id,
  from: Vec3,
  velocity: z.tuple([z.number().finite().min(-40).max(40), z.number().finite().min(-40).max(40), z.number().finite().min(-40).max(40)]),
  /** Kilograms: the impulse on a hit is mass times the velocity at contact. */
  mass: z.number().finite().positive().max(10).default(0.45),
  radius: z.number().finite().positive().max(0.5).default(0.11),
  /** Who threw it: a ball never hits its thrower. */
  thrower: Id.optional(),
});
export type BallThrow = z.infer<typeof BallThrowSchema>;
export type BallThrowInput = z.input<typeof BallThrowSchema>;

/**
 * The hit volume of every character: a vertical capsule on the root's axis, from the root's
 * height plus `radius` to the root's height plus `height - radius`.
 */
export const BallWorldOptionsSchema = z.strictObject({
  /** Metres per second squared, downward. */
  gravity: z.number().finite().min(0).max(100).default(9.81),
  /** Fixed steps per second (the world's rate). */
  rate: z.number().int().min(1).max(1000).default(60),
  capsuleRadius: z.number().finite().positive().max(2).default(0.25),
  capsuleHeight: z.number().finite().positive().max(4).default(1.75),
  /** Height of the floor a ball lands on (it then rests: state 'landed'). */
  floor: z.number().finite().min(-1e4).max(1e4).default(0),
  /** Steps after which an unresolved ball is dropped (state 'lost'). */
  maxSteps: z.number().int().min(1).max(1e6).default(600),
});
export type BallWorldOptions = z.infer<typeof BallWorldOptionsSchema>;
