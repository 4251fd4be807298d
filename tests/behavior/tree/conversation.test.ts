/**
 * The paper's Figure 7 conversation as one parameterized tree over two actors, run with the
 * scripted TaskRunner: both walk to the meeting point, face each other, then alternate
 * randomly chosen gestures for the loop's count; the tree succeeds. Interrupting it halts
 * both actors' tasks, the slow one over several ticks.
 */
import { describe, expect, it } from 'vitest';
import { validateBehaviorTree, createNodeRegistry, type TreeNodeDef } from '../../../src/behavior/tree/index.ts';
import { historyOf, makeHarness } from './fixtures.ts';

const randomGesture = (actor: string): TreeNodeDef => ({
  type: 'weightedSelector', args: { weights: [1, 1, 1] },
  children: ['talk', 'shrug', 'nod'].map((name) => ({ type: 'gesture', args: { name, actor } })),
});

const conversation = {
  kind: 'behavior-tree', schemaVersion: 1, id: 'conversation',
  params: {
    a: { type: 'actor' }, b: { type: 'actor' }, meetA: { type: 'point' }, meetB: { type: 'point' },
    turns: { type: 'number', default: 3 },
  },
  root: { type: 'sequence', children: [
    { type: 'parallel', args: { policy: 'all' }, children: [
      { type: 'goTo', args: { target: '$meetA', actor: '$a' } }, { type: 'goTo', args: { target: '$meetB', actor: '$b' } },
    ] },
    { type: 'parallel', args: { policy: 'all' }, children: [
      { type: 'face', args: { target: '$b', actor: '$a' } }, { type: 'face', args: { target: '$a', actor: '$b' } },
    ] },
    { type: 'loop', args: { count: '$turns' }, children: [{ type: 'sequence', children: [randomGesture('$a'), randomGesture('$b')] }] },
  ] },
};

function start(seed = 5) {
  const v = validateBehaviorTree(conversation, { registry: createNodeRegistry() });
  if (!v.ok) throw new Error(v.diagnostics.map((d) => d.message).join('; '));
  return makeHarness(v.tree, {
    seed, args: { a: 'ann', b: 'bob', meetA: [0, 0, 0], meetB: [1, 0, 0] },
    scripts: { GoTo: { ticks: 30 }, Face: { ticks: 5 }, Gesture: { ticks: 20, windDown: 3 } },
  });
}

describe('the Figure 7 conversation', () => {
  it('meets, faces and alternates gestures for the loop count, then succeeds', () => {
    const h = start();
    expect(h.runToEnd()).toBe('success');
    const t = h.tasks.tasks;
    expect(t.slice(0, 4).map((x) => [x.capability, x.actor])).toEqual([['GoTo', 'ann'], ['GoTo', 'bob'], ['Face', 'ann'], ['Face', 'bob']]);
    expect(t.slice(2, 4).map((x) => x.args.target)).toEqual(['bob', 'ann']);
    const gestures = t.filter((x) => x.capability === 'Gesture');
    expect(gestures.map((x) => x.actor)).toEqual(['ann', 'bob', 'ann', 'bob', 'ann', 'bob']);
    expect(gestures.every((x) => ['talk', 'shrug', 'nod'].includes(x.args.name as string))).toBe(true);
    expect(new Set(gestures.map((x) => x.args.name)).size).toBeGreaterThan(1);
    // 30 ticks walking, 5 facing, 6 gestures of 20 ticks each.
    expect(historyOf(h.log, 'root')).toEqual(['running@0', `success@${30 + 5 + 6 * 20}`]);
  });

  it('when interrupted mid-gesture, reports terminated only after the gesture has wound down', () => {
    const h = start();
    for (let i = 0; i < 50; i++) h.tick();
    h.runner.requestTermination();
    expect(h.runToEnd()).toBe('terminated');
    const gesture = h.tasks.started('Gesture')[0];
    expect(gesture.terminated).toBe(true);
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'halting@50', 'halted@53']);
  });
});
