/**
 * The tree runner: ticks an instantiated tree at the behavior rate (30 Hz of simulated
 * time, driven by the caller's clock), owns every node's tick and halt (restarts, halting,
 * the status log) and runs a termination request to its end, which may take several ticks:
 * the tree is `terminating` until every running task has ended, then `terminated`.
 *
 * The log gets one entry per status change of any node: `running`, `success`, `failure`, and
 * `halting` / `halted` while a halt runs through it. The root's `halting` and `halted` are the
 * tree's terminating and terminated. Node state is plain data (`snapshot()`); task handles
 * are not part of it. Deterministic: time comes from the clock, randomness from `rng`.
 */
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { Rng } from '../../core/world/rng.ts';
import { instantiateTree, type InstanceNode, type TreeArgs } from './instantiate.ts';
import type { NodeState, NodeStatus, TickContext } from './node-behavior.ts';
import type { NodeTypeRegistry } from './registry.ts';
import type { BehaviorTreeDef } from './schema.ts';
import type { ConditionRegistry, ResolvedArgs, TaskHandle, TaskRunner } from './task-runner.ts';
import type { TreeLibrary } from './validate.ts';

/** The behavior rate, ticks per simulated second (every second 60 Hz world frame). */
export const BEHAVIOR_HZ = 30;

/** A tree's status as a whole. */
export type TreeStatus = 'idle' | 'running' | 'success' | 'failure' | 'terminating' | 'terminated';

/** A node status as the log records it. */
export type LogStatus = NodeStatus | 'halting' | 'halted';

/** One status change. */
export interface StatusLogEntry {
  /** Simulated time, seconds. */
  readonly time: number;
  /** The id of the tree the runner was created for. */
  readonly tree: string;
  /** The node's instance path: 'root', 'root/0/1', ... */
  readonly path: string;
  readonly status: LogStatus;
}

/** The simulated clock a tick reads. */
export interface BehaviorClock {
  /** Simulated time, seconds. */
  readonly time: number;
}

/** What a runner needs besides the tree. */
export interface TreeRunnerOptions {
  readonly registry: NodeTypeRegistry;
  readonly tasks: TaskRunner;
  /** The seeded stream of the tree's owner (weighted random nodes draw from it). */
  readonly rng: Rng;
  /** Values for the tree's parameters. Default none (defaults apply). */
  readonly args?: TreeArgs;
  readonly library?: TreeLibrary;
  readonly conditions?: ConditionRegistry;
  /** The tree's owner, an actor id; task leaves without an `actor` argument act for it. */
  readonly owner?: string;
  /** Where to append status changes (shared by several runners); default a new array. */
  readonly log?: StatusLogEntry[];
}

/** The plain-data state of a runner (task handles excluded). */
export interface TreeRunnerSnapshot {
  readonly status: TreeStatus;
  readonly terminationRequested: boolean;
  readonly nodes: NodeState[];
}

/** A running tree. */
export interface TreeRunner {
  readonly treeId: string;
  /** Instance paths, by instance node index. */
  readonly paths: readonly string[];
  /** The log this runner appends to. */
  readonly log: readonly StatusLogEntry[];
  status(): TreeStatus;
  /** One behavior tick at `clock.time`; returns the tree's status. A finished tree stays finished. */
  tick(clock: BehaviorClock): TreeStatus;
  /**
   * Asks the tree to stop: from the next tick, halts propagate to every running node; the
   * tree is `terminating` until every running task has ended, then `terminated`. No effect
   * on a finished tree; a tree never ticked is `terminated` at once.
   */
  requestTermination(): void;
  /** The status of the node at `path`, or undefined when there is none. */
  nodeStatus(path: string): NodeState['status'] | undefined;
  /** A deep copy of the runner's plain-data state. */
  snapshot(): TreeRunnerSnapshot;
}

/** The result of creating a runner. */
export type TreeRunnerResult =
  | { readonly ok: true; readonly runner: TreeRunner }
  | { readonly ok: false; readonly diagnostics: Diagnostic[] };

function freshState(): NodeState {
  return { status: 'idle', halting: false, cursor: 0, startTime: 0, outcome: null, order: [], terminateSent: false };
}

class Runner implements TreeRunner, TickContext {
  readonly treeId: string;
  readonly paths: readonly string[];
  readonly log: StatusLogEntry[];
  readonly rng: Rng;
  readonly tasks: TaskRunner;
  readonly conditions: ConditionRegistry;
  readonly owner: string | undefined;
  time = 0;
  private treeStatus: TreeStatus = 'idle';
  private terminationRequested = false;
  private readonly nodes: InstanceNode[];
  private readonly states: NodeState[];
  private readonly handles: (TaskHandle | null)[];
  private readonly indexOfPath: Map<string, number>;

  constructor(tree: BehaviorTreeDef, nodes: InstanceNode[], opts: TreeRunnerOptions) {
    this.treeId = tree.id;
    this.nodes = nodes;
    this.paths = nodes.map((n) => n.path);
    this.indexOfPath = new Map(this.paths.map((p, i) => [p, i]));
    this.states = nodes.map(freshState);
    this.handles = nodes.map(() => null);
    this.log = opts.log ?? [];
    this.rng = opts.rng;
    this.tasks = opts.tasks;
    this.conditions = opts.conditions ?? {};
    this.owner = opts.owner;
  }

  status(): TreeStatus {
    return this.treeStatus;
  }

  tick(clock: BehaviorClock): TreeStatus {
    const s = this.treeStatus;
    if (s === 'success' || s === 'failure' || s === 'terminated') return s;
    this.time = clock.time;
    if (this.terminationRequested) {
      this.treeStatus = this.haltChild(0) ? 'terminated' : 'terminating';
    } else {
      this.treeStatus = this.tickChild(0);
    }
    return this.treeStatus;
  }

  requestTermination(): void {
    const s = this.treeStatus;
    if (s === 'success' || s === 'failure' || s === 'terminated') return;
    this.terminationRequested = true;
    this.treeStatus = s === 'idle' ? 'terminated' : 'terminating';
  }

  nodeStatus(path: string): NodeState['status'] | undefined {
    const i = this.indexOfPath.get(path);
    return i === undefined ? undefined : this.states[i].status;
  }

  snapshot(): TreeRunnerSnapshot {
    return {
      status: this.treeStatus,
      terminationRequested: this.terminationRequested,
      nodes: this.states.map((s) => ({ ...s, order: [...s.order] })),
    };
  }

  // TickContext

  state(node: number): NodeState {
    return this.states[node];
  }

  args(node: number): ResolvedArgs {
    return this.nodes[node].args;
  }

  children(node: number): readonly number[] {
    return this.nodes[node].children;
  }

  handle(node: number): TaskHandle | null {
    return this.handles[node];
  }

  setHandle(node: number, handle: TaskHandle | null): void {
    this.handles[node] = handle;
  }

  tickChild(child: number): NodeStatus {
    const st = this.states[child];
    const behavior = this.nodes[child].spec.behavior;
    if (st.status !== 'running') {
      st.halting = false;
      st.cursor = 0;
      st.startTime = this.time;
      st.outcome = null;
      st.order.length = 0;
      st.terminateSent = false;
      behavior.start?.(this, child);
    }
    const s = behavior.tick(this, child);
    this.setStatus(child, s);
    return s;
  }

  haltChild(child: number): boolean {
    const st = this.states[child];
    if (st.status !== 'running') return true;
    if (!st.halting) {
      st.halting = true;
      this.record(child, 'halting');
    }
    const behavior = this.nodes[child].spec.behavior;
    const done = behavior.halt !== undefined ? behavior.halt(this, child) : this.haltChildren(child, -1);
    if (done) {
      st.halting = false;
      st.status = 'idle';
      this.record(child, 'halted');
    }
    return done;
  }

  haltChildren(node: number, except: number): boolean {
    const kids = this.nodes[node].children;
    let all = true;
    for (let k = 0; k < kids.length; k++) {
      if (kids[k] === except) continue;
      if (!this.haltChild(kids[k])) all = false;
    }
    return all;
  }

  private setStatus(node: number, s: NodeStatus): void {
    const st = this.states[node];
    if (st.status === s) return;
    st.status = s;
    this.record(node, s);
  }

  private record(node: number, status: LogStatus): void {
    this.log.push({ time: this.time, tree: this.treeId, path: this.nodes[node].path, status });
  }
}

/**
 * Creates a runner for a validated tree with argument values for its parameters; argument
 * values that do not fit come back as `behavior/bad-argument` diagnostics.
 */
export function createTreeRunner(tree: BehaviorTreeDef, opts: TreeRunnerOptions): TreeRunnerResult {
  const inst = instantiateTree(tree, opts.args ?? {}, opts.registry, opts.library);
  if (!inst.ok) return inst;
  return { ok: true, runner: new Runner(tree, inst.nodes, opts) };
}

/** The simulated time of behavior tick `n` (n / 30 s), exact for the world's 60 Hz frames. */
export function behaviorTickTime(n: number): number {
  return (2 * n) / 60;
}
