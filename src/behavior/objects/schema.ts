/**
 * Smart objects as data (issue 6, paper 6 "Smart objects"): an object is an id, a kind, a
 * place (position, heading: 0 faces +Z), optional seats (local offsets with a heading), named
 * local points (a door's `front` / `back`), a small state record (a door's `open`), a holder
 * (a phone's character id) and affordances. An affordance is a state machine in data (the
 * paper's Figure 8 for a chair: approach -> align -> sit -> report): each state either runs a
 * Body capability with arguments (`do`), waits until a state key has a value (`wait`),
 * writes object state (`set`) or ends (`end`: success or failure); transitions name states.
 *
 * Arguments are literals or references, a tiny expression language checked by
 * validateSmartObjects: `$object.position`, `$object.heading`, `$object.<point>` (a named
 * local point, in world metres), `$object.<state key>`, `$seat.point` / `$seat.approach` /
 * `$seat.ahead` / `$seat.heading` (the reserved seat; only where the affordance reserves one)
 * and `$args.<name>` (what the caller passes).
 */
import { z } from '../../core/zod.ts';

const finite = z.number().finite();
/** A point [x, y, z], metres. */
export const Vec3Schema = z.tuple([finite, finite, finite]);
const Name = z.string().min(1).max(64);

/** A value of object state: a flag, a number or a word. */
export const StateValueSchema = z.union([z.boolean(), finite, z.string().max(128)]);
/** An object state value. */
export type StateValue = z.infer<typeof StateValueSchema>;

/** An action argument: a literal (number, flag, word, point) or a `$` reference. */
export const ArgValueSchema = z.union([finite, z.boolean(), z.string().max(256), z.array(finite).max(4)]);

/** Runs a Body capability; moves on by its task's outcome. */
export const ActionStateSchema = z.strictObject({
  do: Name,
  args: z.record(Name, ArgValueSchema).default({}),
  /** GoTo while seated: stand up first (the Actor's option). */
  standFirst: z.boolean().default(false),
  onSuccess: Name,
  onFailure: Name.default('failed'),
});
/** Waits until `key` of the object state equals `equals` (checked each tick). */
export const WaitStateSchema = z.strictObject({
  wait: z.strictObject({ key: Name, equals: StateValueSchema }),
  /** Ticks before giving up (30 Hz: 100 s by default). */
  maxTicks: z.number().int().min(1).max(1_000_000).default(3000),
  then: Name,
  onTimeout: Name.default('failed'),
});
/** Writes object state, then moves on at once. */
export const SetStateSchema = z.strictObject({ set: z.record(Name, StateValueSchema), then: Name });
/** A terminal state. */
export const EndStateSchema = z.strictObject({ end: z.enum(['success', 'failure']) });

/** One state of an affordance. */
export const AffordanceStateSchema = z.union([ActionStateSchema, WaitStateSchema, SetStateSchema, EndStateSchema]);
/** A parsed affordance state. */
export type AffordanceState = z.infer<typeof AffordanceStateSchema>;

/** An affordance: a state machine over a Body, with the occupancy it takes. */
export const AffordanceDefSchema = z.strictObject({
  start: Name,
  /** 'seat': reserves a free seat at the start (the task is refused when none is free). 'slot': one of `capacity`. */
  reserve: z.enum(['none', 'seat', 'slot']).default('none'),
  /** 'sitting': after success the reservation holds while the actor sits (freed when it stands up). */
  hold: z.enum(['none', 'sitting']).default('none'),
  states: z.record(Name, AffordanceStateSchema).refine((s) => Object.keys(s).length > 0 && Object.keys(s).length <= 64, 'an affordance has 1 to 64 states'),
});
/** A parsed affordance. */
export type AffordanceDef = z.infer<typeof AffordanceDefSchema>;

/** A seat: an offset in the object's frame (the seat point, on the seat surface) and a heading relative to the object's. */
export const SeatDefSchema = z.strictObject({ offset: Vec3Schema, heading: finite.default(0) });
/** A parsed seat. */
export type SeatDef = z.infer<typeof SeatDefSchema>;

/** A smart object. */
export const SmartObjectSchema = z.strictObject({
  id: z.string().min(1).max(128),
  kind: Name,
  position: Vec3Schema.default([0, 0, 0]),
  heading: finite.default(0),
  /** Seats; absent: one seat `seatHeight` above the position (a chair). */
  seats: z.array(SeatDefSchema).min(1).max(256).optional(),
  /** The seat height above the floor and how far in front of the seat point the sitter stands (the sit clips' seatBack). */
  seatHeight: z.number().finite().min(0.1).max(2).default(0.45),
  seatBack: z.number().finite().min(0).max(2).default(0.45),
  /** Users at once of a 'slot' affordance (default: no limit). */
  capacity: z.number().int().min(1).max(10_000).optional(),
  /** Named points in the object's frame. */
  points: z.record(Name, Vec3Schema).default({}),
  state: z.record(Name, StateValueSchema).default({}),
  /** The character holding it (a phone), or null. */
  holder: z.string().min(1).max(128).nullable().default(null),
  affordances: z.record(Name, AffordanceDefSchema).default({}),
});
/** A smart object as written (defaults optional). */
export type SmartObjectInput = z.input<typeof SmartObjectSchema>;
/** A parsed smart object. */
export type SmartObject = z.infer<typeof SmartObjectSchema>;
