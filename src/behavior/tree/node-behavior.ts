/**
 * The runtime contract of a node type (after BehaviorTree.CPP): the runner owns `tick` and
 * `halt` of every node (status bookkeeping, restarts, the log), and a node type only says
 * what one tick and one halt step do. Node state is plain data (`NodeState`), so a runner's
 * state can be copied for snapshots; task handles live beside it.
 */
import type { Rng } from '../../core/world/rng.ts';
import type { ConditionRegistry, ResolvedArgs, TaskHandle, TaskRunner } from './task-runner.ts';

/** The status a node reports from a tick. */
export type NodeStatus = 'running' | 'success' | 'failure';

/** Per-node runtime state; plain data. Reset when the node starts. */
export interface NodeState {
  /** `idle` before the first tick and after a halt completes. */
  status: 'idle' | NodeStatus;
  /** True while a halt is in progress (the node is still running). */
  halting: boolean;
  /** The current child (sequence, selector) or the count of completed loops. */
  cursor: number;
  /** Simulated time (s) at which the node started. */
  startTime: number;
  /** A result decided but not yet reported, while children wind down (race, timeout, parallel). */
  outcome: NodeStatus | null;
  /** Child order (weighted random nodes), or per-child results of a parallel (0 pending, 1 success, 2 failure). */
  order: number[];
  /** A task leaf: whether terminate() was sent. */
  terminateSent: boolean;
}

/** What a node type sees while it ticks or halts. Index arguments are instance node indices. */
export interface TickContext {
  /** Simulated time, seconds. */
  readonly time: number;
  readonly rng: Rng;
  readonly tasks: TaskRunner;
  readonly conditions: ConditionRegistry;
  /** The tree's owner (an actor id), or undefined. */
  readonly owner: string | undefined;
  state(node: number): NodeState;
  /** The node's arguments with `$name` references resolved. */
  args(node: number): ResolvedArgs;
  /** The node's children (instance indices). */
  children(node: number): readonly number[];
  /** Ticks a child, starting it when it is not running. */
  tickChild(child: number): NodeStatus;
  /** One halt step of a child: true once it is no longer running. */
  haltChild(child: number): boolean;
  /** Halts every running child of `node` except `except` (-1 for none); true once all are stopped. */
  haltChildren(node: number, except: number): boolean;
  /** The node's task handle slot (task leaves). */
  handle(node: number): TaskHandle | null;
  setHandle(node: number, handle: TaskHandle | null): void;
}

/** How a node type runs. */
export interface NodeBehavior {
  /** Called when the node starts (its state already reset), before its first tick. */
  start?(ctx: TickContext, node: number): void;
  /** One tick of a running node. */
  tick(ctx: TickContext, node: number): NodeStatus;
  /**
   * One step of halting a running node; true once it has stopped. Called every tick until
   * it returns true. Default: halt every running child.
   */
  halt?(ctx: TickContext, node: number): boolean;
}
