/**
 * Event and trigger documents (DESIGN.md section 7, paper section 6): an event is a tree
 * whose parameters include several actors, with a priority, a wait policy for participants
 * that are busy, and bindings of its actor parameters (explicit ids or a query: the N
 * nearest idle actors with a tag). Triggers start events: at a time, when an actor enters
 * an axis-aligned box on x/z, when two actors come within a distance, on a message.
 */
import { z } from '../../core/zod.ts';

const Id = z.string().min(1).max(128);
const Vec3 = z.tuple([z.number().finite(), z.number().finite(), z.number().finite()]);
const Vec2 = z.tuple([z.number().finite(), z.number().finite()]);
const ArgJson: z.ZodType<unknown> = z.unknown();

/** Where a query measures from: a point, or an actor id. */
export const NearSchema = z.union([Vec3, Id]);

/** One binding: explicit actor ids for params, or the nearest idle actors with a tag. */
export const ActorBindingSchema = z.union([
  z.strictObject({ param: z.string().min(1).max(64), actor: Id }),
  z.strictObject({
    /** Params filled in order, nearest first. */
    params: z.array(z.string().min(1).max(64)).min(1).max(32),
    tag: Id.optional(),
    near: NearSchema,
    /** Only actors no event holds or claims (default true). */
    idleOnly: z.boolean().default(true),
  }),
]);

/** An event definition: which tree, its priority and wait policy, its argument values and bindings. */
export const EventDefSchema = z.strictObject({
  id: Id,
  /** The id of a tree in the scheduler's library. */
  tree: Id,
  /** Higher wins; personal trees are 0; an event never preempts one of the same priority. */
  priority: z.number().int().min(1).max(1000).default(1),
  /** When a participant is held by a tree of higher or equal priority: wait (at most maxWait) or fail at once. */
  onBusy: z.enum(['wait', 'fail']).default('wait'),
  /** Simulated seconds the event may wait for busy participants before it fails. */
  maxWait: z.number().finite().min(0).max(3600).default(5),
  /** A GoTo for a seated participant: stand up first (the default), or fail. */
  whileSitting: z.enum(['stand-first', 'fail']).default('stand-first'),
  /** Argument values (actor params may be given here as ids too). */
  args: z.record(z.string().min(1).max(64), ArgJson).default({}),
  bindings: z.array(ActorBindingSchema).max(32).default([]),
});
export type EventDef = z.infer<typeof EventDefSchema>;
export type EventDefInput = z.input<typeof EventDefSchema>;
export type ActorBinding = z.infer<typeof ActorBindingSchema>;

const Base = {
  id: Id,
  event: EventDefSchema,
  /** Fire again on every new occurrence (default: once). */
  repeat: z.boolean().default(false),
};

/** A trigger. The entering / meeting actors can be bound to event params. */
export const TriggerSchema = z.discriminatedUnion('kind', [
  z.strictObject({ ...Base, kind: z.literal('time'), at: z.number().finite().min(0) }),
  z.strictObject({
    ...Base, kind: z.literal('region'), min: Vec2, max: Vec2,
    /** Only actors with this tag count. */
    tag: Id.optional(),
    /** The param the entering actor is bound to. */
    bindEntering: z.string().min(1).max(64).optional(),
  }),
  z.strictObject({
    ...Base, kind: z.literal('proximity'), a: Id, b: Id, distance: z.number().finite().positive().max(1000),
    /** The params the two actors are bound to. */
    bindA: z.string().min(1).max(64).optional(),
    bindB: z.string().min(1).max(64).optional(),
  }),
  z.strictObject({
    ...Base, kind: z.literal('message'), name: Id,
    /** Copy the message data's fields into the event's args (default true). */
    dataAsArgs: z.boolean().default(true),
  }),
]);
export type TriggerDef = z.infer<typeof TriggerSchema>;
export type TriggerDefInput = z.input<typeof TriggerSchema>;

/** True when [x, z] of `p` lies in the box. */
export function inRegion(p: readonly number[], min: readonly number[], max: readonly number[]): boolean {
  return p[0] >= min[0] && p[0] <= max[0] && p[2] >= min[1] && p[2] <= max[1];
}

/** Distance on x/z. */
export function planarDistance(a: readonly number[], b: readonly number[]): number {
  return Math.hypot(a[0] - b[0], a[2] - b[2]);
}
