/**
 * The monitor's replay of the scheduler's log: `statusAt` gives each node's status at a
 * time (halted shown as idle, a restarted tree from idle), `runningPath` the running nodes
 * connected to the root, `actorsAt` / `eventsAt` each character's state and event. Checked
 * on small logs written by hand and against a real scheduler run: on every tick, the replay
 * equals the state the runners themselves hold.
 */
import { describe, expect, it } from 'vitest';
import type { SchedulerLogEntry } from '../../../src/behavior/scheduler/index.ts';
import { instantiateTree, validateTreeLibrary, type BehaviorTreeDef, type NodeState, type TreeLibrary } from '../../../src/behavior/tree/index.ts';
import {
  actorsAt, calleeStatuses, changeTimes, compareKeys, entriesUpTo, eventsAt, instancesOfTree, logSpan, runningPath, statusAt,
  type NodeStatusMap,
} from '../../../src/editor/behavior/status-log.ts';
import { nextChange, previousChange, spanFraction, TIMELINE_STEP, timelineMarkers } from '../../../src/editor/behavior/timeline-model.ts';
import { cast, tree } from '../../behavior/scheduler/fixtures.ts';
import { LIB } from '../../behavior/scheduler/library.ts';
import { LIBRARY_EVENTS, LIBRARY_TREES, registry } from './fixtures.ts';

const node = (time: number, tree: string, path: string, status: 'running' | 'success' | 'failure' | 'halting' | 'halted'): SchedulerLogEntry => ({ time, tree, path, status });

describe('statusAt on a written log', () => {
  const log: SchedulerLogEntry[] = [
    { kind: 'process', time: 0, actor: 'ann', state: 'idle' },
    node(0, 'ann/t', 'root/0', 'running'), node(0, 'ann/t', 'root', 'running'),
    { kind: 'process', time: 0, actor: 'ann', state: 'running', tree: 'ann/t' },
    node(1, 'ann/t', 'root/0', 'success'), node(1, 'ann/t', 'root/1', 'running'),
    node(2, 'ann/t', 'root/1', 'halting'), node(2, 'ann/t', 'root', 'halting'),
    node(3, 'ann/t', 'root/1', 'halted'), node(3, 'ann/t', 'root', 'halted'),
    node(4, 'ann/t', 'root/1', 'running'), node(4, 'ann/t', 'root', 'running'),
    node(4, 'bob/t', 'root', 'failure'),
  ];

  it('gives each node its latest status, entries at the time itself included', () => {
    expect(statusAt(log, 0)).toEqual({ 'ann/t': { root: 'running', 'root/0': 'running' } });
    expect(statusAt(log, 1.5)['ann/t']).toEqual({ root: 'running', 'root/0': 'success', 'root/1': 'running' });
    expect(statusAt(log, 2)['ann/t']).toEqual({ root: 'halting', 'root/0': 'success', 'root/1': 'halting' });
    expect(statusAt(log, -1)).toEqual({});
  });

  it('shows halted nodes as idle', () => {
    expect(statusAt(log, 3)['ann/t']).toEqual({ root: 'idle', 'root/0': 'success', 'root/1': 'idle' });
  });

  it('starts a restarted tree from idle, keeping what the new run logged in its first tick', () => {
    expect(statusAt(log, 4)).toEqual({ 'ann/t': { root: 'running', 'root/1': 'running' }, 'bob/t': { root: 'failure' } });
  });

  it('finds the entries up to a time, the span and the change times', () => {
    expect(entriesUpTo(log, 1)).toBe(6);
    expect(entriesUpTo(log, 100)).toBe(log.length);
    expect(logSpan(log)).toEqual({ start: 0, end: 4 });
    expect(logSpan([])).toEqual({ start: 0, end: 0 });
    expect(changeTimes(log)).toEqual([0, 1, 2, 3, 4]);
    expect(changeTimes(log, 'bob/t')).toEqual([4]);
  });
});

describe('the running path', () => {
  it('holds the running and halting nodes connected to the root, in document order, branching under a parallel', () => {
    const s: NodeStatusMap = {
      root: 'running', 'root/0': 'success', 'root/1': 'running', 'root/1/0': 'running', 'root/1/1': 'halting',
      'root/1/10': 'running', 'root/0/0': 'running', 'root/2': 'idle', 'root/2/0': 'running',
    };
    expect(runningPath(s)).toEqual(['root', 'root/1', 'root/1/0', 'root/1/1', 'root/1/10']);
    expect(runningPath({ root: 'success', 'root/0': 'running' })).toEqual([]);
  });

  it('orders keys depth first in document order', () => {
    expect(['root/10', 'root/2/1', 'root', 'root/2'].sort(compareKeys)).toEqual(['root', 'root/2', 'root/2/1', 'root/10']);
  });

  it('re-keys the statuses under a subtree call as the callee\'s own', () => {
    expect(calleeStatuses({ root: 'running', 'root/1': 'running', 'root/1/0': 'running', 'root/1/0/2': 'success', 'root/10': 'idle' }, 'root/1'))
      .toEqual({ root: 'running', 'root/2': 'success' });
  });
});

function libraryWithReacher(): TreeLibrary {
  const v = validateTreeLibrary(LIBRARY_TREES.map((t) => t.doc), { registry });
  if (!v.ok) throw new Error('library invalid');
  // a personal tree that ends (and so restarts with a fresh runner), after two gestures
  const twice = tree('twice', { type: 'sequence', children: [{ type: 'gesture', args: { name: 'nod' } }, { type: 'gesture', args: { name: 'shrug' } }] });
  return { ...v.library, reacher: LIB.reacher, twice };
}

/** What a runner's own state shows, by instance path. */
function runnerStatuses(tree: BehaviorTreeDef, library: TreeLibrary, nodes: readonly NodeState[]): NodeStatusMap {
  const args = Object.fromEntries(Object.entries(tree.params).filter(([, p]) => p.default === undefined).map(([k, p]) => [k, p.type === 'point' ? [0, 0, 0] : 'x']));
  const inst = instantiateTree(tree, args, registry, library);
  if (!inst.ok) throw new Error(inst.diagnostics.map((d) => d.message).join('; '));
  const out: { [k: string]: NodeStatusMap[string] } = {};
  inst.nodes.forEach((n, i) => { out[n.path] = nodes[i].status === 'running' && nodes[i].halting ? 'halting' : nodes[i].status; });
  return out;
}

const filled = (paths: NodeStatusMap, replay: NodeStatusMap | undefined): NodeStatusMap =>
  Object.fromEntries(Object.keys(paths).map((k) => [k, replay?.[k] ?? 'idle']));

describe('the monitor against a real scheduler run', () => {
  it('replays, on every tick, the statuses the runners hold; shows each character\'s state and event', () => {
    const library = libraryWithReacher();
    const c = cast(library, { ann: { at: [-1, 0, 0], personal: 'reacher' }, bob: { at: [1, 0, 0], personal: 'wander' }, cat: { at: [6, 0, 0], personal: 'twice' } });
    const conversation = LIBRARY_EVENTS.find((e) => e.doc.id === 'conversation')?.doc;
    if (conversation === undefined) throw new Error('no conversation event');
    let eventId = '';
    let compared = 0, sawHalting = false, sawEvent = false, sawRestart = false;
    for (let tick = 0; tick < 400; tick++) {
      if (tick === 10) eventId = c.scheduler.startEvent(conversation);
      c.run(1);
      const time = c.scheduler.time;
      const replay = statusAt(c.scheduler.log, time);
      const snap = c.scheduler.snapshot();
      for (const p of snap.processes) {
        if (p.runner === null || p.tree === null) continue;
        const want = runnerStatuses(library[p.tree.split('/')[1]], library, p.runner.nodes);
        expect(filled(want, replay[p.tree]), `${p.tree} at tick ${tick}`).toEqual(want);
        compared++;
        if (p.actor === 'ann' && replay[p.tree]?.root === 'halting') {
          sawHalting = true;
          expect(actorsAt(c.scheduler.log, time).find((a) => a.actor === 'ann')?.state).toBe('terminating');
        }
        if (p.actor === 'cat' && p.personalRuns === 2 && !sawRestart) {
          sawRestart = true;
          // the first run's successes are gone: a fresh run starts from idle
          expect(replay[p.tree]).toEqual({ root: 'running', 'root/0': 'running' });
        }
      }
      for (const e of snap.events) {
        if (e.runner === null) continue;
        const want = runnerStatuses(library.conversation, library, e.runner.nodes);
        expect(filled(want, replay[e.id]), `${e.id} at tick ${tick}`).toEqual(want);
        compared++;
        if (!sawEvent) {
          sawEvent = true;
          const actors = actorsAt(c.scheduler.log, time);
          expect(actors.map((a) => [a.actor, a.state, a.event])).toEqual([['ann', 'inEvent', eventId], ['bob', 'inEvent', eventId], ['cat', 'running', null]]);
          expect(eventsAt(c.scheduler.log, time)).toMatchObject([{ id: eventId, status: 'running' }]);
          expect(runningPath(replay[e.id])[0]).toBe('root');
        }
      }
    }
    expect(c.scheduler.event(eventId)?.status).toBe('success');
    expect([sawHalting, sawEvent, sawRestart]).toEqual([true, true, true]);
    expect(compared).toBeGreaterThan(500);
    const eventTree = (def: string): string | undefined => (def === 'conversation' ? 'conversation' : undefined);
    expect(instancesOfTree(c.scheduler.log, 'conversation', eventTree)).toEqual([{ instance: eventId, kind: 'event', eventDef: 'conversation' }]);
    expect(instancesOfTree(c.scheduler.log, 'reacher', eventTree)).toEqual([{ instance: 'ann/reacher', kind: 'personal', actor: 'ann' }]);
    expect(actorsAt(c.scheduler.log, c.scheduler.time).map((a) => [a.actor, a.state, a.event])).toEqual([['ann', 'running', null], ['bob', 'running', null], ['cat', 'running', null]]);
  });
});

describe('the time slider\'s model', () => {
  const times = [0, 0.5, 1, 2];

  it('steps to the previous and next change, staying at the ends', () => {
    expect(previousChange(times, 1)).toBe(0.5);
    expect(previousChange(times, 0.7)).toBe(0.5);
    expect(previousChange(times, 0)).toBe(0);
    expect(nextChange(times, 1)).toBe(2);
    expect(nextChange(times, 5)).toBe(2);
    expect(nextChange([], 1)).toBeNull();
  });

  it('marks event transitions along the span, one tick per step', () => {
    const log: SchedulerLogEntry[] = [
      { kind: 'event', time: 1, event: 'talk#1', status: 'waiting' },
      node(2, 'talk#1', 'root', 'running'),
      { kind: 'event', time: 3, event: 'talk#1', status: 'failure', reason: 'timeout' },
    ];
    const span = logSpan(log);
    expect(timelineMarkers(log, span).map((m) => [m.at, m.status, m.label])).toEqual([
      [0, 'waiting', 'talk#1 waiting at 1.00 s'], [1, 'failure', 'talk#1 failure (timeout) at 3.00 s'],
    ]);
    expect(spanFraction(2, span)).toBeCloseTo(0.5, 12);
    expect(spanFraction(9, { start: 1, end: 1 })).toBe(0);
    expect(TIMELINE_STEP * 30).toBeCloseTo(1, 12);
  });
});
