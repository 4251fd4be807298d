/**
 * The glue from behavior trees to actors (DESIGN.md section 7): a tree's TaskRunner that
 * starts each task on the right Actor. `actor` undefined is the tree's owner; arguments pass
 * through, except that a target naming an actor becomes that actor's position (its root for
 * GoTo and Face, at head height for GazeAt, at hand height for ReachFor). UseAffordance goes to a pluggable
 * handler (smart objects live elsewhere); without one it fails with a diagnostic. Handles of
 * an actor that is detached (removed from the scheduler) report failure at once, so trees
 * waiting on them can finish.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { Actor, TaskHandle as ActorTaskHandle } from '../body/index.ts';
import type { ArgValue, ResolvedArgs, TaskHandle, TaskRunner, TaskStatus } from '../tree/index.ts';

/** The capabilities the adapter passes to an Actor. */
export const ACTOR_TASK_CAPABILITIES = ['GoTo', 'SitDown', 'StandUp', 'GazeAt', 'ReachFor', 'Gesture', 'Face', 'Jump', 'Say', 'Impulse'] as const;

/** Metres above an actor's root a gaze or a reach at that actor aims. */
export const ACTOR_HEAD_HEIGHT = 1.55;
/** Metres above an actor's root a reach at that actor aims (a handshake). */
export const ACTOR_HAND_HEIGHT = 1.05;

/** Runs UseAffordance tasks (smart objects); returns a handle at once. */
export type AffordanceHandler = (args: ResolvedArgs, actor: string, actors: ReadonlyMap<string, Actor>) => TaskHandle;

/** Adapter options. */
export interface ActorTaskRunnerOptions {
  /** An actor's root position [x, y, z], for targets that name an actor. */
  readonly positionOf?: (actor: string) => readonly number[] | undefined;
  /** An object's point, for targets that name a smart object. */
  readonly objectPoint?: (object: string) => readonly number[] | undefined;
  readonly affordances?: AffordanceHandler;
  /** A GoTo for a seated actor: stand up first (default) or fail (DESIGN.md section 7). */
  readonly whileSitting?: 'stand-first' | 'fail';
  /** Where refusals are recorded (default: a new array, see `diagnostics`). */
  readonly diagnostics?: Diagnostic[];
}

/** The adapter, with what it refused and a way to cut an actor loose. */
export interface ActorTaskRunner extends TaskRunner {
  /** Every diagnostic a start produced (unknown actor, unknown capability, refused by the body, ...). */
  readonly diagnostics: readonly Diagnostic[];
  /** Terminates the actor's tasks and makes their handles fail at once. */
  detach(actor: string): void;
}

/** A handle that has failed already. */
export function failedHandle(): TaskHandle {
  return { status: () => 'failure', terminate: () => undefined };
}

const isPoint = (v: ArgValue | undefined): v is number[] =>
  Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number');

/** Builds the TaskRunner of a tree whose owner is `owner`, over the scheduler's actors. */
export function createActorTaskRunner(actors: ReadonlyMap<string, Actor>, owner: string | undefined, options: ActorTaskRunnerOptions = {}): ActorTaskRunner {
  const diagnostics = options.diagnostics ?? [];
  const live: { actor: string; inner: ActorTaskHandle; detached: boolean }[] = [];

  const resolveTarget = (capability: string, target: ArgValue | undefined, path: string[]): number[] | null => {
    if (isPoint(target)) return target;
    if (typeof target === 'string') {
      const p = options.positionOf?.(target);
      if (p !== undefined && actors.has(target)) {
        const lift = capability === 'GazeAt' ? ACTOR_HEAD_HEIGHT : capability === 'ReachFor' ? ACTOR_HAND_HEIGHT : 0;
        return [p[0], p[1] + lift, p[2]];
      }
      const o = options.objectPoint?.(target);
      if (o !== undefined) return [o[0], o[1], o[2]];
      diagnostics.push(diagnostic('behavior/unknown-actor', path, `target "${target}" is neither an actor nor an object with a position`));
      return null;
    }
    diagnostics.push(diagnostic('behavior/bad-argument', path, `${capability} needs a target: a point, an actor or an object`));
    return null;
  };

  const start = (capability: string, args: ResolvedArgs, actorId: string | undefined): TaskHandle => {
    const id = actorId ?? owner;
    const path = ['tasks', capability];
    if (id === undefined) {
      diagnostics.push(diagnostic('behavior/unbound-param', path, `${capability} has no actor and the tree has no owner`));
      return failedHandle();
    }
    const actor = actors.get(id);
    if (actor === undefined) {
      diagnostics.push(diagnostic('behavior/unknown-actor', path, `no actor "${id}" for ${capability}`));
      return failedHandle();
    }
    if (capability === 'UseAffordance') {
      if (options.affordances !== undefined) return options.affordances(args, id, actors);
      diagnostics.push(diagnostic('behavior/unknown-object', path, `no smart-object handler for UseAffordance on "${String(args.object)}"`));
      return failedHandle();
    }
    let callArgs: ResolvedArgs = args;
    if (Object.hasOwn(args, 'target') && capability !== 'Jump') {
      const p = resolveTarget(capability, args.target, path);
      if (p === null) return failedHandle();
      callArgs = { ...args, target: p };
    }
    const inner = actor.start(capability, callArgs, capability === 'GoTo' ? { whileSitting: options.whileSitting ?? 'stand-first' } : {});
    if (inner.diagnostics.length > 0) diagnostics.push(...inner.diagnostics);
    const entry = { actor: id, inner, detached: false };
    live.push(entry);
    return {
      status: (): TaskStatus => {
        if (entry.detached) return 'failure';
        const s = inner.status();
        if (s !== 'running') { const i = live.indexOf(entry); if (i >= 0) live.splice(i, 1); }
        return s;
      },
      terminate: () => { if (!entry.detached) inner.terminate(); },
    };
  };

  return {
    diagnostics,
    start,
    detach(actorId) {
      for (let i = live.length - 1; i >= 0; i--) {
        const e = live[i];
        if (e.actor !== actorId) continue;
        if (e.inner.status() === 'running' && !e.inner.terminating()) e.inner.terminate();
        e.detached = true;
        live.splice(i, 1);
      }
    },
  };
}
