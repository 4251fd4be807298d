/**
 * The abstract leaf interface the tree runs against: a TaskRunner that starts a capability
 * as a task (the Actor layer implements it; tests use a scripted double), and a registry of
 * named conditions. Nothing here knows about Body, navigation or choreographers.
 */

/** A resolved argument value: `$name` references are already replaced by parameter values. */
export type ArgValue = string | number | boolean | null | ArgValue[] | { [key: string]: ArgValue };

/** The resolved arguments of a node or task, by name. */
export type ResolvedArgs = { readonly [name: string]: ArgValue };

/** What a task reports: it runs until it succeeds or fails. */
export type TaskStatus = 'running' | 'success' | 'failure';

/** A running capability task. */
export interface TaskHandle {
  /** The task's status now. */
  status(): TaskStatus;
  /**
   * Asks the task to stop. The status may stay `running` for several ticks while it winds
   * down (a reach fades out); it then becomes `success` or `failure`. Called at most once.
   */
  terminate(): void;
}

/** Starts capability tasks for the tree's actors. */
export interface TaskRunner {
  /**
   * Starts `capability` (`GoTo`, `SitDown`, `Say`, `UseAffordance`, ...) with `args` for
   * `actor` (an actor id; undefined means the tree's owner). Returns at once.
   */
  start(capability: string, args: ResolvedArgs, actor: string | undefined): TaskHandle;
}

/** A named predicate a `condition` node looks up. */
export interface ConditionSpec {
  /** One line for the palette. */
  readonly description: string;
  /** True for success, false for failure; `args` already resolved. Must be deterministic. */
  test(args: ResolvedArgs, actor: string | undefined): boolean;
}

/** Conditions by name; passed in, never a module singleton. */
export type ConditionRegistry = { readonly [name: string]: ConditionSpec };
