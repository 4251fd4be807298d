/**
 * Composite semantics with the scripted TaskRunner: sequence, selector, parallel all / any,
 * race, and the weighted random selector and sequence (deterministic per seed).
 */
import { describe, expect, it } from 'vitest';
import { gesture, historyOf, makeHarness, makeTree } from './fixtures.ts';

const abc = [gesture('a'), gesture('b'), gesture('c')];

describe('sequence', () => {
  it('runs children in order and succeeds when all succeed', () => {
    const h = makeHarness(makeTree({ type: 'sequence', children: abc }), { scripts: { Gesture: { ticks: 2 } } });
    expect(h.runToEnd()).toBe('success');
    expect(h.tasks.tasks.map((t) => `${t.args.name}@${t.startedAt}`)).toEqual(['a@0', 'b@2', 'c@4']);
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'success@6']);
  });

  it('stops at the first failure', () => {
    const h = makeHarness(makeTree({ type: 'sequence', children: abc }), { scripts: { 'Gesture:b': { result: 'failure' } } });
    expect(h.runToEnd()).toBe('failure');
    expect(h.tasks.tasks.map((t) => t.args.name)).toEqual(['a', 'b']);
  });
});

describe('selector', () => {
  it('stops at the first success', () => {
    const h = makeHarness(makeTree({ type: 'selector', children: abc }), { scripts: { 'Gesture:a': { result: 'failure' } } });
    expect(h.runToEnd()).toBe('success');
    expect(h.tasks.tasks.map((t) => t.args.name)).toEqual(['a', 'b']);
  });

  it('fails when every child fails', () => {
    const h = makeHarness(makeTree({ type: 'selector', children: abc }), { scripts: { Gesture: { result: 'failure' } } });
    expect(h.runToEnd()).toBe('failure');
    expect(h.tasks.tasks).toHaveLength(3);
  });
});

describe('parallel', () => {
  it('with policy all succeeds when the slowest child succeeds', () => {
    const h = makeHarness(makeTree({ type: 'parallel', args: { policy: 'all' }, children: abc }), {
      scripts: { 'Gesture:a': { ticks: 1 }, 'Gesture:b': { ticks: 5 }, 'Gesture:c': { ticks: 3 } },
    });
    expect(h.runToEnd()).toBe('success');
    expect(h.tasks.tasks.every((t) => t.startedAt === 0)).toBe(true);
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'success@5']);
  });

  it('with policy all fails at the first failure and terminates the others', () => {
    const h = makeHarness(makeTree({ type: 'parallel', args: { policy: 'all' }, children: abc }), {
      scripts: { Gesture: { ticks: 10 }, 'Gesture:b': { ticks: 2, result: 'failure' } },
    });
    expect(h.runToEnd()).toBe('failure');
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'failure@2']);
    expect(h.tasks.tasks.map((t) => t.terminated)).toEqual([true, false, true]);
  });

  it('with policy any succeeds at the first success and terminates the others', () => {
    const h = makeHarness(makeTree({ type: 'parallel', args: { policy: 'any' }, children: abc }), {
      scripts: { Gesture: { ticks: 10 }, 'Gesture:c': { ticks: 4 } },
    });
    expect(h.runToEnd()).toBe('success');
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'success@4']);
    expect(h.tasks.tasks.map((t) => t.terminated)).toEqual([true, true, false]);
  });

  it('with policy any fails only when every child fails', () => {
    const h = makeHarness(makeTree({ type: 'parallel', args: { policy: 'any' }, children: abc }), {
      scripts: { Gesture: { ticks: 2, result: 'failure' }, 'Gesture:b': { ticks: 6, result: 'failure' } },
    });
    expect(h.runToEnd()).toBe('failure');
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'failure@6']);
  });
});

describe('race', () => {
  it('lets the first child to finish win and terminates the losers', () => {
    const h = makeHarness(makeTree({ type: 'race', children: abc }), {
      scripts: { Gesture: { ticks: 9 }, 'Gesture:b': { ticks: 3, result: 'failure' } },
    });
    expect(h.runToEnd()).toBe('failure');
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'failure@3']);
    expect(h.tasks.tasks.map((t) => t.terminated)).toEqual([true, false, true]);
    expect(historyOf(h.log, 'root/0')).toEqual(['running@0', 'halting@3', 'halted@3']);
  });

  it('reports only after the losers have wound down', () => {
    const h = makeHarness(makeTree({ type: 'race', children: abc }), {
      scripts: { Gesture: { ticks: 9, windDown: 2 }, 'Gesture:a': { ticks: 1 } },
    });
    expect(h.runToEnd()).toBe('success');
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'success@3']);
    expect(historyOf(h.log, 'root/2')).toEqual(['running@0', 'halting@1', 'halted@3']);
  });
});

/** The order in which a weighted node started its gestures, for a seed. */
function weightedOrder(type: 'weightedSelector' | 'weightedSequence', seed: number, weights?: number[]): string {
  const kids = ['a', 'b', 'c', 'd', 'e', 'f'].map(gesture);
  const args = weights !== undefined ? { weights } : undefined;
  const h = makeHarness(makeTree({ type, ...(args ? { args } : {}), children: kids }), {
    seed, scripts: { Gesture: { result: type === 'weightedSelector' ? 'failure' : 'success' } },
  });
  h.runToEnd();
  return h.tasks.tasks.map((t) => t.args.name).join('');
}

describe('weighted random nodes', () => {
  it('the sequence draws the same order for the same seed and another for another seed', () => {
    const first = weightedOrder('weightedSequence', 7);
    expect(first.split('').sort().join('')).toBe('abcdef');
    expect(weightedOrder('weightedSequence', 7)).toBe(first);
    const others = [8, 9, 10, 11].map((s) => weightedOrder('weightedSequence', s));
    expect(others.some((o) => o !== first)).toBe(true);
  });

  it('the selector tries children in a seeded order and stops at the first success', () => {
    const order = weightedOrder('weightedSelector', 3);
    expect(order.split('').sort().join('')).toBe('abcdef');
    expect(weightedOrder('weightedSelector', 3)).toBe(order);
    const h = makeHarness(makeTree({ type: 'weightedSelector', children: abc }), { seed: 3 });
    expect(h.runToEnd()).toBe('success');
    expect(h.tasks.tasks).toHaveLength(1);
  });

  it('follows the weights: a heavy child comes first far more often', () => {
    let firstIsHeavy = 0;
    for (let seed = 0; seed < 200; seed++) {
      if (weightedOrder('weightedSequence', seed, [1, 1, 1, 1, 1, 95])[0] === 'f') firstIsHeavy++;
    }
    expect(firstIsHeavy).toBeGreaterThan(170);
  });

  it('never picks a zero-weight child before a weighted one', () => {
    for (let seed = 0; seed < 50; seed++) {
      expect(weightedOrder('weightedSequence', seed, [0, 1, 0, 1, 0, 1]).slice(3).split('').sort().join('')).toBe('ace');
    }
  });
});
