/**
 * Composite node behaviors: sequence, selector, parallel (all / any), race and the
 * weighted random selector and sequence. A composite that has decided its result while
 * other children still run halts them first and reports only once they have stopped, so a
 * parent never sees a result while a task of its subtree still runs.
 */
import type { NodeBehavior, NodeStatus, TickContext } from './node-behavior.ts';

/** Runs children[order[cursor]] in turn; `stopOn` ends the walk with that status. */
function walk(ctx: TickContext, node: number, stopOn: NodeStatus, ordered: boolean): NodeStatus {
  const st = ctx.state(node);
  const kids = ctx.children(node);
  const end: NodeStatus = stopOn === 'failure' ? 'success' : 'failure';
  while (st.cursor < kids.length) {
    const child = kids[ordered ? st.order[st.cursor] : st.cursor];
    const s = ctx.tickChild(child);
    if (s === 'running') return 'running';
    if (s === stopOn) return stopOn;
    st.cursor++;
  }
  return end;
}

/** Ticks children in order; fails at the first failure, succeeds when all succeed. */
export const sequenceBehavior: NodeBehavior = {
  tick: (ctx, node) => walk(ctx, node, 'failure', false),
};

/** Ticks children in order; succeeds at the first success, fails when all fail. */
export const selectorBehavior: NodeBehavior = {
  tick: (ctx, node) => walk(ctx, node, 'success', false),
};

/** Reports a decided outcome once every other running child has stopped. */
function finish(ctx: TickContext, node: number): NodeStatus {
  const st = ctx.state(node);
  return ctx.haltChildren(node, -1) ? (st.outcome as NodeStatus) : 'running';
}

/**
 * Ticks every unfinished child each tick. Policy `all`: succeeds when all succeed, fails at
 * the first failure. Policy `any`: succeeds at the first success, fails when all fail.
 * Children still running when the result is decided are halted first.
 */
export const parallelBehavior: NodeBehavior = {
  start(ctx, node) {
    const order = ctx.state(node).order;
    for (let k = ctx.children(node).length; k > 0; k--) order.push(0);
  },
  tick(ctx, node) {
    const st = ctx.state(node);
    if (st.outcome !== null) return finish(ctx, node);
    const any = ctx.args(node).policy === 'any';
    const kids = ctx.children(node);
    let nSuccess = 0, nFailure = 0;
    for (let k = 0; k < kids.length; k++) {
      if (st.order[k] === 0) {
        const s = ctx.tickChild(kids[k]);
        if (s !== 'running') st.order[k] = s === 'success' ? 1 : 2;
        if ((any && s === 'success') || (!any && s === 'failure')) {
          st.outcome = s;
          return finish(ctx, node);
        }
      }
      if (st.order[k] === 1) nSuccess++;
      else if (st.order[k] === 2) nFailure++;
    }
    if (nSuccess + nFailure < kids.length) return 'running';
    return any ? 'failure' : 'success';
  },
};

/** The first child to finish wins (success or failure); the others are halted, then it reports. */
export const raceBehavior: NodeBehavior = {
  tick(ctx, node) {
    const st = ctx.state(node);
    if (st.outcome !== null) return finish(ctx, node);
    const kids = ctx.children(node);
    for (let k = 0; k < kids.length; k++) {
      const s = ctx.tickChild(kids[k]);
      if (s !== 'running') {
        st.outcome = s;
        return finish(ctx, node);
      }
    }
    return kids.length === 0 ? 'failure' : 'running';
  },
};

/**
 * Draws an order of `n` children by weighted sampling without replacement from the
 * runner's seeded stream (one draw per child but the last). Weights missing or all zero
 * mean equal weights; a zero weight puts the child after every weighted one.
 */
export function weightedOrder(ctx: TickContext, weights: readonly number[] | null, n: number): number[] {
  const w: number[] = [];
  for (let k = 0; k < n; k++) w.push(weights !== null && k < weights.length ? weights[k] : 1);
  if (w.every((x) => x <= 0)) w.fill(1);
  const left: number[] = [];
  for (let k = 0; k < n; k++) left.push(k);
  const order: number[] = [];
  while (left.length > 1) {
    let total = 0;
    for (let j = 0; j < left.length; j++) total += w[left[j]];
    if (total <= 0) break;
    let r = ctx.rng.next() * total;
    let pick = left.length - 1;
    for (let j = 0; j < left.length; j++) {
      r -= w[left[j]];
      if (r < 0 && w[left[j]] > 0) { pick = j; break; }
    }
    order.push(left[pick]);
    left.splice(pick, 1);
  }
  for (let j = 0; j < left.length; j++) order.push(left[j]);
  return order;
}

function startWeighted(ctx: TickContext, node: number): void {
  const w = ctx.args(node).weights;
  const weights = Array.isArray(w) ? w.map((x) => (typeof x === 'number' ? x : 0)) : null;
  ctx.state(node).order = weightedOrder(ctx, weights, ctx.children(node).length);
}

/** A selector over a weighted random order drawn when it starts. */
export const weightedSelectorBehavior: NodeBehavior = {
  start: startWeighted,
  tick: (ctx, node) => walk(ctx, node, 'success', true),
};

/** A sequence over a weighted random order drawn when it starts. */
export const weightedSequenceBehavior: NodeBehavior = {
  start: startWeighted,
  tick: (ctx, node) => walk(ctx, node, 'failure', true),
};
