/**
 * The UseAffordance wiring (issue 6): the scheduler's `AffordanceHandler` over an object
 * world. A tree leaf `useAffordance { object, affordance }` names an object by id, or, when
 * no object has that id, by kind (the first object of that kind with room: "find a free
 * seat"). Seat affordances pick the free seat nearest the actor (its position as `from`)
 * when the stage knows positions. The affordance `take` is the coded hand-over: the actor
 * receives the object from its holder (src/behavior/objects/hand-over.ts).
 */
import { diagnostic } from '../../core/diagnostics/index.ts';
import type { Actor } from '../body/index.ts';
import { handOver, refusedAffordance, startAffordanceTask, type AffordanceHandle, type ObjectWorld } from '../objects/index.ts';
import type { AffordanceHandler } from '../scheduler/index.ts';
import type { SceneRefs } from '../tree/index.ts';

/** The affordance name that runs a hand-over to the acting actor from the object's holder. */
export const TAKE_AFFORDANCE = 'take';

/** Handler options. */
export interface AffordanceHandlerOptions {
  /** An actor's root position [x, y, z] (for the nearest free seat). */
  readonly positionOf?: (actor: string) => readonly number[] | undefined;
  /** Called with every handle started (tests and the monitor). */
  readonly onStart?: (handle: AffordanceHandle, actor: string) => void;
}

/** True when some object of the world has this kind. */
export function hasObjectKind(objects: ObjectWorld, kind: string): boolean {
  return objects.ids().some((id) => objects.get(id)?.kind === kind);
}

/** Starts the hand-over of `object` from its holder to `receiver`. */
function take(objects: ObjectWorld, object: string, receiver: string, actors: ReadonlyMap<string, Actor>): AffordanceHandle {
  const holder = objects.holder(object);
  const giver = holder === null ? undefined : actors.get(holder);
  const taker = actors.get(receiver);
  if (objects.get(object) === undefined || giver === undefined || taker === undefined) {
    const why = objects.get(object) === undefined ? `there is no object "${object}"` : `"${object}" has no holder among the actors`;
    const code = objects.get(object) === undefined ? 'behavior/unknown-object' : 'behavior/unknown-actor';
    return refusedAffordance(objects.nextId(), object, TAKE_AFFORDANCE, {}, [diagnostic(code, ['objects', object], why)]);
  }
  return handOver(objects, object, giver, taker);
}

/** The AffordanceHandler of a scheduler whose smart objects live in `objects`. */
export function createAffordanceHandler(objects: ObjectWorld, options: AffordanceHandlerOptions = {}): AffordanceHandler {
  return (args, actorId, actors) => {
    const { object, affordance, actor: _actor, ...rest } = args;
    void _actor;
    let h: AffordanceHandle;
    if (typeof object === 'string' && affordance === TAKE_AFFORDANCE && objects.get(object)?.affordances[TAKE_AFFORDANCE] === undefined) {
      h = take(objects, object, actorId, actors);
    } else {
      const actor = actors.get(actorId) as Actor; // the task runner checked the actor
      const byKind = typeof object === 'string' && objects.get(object) === undefined && hasObjectKind(objects, object);
      const from = rest.from ?? options.positionOf?.(actorId);
      h = startAffordanceTask(objects, actor, {
        ...rest, ...(byKind ? { kind: object } : { object }), affordance,
        ...(from !== undefined ? { from: [...(from as readonly number[])] } : {}),
      });
    }
    options.onStart?.(h, actorId);
    return h;
  };
}

/**
 * Scene references for checkTreeReferences where objects may be named by kind: an object
 * value is known when it is an object id or an object kind of the world.
 */
export function stageSceneRefs(objects: ObjectWorld, actors: readonly string[], hasClip?: SceneRefs['hasClip']): SceneRefs {
  return {
    hasActor: (id) => actors.includes(id),
    hasObject: (id) => objects.get(id) !== undefined || hasObjectKind(objects, id),
    ...(hasClip !== undefined ? { hasClip } : {}),
  };
}
