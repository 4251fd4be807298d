/**
 * The entry point a behavior tree leaf calls ("use an affordance"): resolved arguments
 * `{ object, affordance, ...rest }` (object: an id; or `kind` instead: the first object of
 * that kind with room) start `world.useAffordance(actor, ...)` with the rest as `$args`. A
 * missing or mistyped object / affordance is refused with `behavior/bad-argument`.
 */
import { diagnostic } from '../../core/diagnostics/index.ts';
import type { Actor } from '../body/index.ts';
import { refusedAffordance, type AffordanceHandle, type ObjectWorld } from './object-world.ts';

/** Starts an affordance from a leaf's resolved arguments. */
export function startAffordanceTask(world: ObjectWorld, actor: Actor, args: Readonly<Record<string, unknown>>): AffordanceHandle {
  const { object, kind, affordance, ...rest } = args;
  const target = typeof object === 'string' ? object : typeof kind === 'string' ? { kind } : null;
  if (target === null || typeof affordance !== 'string') {
    const d = diagnostic('behavior/bad-argument', ['args', target === null ? 'object' : 'affordance'], 'UseAffordance needs "object" (an id) or "kind", and "affordance" (a name)');
    return refusedAffordance(0, String(object ?? kind ?? ''), String(affordance ?? ''), rest, [d]);
  }
  return world.useAffordance(actor, target, affordance, rest);
}
