/**
 * Decorator node behaviors: loop, invert, forceSuccess, forceFailure, timeout and the
 * subtree call (which, once instantiated, is a pass-through over the callee's root).
 */
import type { NodeBehavior } from './node-behavior.ts';

/** Tolerance when comparing simulated times (s): ticks come at multiples of 1/30 s. */
export const TIME_EPSILON = 1e-9;

/**
 * Repeats its child: `count` successes give success (no count: forever); a failure of the
 * child fails the loop. A child that finishes after running restarts in the same tick (so
 * no tick is lost between rounds); a child that finishes in the tick it started waits for
 * the next one, so an instant child cannot spin a tick forever.
 */
export const loopBehavior: NodeBehavior = {
  tick(ctx, node) {
    const st = ctx.state(node);
    const count = ctx.args(node).count;
    const child = ctx.children(node)[0];
    const wasRunning = ctx.state(child).status === 'running';
    let s = ctx.tickChild(child);
    if (s !== 'success') return s;
    st.cursor++;
    if (typeof count === 'number' && st.cursor >= count) return 'success';
    if (!wasRunning) return 'running';
    s = ctx.tickChild(child);
    if (s !== 'success') return s;
    st.cursor++;
    return typeof count === 'number' && st.cursor >= count ? 'success' : 'running';
  },
};

/** Swaps its child's success and failure. */
export const invertBehavior: NodeBehavior = {
  tick(ctx, node) {
    const s = ctx.tickChild(ctx.children(node)[0]);
    return s === 'running' ? s : s === 'success' ? 'failure' : 'success';
  },
};

/** Succeeds whenever its child finishes. */
export const forceSuccessBehavior: NodeBehavior = {
  tick: (ctx, node) => (ctx.tickChild(ctx.children(node)[0]) === 'running' ? 'running' : 'success'),
};

/** Fails whenever its child finishes. */
export const forceFailureBehavior: NodeBehavior = {
  tick: (ctx, node) => (ctx.tickChild(ctx.children(node)[0]) === 'running' ? 'running' : 'failure'),
};

/**
 * Runs its child for at most `duration` seconds of simulated time; then halts it (which may take
 * several ticks) and fails once it has stopped.
 */
export const timeoutBehavior: NodeBehavior = {
  tick(ctx, node) {
    const st = ctx.state(node);
    const child = ctx.children(node)[0];
    if (st.outcome === null) {
      const seconds = ctx.args(node).duration as number;
      if (ctx.time - st.startTime < seconds - TIME_EPSILON) return ctx.tickChild(child);
      st.outcome = 'failure';
    }
    return ctx.haltChild(child) ? 'failure' : 'running';
  },
};

/** A subtree call: the callee's root is its one child, instantiated with the bound arguments. */
export const subtreeBehavior: NodeBehavior = {
  tick: (ctx, node) => ctx.tickChild(ctx.children(node)[0]),
};
