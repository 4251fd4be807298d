/**
 * Capability bindings (DESIGN.md section 7, paper 5.1): how a character type turns a Body
 * capability (SitDown, GazeAt, Gesture, ...) into messages to the choreographers of its pose
 * graph and rises and falls of its parameters, as data. Adding a capability is a new
 * choreographer in the graph plus a new binding here, with no other code touched.
 *
 * A binding has steps to run when the capability starts and when it is stopped, and
 * reactions: when a broadcast arrives or a choreographer reaches a status, run more steps
 * (Gesture: send `play`, raise wg; on `gestureEnded`, lower wg). `$name` strings in a
 * message's data are replaced by the capability's argument of that name.
 */
import { z } from '../zod.ts';

const Name = z.string().min(1).max(128);

/** The kinds of argument a capability takes. */
export const CapabilityArgTypeSchema = z.enum(['point', 'string', 'number', 'vector']);

/** One step: send a message to a choreographer, or raise or lower a parameter. */
export const CapabilityStepSchema = z.union([
  z.strictObject({
    send: z.strictObject({
      /** Node id of the choreographer. */
      to: Name,
      type: Name,
      /** Message data; a string "$arg" anywhere in it becomes the argument's value. */
      data: z.record(z.string().max(128), z.unknown()).optional(),
    }),
  }),
  /** Sets the parameter's target to its maximum (1 - epsilon for a weight). */
  z.strictObject({ raise: Name }),
  /** Sets the parameter's target to its minimum (epsilon for a weight). */
  z.strictObject({ lower: Name }),
  /** Sets the parameter's target to a value. */
  z.strictObject({ set: Name, value: z.number().finite() }),
]);

/** A reaction: steps to run when a broadcast arrives or a choreographer reports a status. */
export const CapabilityReactionSchema = z.union([
  z.strictObject({ broadcast: Name, do: z.array(CapabilityStepSchema).max(32) }),
  z.strictObject({ status: z.strictObject({ node: Name, is: Name }), do: z.array(CapabilityStepSchema).max(32) }),
]);

/** One capability's binding. */
export const CapabilityBindingSchema = z.strictObject({
  /** Its arguments by name. */
  args: z.record(Name, CapabilityArgTypeSchema).default({}),
  start: z.array(CapabilityStepSchema).max(32),
  /** Run while the capability is active; each fires at most once per start. */
  on: z.array(CapabilityReactionSchema).max(16).default([]),
  /** Run when the capability is stopped (an empty target). */
  stop: z.array(CapabilityStepSchema).max(32).default([]),
  /** The choreographer whose status the Actor layer watches for this capability. */
  report: Name.optional(),
  /** Statuses of `report` that mean success, and failure. */
  succeedOn: z.array(Name).max(8).default([]),
  failOn: z.array(Name).max(8).default([]),
});

/** A character type's capabilities, by capability name. */
export const CapabilityBindingsSchema = z.record(Name, CapabilityBindingSchema);

export type CapabilityStep = z.infer<typeof CapabilityStepSchema>;
export type CapabilityReaction = z.infer<typeof CapabilityReactionSchema>;
export type CapabilityBinding = z.infer<typeof CapabilityBindingSchema>;
export type CapabilityBindings = z.infer<typeof CapabilityBindingsSchema>;
export type CapabilityArgType = z.infer<typeof CapabilityArgTypeSchema>;
