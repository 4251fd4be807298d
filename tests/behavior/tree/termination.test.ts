/**
 * Termination: requestTermination propagates halts to every running node; the tree stays
 * `terminating` until every running task has ended (a task that needs 3 ticks to wind
 * down keeps it there for 3 ticks), visible in the log; then it is `terminated`.
 */
import { describe, expect, it } from 'vitest';
import { gesture, historyOf, makeHarness, makeTree } from './fixtures.ts';

describe('requestTermination', () => {
  it('takes as many ticks as the slowest task needs to wind down', () => {
    const tree = makeTree({ type: 'parallel', args: { policy: 'all' }, children: [
      { type: 'reachFor', args: { target: [1, 1, 0] } },
      { type: 'sequence', children: [gesture('nod'), { type: 'wait', args: { duration: 10 } }] },
    ] });
    const h = makeHarness(tree, { scripts: { ReachFor: { ticks: 100, windDown: 3 }, Gesture: { ticks: 100 } } });
    for (let i = 0; i < 5; i++) expect(h.tick()).toBe('running');
    h.runner.requestTermination();
    expect(h.runner.status()).toBe('terminating');
    const statuses: string[] = [];
    for (let i = 0; i < 6; i++) statuses.push(h.tick());
    expect(statuses).toEqual(['terminating', 'terminating', 'terminating', 'terminated', 'terminated', 'terminated']);
    expect(h.tasks.tasks.map((t) => [t.capability, t.terminated, t.status()])).toEqual([
      ['ReachFor', true, 'failure'], ['Gesture', true, 'failure'],
    ]);
    expect(historyOf(h.log, 'root/0')).toEqual(['running@0', 'halting@5', 'halted@8']);
    expect(historyOf(h.log, 'root/1/0')).toEqual(['running@0', 'halting@5', 'halted@5']);
    expect(historyOf(h.log, 'root/1')).toEqual(['running@0', 'halting@5', 'halted@5']);
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'halting@5', 'halted@8']);
    // Nothing is ticked or started once halting began.
    expect(h.tasks.tasks).toHaveLength(2);
    expect(h.runner.nodeStatus('root/1/1')).toBe('idle');
  });

  it('sends terminate() to each running task once', () => {
    const h = makeHarness(makeTree(gesture('wave')), { scripts: { Gesture: { ticks: 50, windDown: 4 } } });
    h.tick();
    h.runner.requestTermination();
    expect(h.runToEnd()).toBe('terminated');
    // The double throws on a second terminate(); the halt took the 4 wind-down ticks.
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'halting@1', 'halted@5']);
  });

  it('while a race is already winding its losers down, finishes that wind-down without a second terminate()', () => {
    const tree = makeTree({ type: 'race', children: [gesture('quick'), gesture('slow')] });
    const h = makeHarness(tree, { scripts: { 'Gesture:quick': { ticks: 2 }, 'Gesture:slow': { ticks: 50, windDown: 4 } } });
    h.tick(); h.tick(); h.tick();
    expect(historyOf(h.log, 'root/1')).toEqual(['running@0', 'halting@2']);
    h.runner.requestTermination();
    expect(h.runToEnd()).toBe('terminated');
    expect(historyOf(h.log, 'root/1')).toEqual(['running@0', 'halting@2', 'halted@6']);
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'halting@3', 'halted@6']);
  });

  it('of a tree never ticked is immediate, and a finished tree ignores it', () => {
    const idle = makeHarness(makeTree(gesture('wave')));
    idle.runner.requestTermination();
    expect(idle.runner.status()).toBe('terminated');
    expect(idle.tick()).toBe('terminated');
    expect(idle.tasks.tasks).toHaveLength(0);
    const done = makeHarness(makeTree(gesture('wave')));
    expect(done.runToEnd()).toBe('success');
    done.runner.requestTermination();
    expect(done.runner.status()).toBe('success');
  });

  it('keeps state as plain data that survives a JSON round trip', () => {
    const h = makeHarness(makeTree({ type: 'weightedSequence', children: [gesture('a'), gesture('b'), gesture('c')] }),
      { scripts: { Gesture: { ticks: 3 } } });
    h.tick();
    const snap = h.runner.snapshot();
    expect(JSON.parse(JSON.stringify(snap))).toEqual(snap);
    expect(snap.nodes[0].order.slice().sort()).toEqual([0, 1, 2]);
    expect(snap.status).toBe('running');
  });
});
