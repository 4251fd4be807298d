/**
 * Scheduler test fixtures: scripted bodies under Actors at positions the test moves, a tree
 * library validated against the standard node registry, and helpers to read the log.
 */
import { createActor, createScriptedBody, type BodyScriptInput, type ScriptedBody } from '../../../src/behavior/body/index.ts';
import { createScheduler, type Scheduler, type SchedulerLogEntry, type SchedulerOptions } from '../../../src/behavior/scheduler/index.ts';
import { behaviorTickTime, createNodeRegistry, validateBehaviorTree, type BehaviorTreeDef, type StatusLogEntry, type TreeArgs, type TreeNodeDef } from '../../../src/behavior/tree/index.ts';

/** Validates a tree (throws with the messages when it is not valid). */
export function tree(id: string, root: TreeNodeDef, params: Record<string, unknown> = {}): BehaviorTreeDef {
  const v = validateBehaviorTree({ kind: 'behavior-tree', schemaVersion: 1, id, params, root }, { registry: createNodeRegistry() });
  if (!v.ok) throw new Error(`${id}: ${v.diagnostics.map((d) => d.message).join('; ')}`);
  return v.tree;
}

/** Capability scripts: reach slow with a 6-tick fade, gestures 10 ticks, walking 20 ticks. */
export const SCRIPT: BodyScriptInput['capabilities'] = {
  GoTo: { ticks: 20 }, ReachFor: { ticks: 60, stopTicks: 6 }, Gesture: { ticks: 10, stopTicks: 2 },
  Face: { ticks: 3 }, GazeAt: { ticks: 3 }, Say: { ticks: 1 }, SitDown: { ticks: 5 }, StandUp: { ticks: 5 },
};

export interface Cast {
  readonly scheduler: Scheduler;
  readonly bodies: Record<string, ScriptedBody>;
  readonly pos: Record<string, number[]>;
  /** Behavior ticks so far. */
  ticks: number;
  run(n: number): void;
  /** Ticks until `done` or `max` ticks; returns the ticks taken. */
  until(done: () => boolean, max?: number): number;
}

/** A scheduler over scripted actors: `actors` maps id to position, tags and personal tree. */
export function cast(library: Record<string, BehaviorTreeDef>, actors: Record<string, { at: number[]; tags?: string[]; personal?: string; args?: TreeArgs }>, opts: Partial<SchedulerOptions> = {}): Cast {
  const scheduler = createScheduler({ registry: createNodeRegistry(), library, seed: 7, ...opts });
  const bodies: Record<string, ScriptedBody> = {};
  const pos: Record<string, number[]> = {};
  for (const [id, a] of Object.entries(actors)) {
    bodies[id] = createScriptedBody({ characterId: id, capabilities: SCRIPT });
    pos[id] = [...a.at];
    scheduler.addActor({
      id, actor: createActor(bodies[id]), tags: a.tags, position: () => pos[id],
      ...(a.personal !== undefined ? { personal: { tree: a.personal, args: a.args } } : {}),
    });
  }
  const c: Cast = {
    scheduler, bodies, pos, ticks: 0,
    run(n) { for (let i = 0; i < n; i++) scheduler.tick({ time: behaviorTickTime(c.ticks++) }); },
    until(done, max = 3000) { let k = 0; while (k < max && !done()) { c.run(1); k++; } return k; },
  };
  return c;
}

/** 'state@tick' of one actor's process transitions. */
export function processHistory(log: readonly SchedulerLogEntry[], actor: string): string[] {
  return log.filter((e) => 'kind' in e && e.kind === 'process' && e.actor === actor)
    .map((e) => `${(e as { state: string }).state}@${Math.round(e.time * 30)}`);
}

/** 'status@tick' (with the reason when failed) of one event's transitions. */
export function eventHistory(log: readonly SchedulerLogEntry[], event: string): string[] {
  return log.filter((e) => 'kind' in e && e.kind === 'event' && e.event === event)
    .map((e) => { const x = e as { status: string; reason?: string }; return `${x.status}${x.reason !== undefined ? `:${x.reason}` : ''}@${Math.round(e.time * 30)}`; });
}

/** 'status@tick' of one tree node (path in the tree with that id). */
export function nodeHistory(log: readonly SchedulerLogEntry[], treeId: string, path = 'root'): string[] {
  return log.filter((e): e is StatusLogEntry => !('kind' in e) && e.tree === treeId && e.path === path)
    .map((e) => `${e.status}@${Math.round(e.time * 30)}`);
}

/** The tick of the first log entry matching `pred`, or -1. */
export function tickOf(log: readonly SchedulerLogEntry[], pred: (e: SchedulerLogEntry) => boolean): number {
  const e = log.find(pred);
  return e === undefined ? -1 : Math.round(e.time * 30);
}
