/**
 * The stage's conditions (the `condition` leaf's registry): `near` is true when the actor
 * stands within `distance` metres (on x/z) of `target`, an actor id or a point. Positions
 * come from the stage; deterministic (no clock, no randomness).
 */
import { planarDistance } from '../scheduler/index.ts';
import type { ConditionRegistry } from '../tree/index.ts';

/** The default distance of `near`, metres. */
export const NEAR_DEFAULT_DISTANCE = 1;

/** Conditions over actor positions. */
export function createStageConditions(positionOf: (actor: string) => readonly number[] | undefined): ConditionRegistry {
  return {
    near: {
      description: 'True when the actor is within `distance` metres (x/z) of `target` (an actor or a point)',
      test(args, actor) {
        if (actor === undefined) return false;
        const me = positionOf(actor);
        const t = args.target;
        const there = typeof t === 'string' ? positionOf(t)
          : Array.isArray(t) && t.length === 3 && t.every((x) => typeof x === 'number') ? (t as number[]) : undefined;
        if (me === undefined || there === undefined) return false;
        const d = typeof args.distance === 'number' ? args.distance : NEAR_DEFAULT_DISTANCE;
        return planarDistance(me, there) <= d;
      },
    },
  };
}
