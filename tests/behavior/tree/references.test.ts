/**
 * Load-time scene references: unknown actors, objects and clips are refused with a
 * diagnostic naming the node, in literals, in tree arguments and through subtree calls.
 */
import { describe, expect, it } from 'vitest';
import { checkTreeReferences, createNodeRegistry, type SceneRefs } from '../../../src/behavior/tree/index.ts';
import { makeTree } from './fixtures.ts';

const registry = createNodeRegistry();
const scene: SceneRefs = {
  hasActor: (id) => id === 'ann' || id === 'bob',
  hasObject: (id) => id === 'chair-1',
  hasClip: (actor, clip) => clip === 'wave' || (actor === 'bob' && clip === 'bow'),
};

function found(d: ReturnType<typeof checkTreeReferences>): [string, (string | number)[]][] {
  return d.map((x) => [x.code, [...x.path]]);
}

describe('checkTreeReferences', () => {
  it('passes a tree whose references all resolve', () => {
    const tree = makeTree({ type: 'sequence', children: [
      { type: 'goTo', args: { target: 'chair-1' } }, { type: 'face', args: { target: '$other' } },
      { type: 'gesture', args: { name: 'bow', actor: '$other' } }, { type: 'useAffordance', args: { object: 'chair-1', affordance: 'sit' } },
    ] }, { params: { other: { type: 'actor' } } });
    expect(checkTreeReferences(tree, { registry, scene, args: { other: 'bob' }, owner: 'ann' })).toEqual([]);
  });

  it('behavior/unknown-actor, unknown-object and unknown-clip name the node', () => {
    const tree = makeTree({ type: 'sequence', children: [
      { type: 'say', args: { text: 'hi', actor: 'zed' } },
      { type: 'useAffordance', args: { object: 'sofa', affordance: 'sit' } },
      { type: 'gazeAt', args: { target: 'nobody' } },
      { type: 'gesture', args: { name: 'bow' } },
      { type: 'gesture', args: { name: '$clip', actor: 'bob' } },
    ] }, { params: { clip: { type: 'string', default: 'dance' } } });
    const d = checkTreeReferences(tree, { registry, scene, owner: 'ann' });
    expect(found(d)).toEqual([
      ['behavior/unknown-actor', ['root', 'children', 0, 'args', 'actor']],
      ['behavior/unknown-object', ['root', 'children', 1, 'args', 'object']],
      ['behavior/unknown-object', ['root', 'children', 2, 'args', 'target']],
      ['behavior/unknown-clip', ['root', 'children', 3, 'args', 'name']],
      ['behavior/unknown-clip', ['root', 'children', 4, 'args', 'name']],
    ]);
    expect(d[0].message).toContain('say');
    expect(d[4].message).toContain('"dance"');
  });

  it('checks tree arguments and defaults, and what a subtree call binds', () => {
    const callee = makeTree({ type: 'sequence', children: [
      { type: 'goTo', args: { target: '$where' } }, { type: 'sitDown' }, { type: 'gazeAt', args: { target: 'lamp' } },
    ] }, { id: 'sit', params: { who: { type: 'actor' }, where: { type: 'object' } } });
    const tree = makeTree({ type: 'sequence', children: [
      { type: 'subtree', args: { tree: 'sit', args: { who: '$guest', where: 'stool' } } },
    ] }, { id: 'main', params: { guest: { type: 'actor' }, host: { type: 'actor', default: 'max' } } });
    const d = checkTreeReferences(tree, { registry, scene, library: { sit: callee }, args: { guest: 'ghost' } });
    expect(found(d)).toEqual([
      ['behavior/unknown-actor', ['args', 'guest']],
      ['behavior/unknown-actor', ['params', 'host', 'default']],
      ['behavior/unknown-object', ['root', 'children', 0, 'args', 'args', 'where']],
      ['behavior/unknown-object', ['root', 'children', 0]],
    ]);
    expect(d[3].message).toContain('tree "sit"');
  });
});
