/**
 * Leaves: wait counts simulated seconds, conditions come from the registry passed in, say
 * and the action leaves go through the TaskRunner with resolved `$name` arguments, and
 * subtree calls bind their arguments to the callee's parameters.
 */
import { describe, expect, it } from 'vitest';
import { createNodeRegistry, sayDuration, type ConditionRegistry } from '../../../src/behavior/tree/index.ts';
import { historyOf, makeHarness, makeTree } from './fixtures.ts';

describe('wait', () => {
  it('succeeds after its simulated seconds (30 ticks a second)', () => {
    const h = makeHarness(makeTree({ type: 'wait', args: { duration: 1.5 } }));
    expect(h.runToEnd()).toBe('success');
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'success@45']);
    expect(h.log[1].time).toBeCloseTo(1.5, 12);
  });

  it('takes its duration from a parameter', () => {
    const tree = makeTree({ type: 'wait', args: { duration: '$pause' } }, { params: { pause: { type: 'number', default: 9 } } });
    const h = makeHarness(tree, { args: { pause: 0.2 } });
    expect(h.runToEnd()).toBe('success');
    expect(historyOf(h.log, 'root')).toEqual(['running@0', 'success@6']);
  });
});

describe('condition', () => {
  const conditions: ConditionRegistry = {
    isAbove: { description: 'x > limit', test: (a) => (a.x as number) > (a.limit as number) },
  };

  it('tests the named predicate with resolved arguments', () => {
    const tree = makeTree({ type: 'condition', args: { name: 'isAbove', args: { x: '$x', limit: 2 } } },
      { params: { x: { type: 'number' } } });
    expect(makeHarness(tree, { conditions, args: { x: 3 } }).runToEnd()).toBe('success');
    expect(makeHarness(tree, { conditions, args: { x: 1 } }).runToEnd()).toBe('failure');
  });

  it('fails for a condition the registry lacks', () => {
    const tree = makeTree({ type: 'condition', args: { name: 'nope' } });
    expect(makeHarness(tree, { conditions }).runToEnd()).toBe('failure');
  });
});

describe('task leaves', () => {
  it('say goes through the TaskRunner as Say with a duration from the text by default', () => {
    const text = 'Hello there, how are you doing today?';
    const h = makeHarness(makeTree({ type: 'sequence', children: [
      { type: 'say', args: { text } },
      { type: 'say', args: { text: 'Hi', duration: 0.25 } },
    ] }));
    expect(h.runToEnd()).toBe('success');
    expect(h.tasks.started('Say').map((t) => t.args)).toEqual([
      { text, duration: sayDuration(text) }, { text: 'Hi', duration: 0.25 },
    ]);
    expect(sayDuration(text)).toBeCloseTo(0.07 * text.length, 12);
    expect(sayDuration('Hi')).toBe(1);
  });

  it('each action leaf maps to its capability with $name arguments resolved', () => {
    const params = { who: { type: 'actor' }, spot: { type: 'point' }, chair: { type: 'object' }, clip: { type: 'string' } };
    const tree = makeTree({ type: 'sequence', children: [
      { type: 'goTo', args: { target: '$spot' } },
      { type: 'face', args: { target: '$who' } },
      { type: 'gazeAt', args: { target: '$chair' } },
      { type: 'reachFor', args: { target: [1, 2, 3] } },
      { type: 'gesture', args: { name: '$clip', actor: '$who' } },
      { type: 'sitDown', args: { seat: '$spot' } },
      { type: 'standUp' },
      { type: 'jump', args: { target: [0, 0, 4] } },
      { type: 'useAffordance', args: { object: '$chair', affordance: 'sit' } },
    ] }, { params });
    const h = makeHarness(tree, { owner: 'me', args: { who: 'bob', spot: [5, 0, 1], chair: 'chair-1', clip: 'wave' } });
    expect(h.runToEnd()).toBe('success');
    expect(h.tasks.tasks.map((t) => [t.capability, t.args, t.actor])).toEqual([
      ['GoTo', { target: [5, 0, 1] }, 'me'],
      ['Face', { target: 'bob' }, 'me'],
      ['GazeAt', { target: 'chair-1' }, 'me'],
      ['ReachFor', { target: [1, 2, 3] }, 'me'],
      ['Gesture', { name: 'wave' }, 'bob'],
      ['SitDown', { seat: [5, 0, 1] }, 'me'],
      ['StandUp', {}, 'me'],
      ['Jump', { target: [0, 0, 4] }, 'me'],
      ['UseAffordance', { object: 'chair-1', affordance: 'sit' }, 'me'],
    ]);
  });

  it('every action leaf of the registry declares its capability', () => {
    const reg = createNodeRegistry();
    const caps = ['goTo', 'sitDown', 'standUp', 'gazeAt', 'reachFor', 'gesture', 'face', 'jump', 'useAffordance', 'say']
      .map((t) => reg[t].capability);
    expect(caps).toEqual(['GoTo', 'SitDown', 'StandUp', 'GazeAt', 'ReachFor', 'Gesture', 'Face', 'Jump', 'UseAffordance', 'Say']);
  });
});

describe('subtree', () => {
  const greet = makeTree({ type: 'sequence', children: [
    { type: 'face', args: { target: '$other' } },
    { type: 'say', args: { text: '$line', actor: '$speaker' } },
  ] }, { id: 'greet', params: {
    other: { type: 'actor' }, speaker: { type: 'actor', default: 'narrator' }, line: { type: 'string', default: 'Hello' },
  } });

  it('binds the call arguments to the callee parameters, defaults filling the rest', () => {
    const main = makeTree({ type: 'sequence', children: [
      { type: 'subtree', args: { tree: 'greet', args: { other: '$friend', line: 'Hi $friend' } } },
      { type: 'subtree', args: { tree: 'greet', args: { other: 'carol', speaker: '$friend' } } },
    ] }, { id: 'main', params: { friend: { type: 'actor' } } });
    const h = makeHarness(main, { library: { greet }, owner: 'me', args: { friend: 'bob' } });
    expect(h.runToEnd()).toBe('success');
    expect(h.tasks.tasks.map((t) => [t.capability, t.args.target ?? t.args.text, t.actor])).toEqual([
      ['Face', 'bob', 'me'], ['Say', 'Hi $friend', 'narrator'],
      ['Face', 'carol', 'me'], ['Say', 'Hello', 'bob'],
    ]);
    expect(h.runner.paths).toContain('root/1/0/1');
    expect(historyOf(h.log, 'root/0/0')).toEqual(['running@0', 'success@2']);
    expect(historyOf(h.log, 'root/1/0/1')).toEqual(['running@3', 'success@4']);
  });
});
