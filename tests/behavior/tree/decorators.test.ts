/**
 * Decorator semantics with the scripted TaskRunner: loop (count, forever, failure),
 * invert, forceSuccess / forceFailure, and timeout (terminates its child, then fails).
 */
import { describe, expect, it } from 'vitest';
import type { TreeNodeDef } from '../../../src/behavior/tree/index.ts';
import { gesture, historyOf, makeHarness, makeTree } from './fixtures.ts';

const wrap = (type: string, child: TreeNodeDef, args?: Record<string, number>): TreeNodeDef =>
  ({ type, ...(args ? { args } : {}), children: [child] });

describe('loop', () => {
  it('runs its child count times, then succeeds', () => {
    const h = makeHarness(makeTree(wrap('loop', gesture('wave'), { count: 4 })), { scripts: { Gesture: { ticks: 2 } } });
    expect(h.runToEnd()).toBe('success');
    expect(h.tasks.tasks.map((t) => t.startedAt)).toEqual([0, 2, 4, 6]);
  });

  it('without a count runs until stopped', () => {
    const h = makeHarness(makeTree(wrap('loop', gesture('wave'))), { scripts: { Gesture: { ticks: 1 } } });
    for (let i = 0; i < 100; i++) expect(h.tick()).toBe('running');
    expect(h.tasks.tasks.length).toBeGreaterThanOrEqual(50);
  });

  it('fails when its child fails', () => {
    const h = makeHarness(makeTree(wrap('loop', gesture('wave'), { count: 5 })), { scripts: { Gesture: { result: 'failure' } } });
    expect(h.runToEnd()).toBe('failure');
    expect(h.tasks.tasks).toHaveLength(1);
  });

  it('counts instant successes one per tick instead of spinning', () => {
    const h = makeHarness(makeTree(wrap('loop', { type: 'wait', args: { duration: 0 } }, { count: 3 })));
    expect(h.runToEnd()).toBe('success');
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'success@2']);
  });
});

describe('invert and force', () => {
  it('invert swaps success and failure', () => {
    expect(makeHarness(makeTree(wrap('invert', gesture('a')))).runToEnd()).toBe('failure');
    expect(makeHarness(makeTree(wrap('invert', gesture('a'))), { scripts: { Gesture: { result: 'failure' } } }).runToEnd())
      .toBe('success');
  });

  it('forceSuccess and forceFailure force the finished status and pass running through', () => {
    const fail = { scripts: { Gesture: { ticks: 3, result: 'failure' as const } } };
    const hs = makeHarness(makeTree(wrap('forceSuccess', gesture('a'))), fail);
    expect(hs.runToEnd()).toBe('success');
    expect(historyOf(hs.log, 'root')).toEqual(['running@0', 'success@3']);
    const hf = makeHarness(makeTree(wrap('forceFailure', gesture('a'))), { scripts: { Gesture: { ticks: 3 } } });
    expect(hf.runToEnd()).toBe('failure');
  });
});

describe('timeout', () => {
  it('lets a child that finishes in time report its status', () => {
    const h = makeHarness(makeTree(wrap('timeout', gesture('a'), { duration: 1 })), { scripts: { Gesture: { ticks: 10 } } });
    expect(h.runToEnd()).toBe('success');
  });

  it('terminates a child that runs too long and fails once it has stopped', () => {
    const h = makeHarness(makeTree(wrap('timeout', gesture('a'), { duration: 0.5 })), {
      scripts: { Gesture: { ticks: 1000, windDown: 2 } },
    });
    expect(h.runToEnd()).toBe('failure');
    expect(h.tasks.tasks[0].terminated).toBe(true);
    // 0.5 s is tick 15; the task winds down for 2 ticks, so the timeout fails at tick 17.
    expect(historyOf(h.log, 'root/0')).toEqual(['running@0', 'halting@15', 'halted@17']);
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'failure@17']);
  });

  it('bounds a tree that would never finish', () => {
    const h = makeHarness(makeTree(wrap('timeout', wrap('loop', gesture('a')), { duration: 2 })));
    expect(h.runToEnd(1000)).toBe('failure');
    expect(h.ticks).toBe(61);
  });
});
