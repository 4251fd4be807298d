/**
 * The stage (issue 6): one object that puts the scheduler, the actors and the smart objects
 * together. The scheduler's UseAffordance goes to the object world (createAffordanceHandler),
 * targets naming an object resolve to its position, and each behavior tick runs in the
 * order the object world needs: actors -> scheduler (triggers, events, trees) -> object
 * world. The `near` condition (conditions.ts) is added to the given ones. Call `afterFrame` after every 60 Hz world frame (ticks on even frames, 30 Hz).
 */
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import { createObjectWorld, type AffordanceHandle, type ObjectWorld } from '../objects/index.ts';
import { createScheduler, type ActorRegistration, type Scheduler, type SchedulerOptions } from '../scheduler/index.ts';
import type { BehaviorClock } from '../tree/index.ts';
import { createAffordanceHandler } from './affordances.ts';
import { createStageConditions } from './conditions.ts';

/** Stage options: the scheduler's, less the wiring the stage does, plus the smart objects. */
export interface StageOptions extends Omit<SchedulerOptions, 'affordances' | 'objectPoint'> {
  /** Smart object documents (validated; invalid ones are left out, see `diagnostics`). */
  readonly objects?: readonly unknown[];
  /** An object world built elsewhere (instead of `objects`). */
  readonly objectWorld?: ObjectWorld;
}

/** The stage. */
export interface Stage {
  readonly scheduler: Scheduler;
  readonly objects: ObjectWorld;
  /** Object validation, then the scheduler's diagnostics, then refused affordances. */
  diagnostics(): Diagnostic[];
  /** Registers an actor with the scheduler (its position also serves seat choice). */
  addActor(reg: ActorRegistration): void;
  /**
   * Removes an actor: the scheduler fails its event and releases the others, and every
   * affordance it is still using is terminated (its seat is freed once the task has ended).
   */
  removeActor(id: string): void;
  /** Every affordance handle a tree started, with its actor, in start order. */
  readonly affordances: readonly { readonly actor: string; readonly handle: AffordanceHandle }[];
  /** One behavior tick: the scheduler (actors, then trees), then the object world. */
  tick(clock: BehaviorClock): void;
  /** Call after every 60 Hz world frame: ticks on even frames. */
  afterFrame(frame: number, time: number): void;
}

/** Builds a stage. Bind-time: allocates. */
export function createStage(opts: StageOptions): Stage {
  const objects = opts.objectWorld ?? createObjectWorld(opts.objects ?? []);
  const positions = new Map<string, () => readonly number[]>();
  const started: { actor: string; handle: AffordanceHandle }[] = [];
  const handler = createAffordanceHandler(objects, {
    positionOf: (id) => positions.get(id)?.(),
    onStart: (handle, actor) => { started.push({ actor, handle }); },
  });
  const { objects: _docs, objectWorld: _ow, ...schedulerOpts } = opts;
  void _docs; void _ow;
  const positionOf = (id: string): readonly number[] | undefined => positions.get(id)?.();
  const scheduler = createScheduler({
    ...schedulerOpts, affordances: handler,
    conditions: { ...createStageConditions(positionOf), ...opts.conditions },
    objectPoint: (id) => { const o = objects.get(id); return o === undefined ? undefined : [...o.position]; },
  });
  const actorsById = new Map<string, ActorRegistration['actor']>();
  /** Removed actors still winding down an affordance (a terminated walk must stop first). */
  const draining = new Map<string, ActorRegistration['actor']>();
  const usingAffordance = (id: string): boolean => started.some((s) => s.actor === id && s.handle.status() === 'running');
  const tick = (clock: BehaviorClock): void => {
    for (const [id, actor] of draining) {
      actor.tick(clock);
      if (!usingAffordance(id)) draining.delete(id);
    }
    scheduler.tick(clock);
    objects.tick({ time: clock.time });
  };
  return {
    scheduler, objects, affordances: started,
    diagnostics: () => [...objects.diagnostics, ...scheduler.diagnostics, ...started.flatMap((s) => s.handle.diagnostics)],
    addActor(reg) { positions.set(reg.id, reg.position); actorsById.set(reg.id, reg.actor); scheduler.addActor(reg); },
    removeActor(id) {
      for (const s of started) if (s.actor === id && s.handle.status() === 'running') s.handle.terminate();
      const actor = actorsById.get(id);
      if (actor !== undefined && usingAffordance(id)) draining.set(id, actor);
      actorsById.delete(id);
      scheduler.removeActor(id);
    },
    tick,
    afterFrame(frame, time) { if (frame % 2 === 0) tick({ time }); },
  };
}
