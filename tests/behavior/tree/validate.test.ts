/**
 * Validation diagnostics: each behavior code is triggered by a tree and names the node (and
 * the argument) at fault; a valid library passes; nothing throws on bad input.
 */
import { describe, expect, it } from 'vitest';
import {
  createNodeRegistry, paletteEntries, validateBehaviorTree, validateTreeLibrary,
  type TreeLibrary, type TreeNodeDef,
} from '../../../src/behavior/tree/index.ts';
import { makeTree } from './fixtures.ts';

const registry = createNodeRegistry();

function doc(root: TreeNodeDef, params: Record<string, unknown> = {}, id = 't'): unknown {
  return { kind: 'behavior-tree', schemaVersion: 1, id, params, root };
}

function codes(d: unknown, library?: TreeLibrary): [string, (string | number)[]][] {
  const r = validateBehaviorTree(d, { registry, library, conditions: { near: { description: '', test: () => true } } });
  return r.diagnostics.map((x) => [x.code, [...x.path]]);
}

describe('validateBehaviorTree', () => {
  it('accepts a tree that uses every node type correctly', () => {
    const library = { greet: makeTree({ type: 'say', args: { text: '$line' } }, { id: 'greet', params: { line: { type: 'string' } } }) };
    const root: TreeNodeDef = { type: 'sequence', children: [
      { type: 'selector', children: [{ type: 'condition', args: { name: 'near', args: { who: '$who' } } }, { type: 'goTo', args: { target: '$who' } }] },
      { type: 'parallel', args: { policy: 'any' }, children: [{ type: 'wait', args: { duration: 1 } }, { type: 'gazeAt', args: { target: '$spot' } }] },
      { type: 'race', children: [{ type: 'reachFor', args: { target: [0, 1, 0] } }, { type: 'face', args: { target: 'door-1' } }] },
      { type: 'weightedSelector', args: { weights: [1, 2] }, children: [{ type: 'gesture', args: { name: 'wave' } }, { type: 'jump', args: { target: '$spot' } }] },
      { type: 'weightedSequence', children: [{ type: 'sitDown' }, { type: 'standUp' }] },
      { type: 'loop', args: { count: 2 }, children: [{ type: 'invert', children: [{ type: 'forceFailure', children: [{ type: 'say', args: { text: 'hi' } }] }] }] },
      { type: 'timeout', args: { duration: 3 }, children: [{ type: 'forceSuccess', children: [{ type: 'useAffordance', args: { object: '$chair', affordance: 'sit' } }] }] },
      { type: 'subtree', args: { tree: 'greet', args: { line: 'hello' } } },
    ] };
    const r = validateBehaviorTree(doc(root, { who: { type: 'actor' }, spot: { type: 'point' }, chair: { type: 'object' } }), { registry, library });
    expect(r.diagnostics).toEqual([]);
    expect(r.ok).toBe(true);
  });

  it('a condition\'s args may bind parameters of any type (their type is the condition\'s business)', () => {
    const root: TreeNodeDef = { type: 'condition', args: { name: 'near', args: { target: '$who', distance: '$gap' } } };
    expect(codes(doc(root, { who: { type: 'actor' }, gap: { type: 'number' } }))).toEqual([]);
  });

  it('behavior/schema: a document of the wrong shape, at the field', () => {
    expect(codes({ kind: 'behavior-tree', schemaVersion: 2, id: 't', root: { type: 'wait' } }))
      .toEqual([['behavior/schema', ['schemaVersion']]]);
    expect(codes(null)[0][0]).toBe('behavior/schema');
  });

  it('behavior/unknown-node: a type the registry lacks', () => {
    expect(codes(doc({ type: 'sequence', children: [{ type: 'wait', args: { duration: 1 } }, { type: 'dance' }] })))
      .toEqual([['behavior/unknown-node', ['root', 'children', 1, 'type']]]);
  });

  it('behavior/bad-argument: wrong type, missing, unknown, out of bounds, bad enum, weight count', () => {
    const root: TreeNodeDef = { type: 'sequence', children: [
      { type: 'wait', args: { duration: 'long' } },
      { type: 'wait' },
      { type: 'standUp', args: { speed: 2 } },
      { type: 'loop', args: { count: 0 }, children: [{ type: 'standUp' }] },
      { type: 'parallel', args: { policy: 'some' }, children: [] },
      { type: 'weightedSelector', args: { weights: [1] }, children: [{ type: 'standUp' }, { type: 'standUp' }] },
      { type: 'goTo', args: { target: '$label' } },
      { type: 'condition', args: { name: 'far' } },
    ] };
    expect(codes(doc(root, { label: { type: 'string' } }))).toEqual([
      ['behavior/bad-argument', ['root', 'children', 0, 'args', 'duration']],
      ['behavior/bad-argument', ['root', 'children', 1, 'args', 'duration']],
      ['behavior/bad-argument', ['root', 'children', 2, 'args', 'speed']],
      ['behavior/bad-argument', ['root', 'children', 3, 'args', 'count']],
      ['behavior/bad-argument', ['root', 'children', 4, 'args', 'policy']],
      ['behavior/bad-argument', ['root', 'children', 5, 'args', 'weights']],
      ['behavior/bad-argument', ['root', 'children', 6, 'args', 'target']],
      ['behavior/bad-argument', ['root', 'children', 7, 'args', 'name']],
    ]);
  });

  it('behavior/unbound-param: a $name the tree does not declare, also inside condition args', () => {
    const root: TreeNodeDef = { type: 'sequence', children: [
      { type: 'goTo', args: { target: '$nowhere' } },
      { type: 'condition', args: { name: 'near', args: { who: '$ghost' } } },
    ] };
    expect(codes(doc(root))).toEqual([
      ['behavior/unbound-param', ['root', 'children', 0, 'args', 'target']],
      ['behavior/unbound-param', ['root', 'children', 1, 'args', 'args', 'who']],
    ]);
  });

  it('behavior/leaf-children: a leaf with children, a decorator without exactly one', () => {
    const root: TreeNodeDef = { type: 'sequence', children: [
      { type: 'wait', args: { duration: 1 }, children: [{ type: 'standUp' }] },
      { type: 'invert', children: [] },
      { type: 'timeout', args: { duration: 1 }, children: [{ type: 'standUp' }, { type: 'standUp' }] },
    ] };
    expect(codes(doc(root))).toEqual([
      ['behavior/leaf-children', ['root', 'children', 0, 'children']],
      ['behavior/leaf-children', ['root', 'children', 1]],
      ['behavior/leaf-children', ['root', 'children', 2]],
    ]);
  });

  it('behavior/unknown-subtree: a call to a tree the library lacks', () => {
    expect(codes(doc({ type: 'subtree', args: { tree: 'missing' } })))
      .toEqual([['behavior/unknown-subtree', ['root', 'args', 'tree']]]);
  });

  it('behavior/recursive-subtree: a tree that calls itself directly or through another', () => {
    expect(codes(doc({ type: 'subtree', args: { tree: 't' } })))
      .toEqual([['behavior/recursive-subtree', ['root', 'args', 'tree']]]);
    const b = makeTree({ type: 'subtree', args: { tree: 'a' } }, { id: 'b' });
    const a = doc({ type: 'sequence', children: [{ type: 'standUp' }, { type: 'subtree', args: { tree: 'b' } }] }, {}, 'a');
    expect(codes(a, { b })).toEqual([['behavior/recursive-subtree', ['root', 'children', 1, 'args', 'tree']]]);
  });

  it('checks subtree arguments against the callee parameters', () => {
    const callee = makeTree({ type: 'goTo', args: { target: '$where' } }, { id: 'go', params: { where: { type: 'point' } } });
    expect(codes(doc({ type: 'subtree', args: { tree: 'go', args: { where: 'x', extra: 1 } } }), { go: callee })).toEqual([
      ['behavior/bad-argument', ['root', 'args', 'args', 'where']],
      ['behavior/bad-argument', ['root', 'args', 'args', 'extra']],
    ]);
    expect(codes(doc({ type: 'subtree', args: { tree: 'go' } }), { go: callee }))
      .toEqual([['behavior/bad-argument', ['root', 'args', 'args', 'where']]]);
  });
});

describe('validateTreeLibrary', () => {
  it('validates trees that call each other and prefixes paths with the document index', () => {
    const ok = validateTreeLibrary([
      doc({ type: 'subtree', args: { tree: 'b' } }, {}, 'a'), doc({ type: 'standUp' }, {}, 'b'),
    ], { registry });
    expect(ok.ok).toBe(true);
    const bad = validateTreeLibrary([
      doc({ type: 'subtree', args: { tree: 'b' } }, {}, 'a'), doc({ type: 'subtree', args: { tree: 'a' } }, {}, 'b'), { kind: 'x' },
    ], { registry });
    expect(bad.ok).toBe(false);
    const seen = [...new Set(bad.diagnostics.map((d) => `${d.code}@${d.path[0]}`))];
    expect(seen).toEqual(['behavior/schema@2', 'behavior/recursive-subtree@0', 'behavior/recursive-subtree@1']);
  });
});

describe('paletteEntries', () => {
  it('lists every node type with its ports, child count and a description', () => {
    const entries = paletteEntries(registry);
    expect(entries.map((e) => e.type)).toEqual(expect.arrayContaining(['sequence', 'loop', 'wait', 'subtree', 'useAffordance']));
    expect(entries.find((e) => e.type === 'timeout')).toMatchObject({ category: 'decorator', children: 1, ports: { duration: { type: 'number', required: true } } });
    expect(entries.find((e) => e.type === 'parallel')?.children).toBe('n');
    expect(entries.find((e) => e.type === 'wait')?.children).toBe(0);
    expect(entries.every((e) => e.description.length > 0)).toBe(true);
    expect(JSON.parse(JSON.stringify(entries))).toEqual(entries);
  });
});
