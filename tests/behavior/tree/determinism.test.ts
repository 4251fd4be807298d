/**
 * Determinism: the same tree, seed and task script give an identical status log; another
 * seed gives another one (the weighted random nodes draw from the seeded stream only).
 */
import { describe, expect, it } from 'vitest';
import type { StatusLogEntry } from '../../../src/behavior/tree/index.ts';
import { gesture, makeHarness, makeTree } from './fixtures.ts';

function runLog(seed: number): StatusLogEntry[] {
  const tree = makeTree({ type: 'loop', args: { count: 6 }, children: [{ type: 'parallel', args: { policy: 'any' }, children: [
    { type: 'weightedSequence', args: { weights: [1, 2, 3, 4] }, children: ['a', 'b', 'c', 'd'].map(gesture) },
    { type: 'weightedSelector', children: [
      { type: 'wait', args: { duration: 0.2 } }, { type: 'wait', args: { duration: 0.4 } }, { type: 'wait', args: { duration: 0.6 } },
    ] },
  ] }] });
  const h = makeHarness(tree, { seed, scripts: {
    'Gesture:a': { ticks: 2 }, 'Gesture:b': { ticks: 5, windDown: 2 }, 'Gesture:c': { ticks: 3, windDown: 1 }, 'Gesture:d': { ticks: 4 },
  } });
  expect(h.runToEnd()).toBe('success');
  return h.log;
}

describe('determinism', () => {
  it('the same seed and script give the same log, entry for entry', () => {
    const a = runLog(42);
    expect(a.length).toBeGreaterThan(20);
    expect(runLog(42)).toEqual(a);
  });

  it('another seed gives another log', () => {
    const a = JSON.stringify(runLog(42));
    const others = [1, 2, 3].map((s) => JSON.stringify(runLog(s)));
    expect(others.some((o) => o !== a)).toBe(true);
  });
});
