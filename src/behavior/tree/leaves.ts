/**
 * Leaf node behaviors: wait (simulated seconds), condition (a named predicate), and task
 * leaves that start a capability through the TaskRunner (actor capabilities, say,
 * useAffordance). A task leaf's halt sends terminate() once and then waits for the task to
 * leave `running`, which may take several ticks.
 */
import type { NodeBehavior, TickContext } from './node-behavior.ts';
import type { ResolvedArgs } from './task-runner.ts';
import { TIME_EPSILON } from './decorators.ts';

/** Seconds of speech per character of text when a `say` gives no duration. */
export const SAY_SECONDS_PER_CHAR = 0.07;
/** The shortest default duration of a `say`, seconds. */
export const SAY_MIN_SECONDS = 1;

/** The default duration of saying `text`, seconds: max(1, 0.07 * length). */
export function sayDuration(text: string): number {
  return Math.max(SAY_MIN_SECONDS, SAY_SECONDS_PER_CHAR * text.length);
}

/** Succeeds once `duration` seconds of simulated time have passed since it started. */
export const waitBehavior: NodeBehavior = {
  tick(ctx, node) {
    const seconds = ctx.args(node).duration as number;
    return ctx.time - ctx.state(node).startTime >= seconds - TIME_EPSILON ? 'success' : 'running';
  },
  halt: () => true,
};

/** Looks up `name` in the condition registry and tests it with `args`; unknown fails. */
export const conditionBehavior: NodeBehavior = {
  tick(ctx, node) {
    const a = ctx.args(node);
    const spec = typeof a.name === 'string' ? ctx.conditions[a.name] : undefined;
    if (spec === undefined) return 'failure';
    const inner = a.args !== undefined && a.args !== null && typeof a.args === 'object' && !Array.isArray(a.args)
      ? a.args : {};
    return spec.test(inner, actorOf(ctx, node)) ? 'success' : 'failure';
  },
  halt: () => true,
};

function actorOf(ctx: TickContext, node: number): string | undefined {
  const actor = ctx.args(node).actor;
  return typeof actor === 'string' ? actor : ctx.owner;
}

/** How a task leaf turns its node arguments into a capability call. */
export type TaskArgsMapper = (args: ResolvedArgs) => ResolvedArgs;

/**
 * A task leaf: starts `capability` with `mapArgs(nodeArgs)` (default: the node's arguments
 * without `actor`) for the node's `actor` argument or the tree's owner, and reports the
 * task's status.
 */
export function taskBehavior(capability: string, mapArgs?: TaskArgsMapper): NodeBehavior {
  return {
    start(ctx, node) {
      const a = ctx.args(node);
      const callArgs = mapArgs !== undefined ? mapArgs(a) : withoutActor(a);
      ctx.setHandle(node, ctx.tasks.start(capability, callArgs, actorOf(ctx, node)));
    },
    tick(ctx, node) {
      const h = ctx.handle(node);
      if (h === null) return 'failure';
      const s = h.status();
      if (s !== 'running') ctx.setHandle(node, null);
      return s;
    },
    halt(ctx, node) {
      const h = ctx.handle(node);
      if (h === null) return true;
      const st = ctx.state(node);
      if (!st.terminateSent) {
        st.terminateSent = true;
        h.terminate();
      }
      if (h.status() === 'running') return false;
      ctx.setHandle(node, null);
      return true;
    },
  };
}

function withoutActor(a: ResolvedArgs): ResolvedArgs {
  const out: { [k: string]: ResolvedArgs[string] } = {};
  for (const k of Object.keys(a)) if (k !== 'actor') out[k] = a[k];
  return out;
}

/** `say`: the Say capability with `text` and `duration` (default from the text's length). */
export const sayBehavior: NodeBehavior = taskBehavior('Say', (a) => {
  const text = typeof a.text === 'string' ? a.text : '';
  const duration = typeof a.duration === 'number' ? a.duration : sayDuration(text);
  return { text, duration };
});
