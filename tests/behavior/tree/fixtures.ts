/**
 * Test fixtures for behavior trees: a scripted TaskRunner double whose tasks end after a
 * given number of ticks (and wind down for a given number after terminate()), tree builders
 * with defaults, and a loop that ticks a runner at 30 Hz of simulated time.
 */
import { createRng } from '../../../src/core/world/rng.ts';
import {
  BehaviorTreeSchema, behaviorTickTime, createNodeRegistry, createTreeRunner,
  type BehaviorTreeDef, type ConditionRegistry, type ResolvedArgs, type StatusLogEntry, type TaskHandle,
  type TaskRunner, type TaskStatus, type TreeArgs, type TreeLibrary, type TreeNodeDef, type TreeRunner, type TreeStatus,
} from '../../../src/behavior/tree/index.ts';

/** How a scripted task behaves. */
export interface TaskScript {
  /** Ticks until it ends on its own. Default 1. */
  ticks?: number;
  /** How it ends. Default success. */
  result?: 'success' | 'failure';
  /** Ticks it stays running after terminate(). Default 0. */
  windDown?: number;
}

/** One started task, for assertions. */
export interface ScriptedTask extends TaskHandle {
  readonly capability: string;
  readonly args: ResolvedArgs;
  readonly actor: string | undefined;
  /** The double's step count when it started. */
  readonly startedAt: number;
  terminated: boolean;
}

/** A TaskRunner double: scripts by capability name (or by `${capability}:${args.name}`). */
export class ScriptedTaskRunner implements TaskRunner {
  readonly tasks: ScriptedTask[] = [];
  steps = 0;
  constructor(private readonly scripts: { readonly [key: string]: TaskScript } = {}) {}

  start(capability: string, args: ResolvedArgs, actor: string | undefined): TaskHandle {
    const key = typeof args.name === 'string' ? `${capability}:${args.name}` : capability;
    const script = this.scripts[key] ?? this.scripts[capability] ?? {};
    let remaining = script.ticks ?? 1;
    let windDown = script.windDown ?? 0;
    let status: TaskStatus = remaining <= 0 ? (script.result ?? 'success') : 'running';
    const task: ScriptedTask & { step(): void } = {
      capability, args, actor, startedAt: this.steps, terminated: false,
      status: () => status,
      terminate() {
        if (task.terminated) throw new Error('terminate() called twice');
        task.terminated = true;
        if (status === 'running' && windDown <= 0) status = 'failure';
      },
      step() {
        if (status !== 'running') return;
        if (task.terminated) {
          if (--windDown <= 0) status = 'failure';
        } else if (--remaining <= 0) {
          status = script.result ?? 'success';
        }
      },
    };
    this.tasks.push(task);
    return task;
  }

  /** Advances every running task by one tick. */
  step(): void {
    this.steps++;
    for (const t of this.tasks) (t as ScriptedTask & { step(): void }).step();
  }

  /** Tasks started for `capability`. */
  started(capability: string): ScriptedTask[] {
    return this.tasks.filter((t) => t.capability === capability);
  }
}

/** A parsed tree def with defaults: id 't', no params. */
export function makeTree(root: TreeNodeDef, opts: { id?: string; params?: Record<string, unknown> } = {}): BehaviorTreeDef {
  return BehaviorTreeSchema.parse({ kind: 'behavior-tree', schemaVersion: 1, id: opts.id ?? 't', params: opts.params ?? {}, root });
}

/** A gesture leaf (scripts key on `Gesture:<name>`). */
export const gesture = (name: string): TreeNodeDef => ({ type: 'gesture', args: { name } });

/** Everything a test needs to run a tree. */
export interface Harness {
  readonly runner: TreeRunner;
  readonly tasks: ScriptedTaskRunner;
  readonly log: StatusLogEntry[];
  /** The number of ticks so far. */
  ticks: number;
  /** One tick at time ticks/30, then one step of the tasks. */
  tick(): TreeStatus;
  /** Ticks until the tree is finished or `max` ticks have passed; returns the status. */
  runToEnd(max?: number): TreeStatus;
}

/** Builds a runner over `tree` with a scripted TaskRunner; throws if it cannot be created. */
export function makeHarness(tree: BehaviorTreeDef, opts: {
  scripts?: { [key: string]: TaskScript }; args?: TreeArgs; seed?: number; library?: TreeLibrary;
  conditions?: ConditionRegistry; owner?: string;
} = {}): Harness {
  const tasks = new ScriptedTaskRunner(opts.scripts);
  const log: StatusLogEntry[] = [];
  const r = createTreeRunner(tree, {
    registry: createNodeRegistry(), tasks, rng: createRng(opts.seed ?? 1), args: opts.args, library: opts.library,
    conditions: opts.conditions, owner: opts.owner, log,
  });
  if (!r.ok) throw new Error(`runner: ${r.diagnostics.map((d) => d.message).join('; ')}`);
  const h: Harness = {
    runner: r.runner, tasks, log, ticks: 0,
    tick() {
      const s = r.runner.tick({ time: behaviorTickTime(h.ticks) });
      h.ticks++;
      tasks.step();
      return s;
    },
    runToEnd(max = 10_000) {
      let s = r.runner.status();
      for (let i = 0; i < max; i++) {
        s = h.tick();
        if (s === 'success' || s === 'failure' || s === 'terminated') break;
      }
      return s;
    },
  };
  return h;
}

/** The log entries of one node path, as 'status@tick' strings (tick = time * 30). */
export function historyOf(log: readonly StatusLogEntry[], path: string): string[] {
  return log.filter((e) => e.path === path).map((e) => `${e.status}@${Math.round(e.time * 30)}`);
}
