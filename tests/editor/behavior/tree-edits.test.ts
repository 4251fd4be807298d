/**
 * Structural edits as change objects: add a child from the palette, delete a subtree, move a
 * child among its siblings, reparent onto another composite (and each refused reparent),
 * edit an argument and a node id. Each accepted edit is applied to the document, which is
 * then checked; the weights of a weighted composite follow its children.
 */
import { describe, expect, it } from 'vitest';
import { applyDocChanges } from '../../../src/editor/behavior/doc-change.ts';
import { flowToTree, treeToFlow } from '../../../src/editor/behavior/tree-to-flow.ts';
import {
  addChild, moveChild, newNode, removeSubtree, reparent, reparentRefusal, setArg, setNodeId, shiftAmongSiblings,
} from '../../../src/editor/behavior/tree-edits.ts';
import { applyEdit, libraryTree, makeTree, registry, sampleTree, validationCodes } from './fixtures.ts';

const ids = (t: ReturnType<typeof sampleTree>, path: number[] = []): string[] => {
  let n = t.root;
  for (const i of path) n = (n.children ?? [])[i];
  return (n.children ?? []).map((c) => c.id ?? c.type);
};

describe('adding from the palette', () => {
  it('appends a new node as the last child, with required enum and number ports filled', () => {
    const t = sampleTree();
    const r = addChild(t, registry, [], 'parallel');
    expect(r.ok && r.label).toBe('Add parallel');
    expect(r.ok && r.select).toEqual([4]);
    const next = applyEdit(t, r);
    expect(next.root.children?.[4]).toEqual({ type: 'parallel', args: { policy: 'all' } });
    expect(applyEdit(next, addChild(next, registry, [], 'wait', 0)).root.children?.[0]).toEqual({ type: 'wait', args: { duration: 1 } });
    expect(t.root.children).toHaveLength(4);
  });

  it('fills an empty decorator and creates the children list of a node that has none', () => {
    const t = sampleTree();
    const next = applyEdit(t, addChild(t, registry, [2], 'wait'));
    expect(next.root.children?.[2].children).toEqual([{ type: 'wait', args: { duration: 1 } }]);
    const bare = makeTree({ type: 'selector' });
    expect(applyEdit(bare, addChild(bare, registry, [], 'say')).root).toEqual({ type: 'selector', children: [{ type: 'say' }] });
    expect(validationCodes(next)).toEqual([]);
  });

  it('gives a new child of a weighted composite the weight 1', () => {
    const t = sampleTree();
    const next = applyEdit(t, addChild(t, registry, [3], 'wait', 1));
    expect(next.root.children?.[3].args?.weights).toEqual([1, 1, 2, 3]);
    // only the fixture's empty invert remains to complain about
    expect(validationCodes(next)).toEqual(['behavior/leaf-children']);
  });

  it('refuses a leaf or a full decorator as the parent, and an unknown type', () => {
    const t = sampleTree();
    const leaf = addChild(t, registry, [0, 0], 'wait');
    expect(leaf.ok).toBe(false);
    expect(!leaf.ok && leaf.diagnostic?.code).toBe('editor/connection-refused');
    expect(!leaf.ok && leaf.reason).toMatch(/leaf/);
    const full = addChild(t, registry, [1], 'wait');
    expect(!full.ok && full.reason).toMatch(/already has its one child/);
    expect(addChild(t, registry, [], 'teleport').ok).toBe(false);
  });

  it('starts a bounded number port inside its bounds', () => {
    expect(newNode(registry.timeout)).toEqual({ type: 'timeout', args: { duration: 1 } });
    expect(newNode(registry.sequence)).toEqual({ type: 'sequence' });
  });
});

describe('deleting', () => {
  it('removes a subtree, keeping the removed node as the change\'s previous value', () => {
    const t = sampleTree();
    const r = removeSubtree(t, [0]);
    expect(r.ok && r.changes).toEqual([{ op: 'remove', path: ['root', 'children', 0], previous: t.root.children?.[0] }]);
    expect(ids(applyEdit(t, r))).toEqual(['loop', 'inv', 'ws']);
  });

  it('takes a deleted child\'s weight along', () => {
    const t = sampleTree();
    const next = applyEdit(t, removeSubtree(t, [3, 1]));
    expect(next.root.children?.[3].args?.weights).toEqual([1, 3]);
    expect(ids(next, [3])).toEqual(['ws0', 'ws2']);
  });

  it('refuses to delete the root', () => {
    expect(removeSubtree(sampleTree(), []).ok).toBe(false);
  });
});

describe('moving among siblings', () => {
  it('moves a child to a new index with its weight', () => {
    const t = sampleTree();
    const next = applyEdit(t, moveChild(t, [3], 0, 2));
    expect(ids(next, [3])).toEqual(['ws1', 'ws2', 'ws0']);
    expect(next.root.children?.[3].args?.weights).toEqual([2, 3, 1]);
  });

  it('moves up and down with the buttons, refusing past either end', () => {
    const t = sampleTree();
    const up = shiftAmongSiblings(t, [1], -1);
    expect(up.ok && up.label).toBe('Move loop left');
    expect(ids(applyEdit(t, up))).toEqual(['loop', 'sel', 'inv', 'ws']);
    expect(ids(applyEdit(t, shiftAmongSiblings(t, [1], 1)))).toEqual(['sel', 'inv', 'loop', 'ws']);
    expect(shiftAmongSiblings(t, [0], -1).ok).toBe(false);
    expect(shiftAmongSiblings(t, [3], 1).ok).toBe(false);
    expect(shiftAmongSiblings(t, [], 1).ok).toBe(false);
  });
});

describe('reparenting', () => {
  it('moves a subtree onto another composite, at an index', () => {
    const t = sampleTree();
    const next = applyEdit(t, reparent(t, registry, [1, 0], [0], 1));
    expect(ids(next, [0])).toEqual(['w0', 'inLoop', 'w1']);
    expect(next.root.children?.[1].children).toEqual([]);
  });

  it('moves a node onto a later sibling\'s subtree, whose path shifts when the node leaves', () => {
    const t = sampleTree();
    const r = reparent(t, registry, [0], [3]);
    expect(r.ok && r.select).toEqual([2, 3]);
    const next = applyEdit(t, r);
    expect(ids(next)).toEqual(['loop', 'inv', 'ws']);
    expect(ids(next, [2])).toEqual(['ws0', 'ws1', 'ws2', 'sel']);
    expect(next.root.children?.[2].args?.weights).toEqual([1, 2, 3, 1]);
  });

  it('moves a node up to an ancestor and into an empty decorator', () => {
    const t = sampleTree();
    expect(ids(applyEdit(t, reparent(t, registry, [0, 1], [], 0)))).toEqual(['w1', 'sel', 'loop', 'inv', 'ws']);
    const intoInvert = applyEdit(t, reparent(t, registry, [3, 2], [2]));
    expect(ids(intoInvert, [2])).toEqual(['ws2']);
    expect(intoInvert.root.children?.[3].args?.weights).toEqual([1, 2]);
    expect(validationCodes(intoInvert)).toEqual([]);
  });

  it('treats a drop on the node\'s own parent as a move among siblings', () => {
    const t = sampleTree();
    expect(ids(applyEdit(t, reparent(t, registry, [0], [], 2)))).toEqual(['loop', 'inv', 'sel', 'ws']);
  });

  it('refuses a decorator that already has a child', () => {
    const r = reparent(sampleTree(), registry, [0, 0], [1]);
    expect(r.ok).toBe(false);
    expect(!r.ok && r.reason).toMatch(/decorator \(loop\) and already has its one child/);
    expect(!r.ok && r.diagnostic).toMatchObject({ code: 'editor/connection-refused', severity: 'warning', path: ['root', 'children', 0, 'children', 0] });
  });

  it('refuses a leaf as the new parent', () => {
    const r = reparent(sampleTree(), registry, [0, 0], [0, 1]);
    expect(!r.ok && r.reason).toMatch(/is a leaf \(wait\) and takes no children/);
  });

  it('refuses a move into the node\'s own subtree, or onto itself', () => {
    const t = makeTree({ type: 'sequence', children: [{ type: 'selector', id: 'outer', children: [{ type: 'sequence', id: 'inner', children: [] }] }] });
    expect(reparentRefusal(t, registry, [0], [0, 0])).toMatch(/own subtree/);
    expect(reparentRefusal(t, registry, [0], [0])).toMatch(/own subtree/);
    expect(reparent(t, registry, [0], [0, 0]).ok).toBe(false);
  });

  it('refuses to move the root and a node of an unknown type as a parent', () => {
    const t = makeTree({ type: 'sequence', children: [{ type: 'mystery', children: [] }, { type: 'wait', args: { duration: 1 } }] });
    expect(reparentRefusal(t, registry, [], [0])).toMatch(/root/);
    expect(reparentRefusal(t, registry, [1], [0])).toMatch(/unknown node type/);
  });

  it('round-trips through the canvas after every accepted move', () => {
    let t = libraryTree('conversation');
    const moves: [number[], number[]][] = [[[2, 0, 1], [0]], [[0, 2], [1]], [[1, 0], []]];
    for (const [from, to] of moves) {
      t = applyEdit(t, reparent(t, registry, from, to));
      expect(flowToTree(treeToFlow(t, registry))).toStrictEqual(t);
    }
    expect(t.root.children?.map((c) => c.type)).toEqual(['parallel', 'parallel', 'loop', 'face']);
    expect(t.root.children?.[1].children?.map((c) => c.type)).toEqual(['face', 'weightedSelector']);
  });
});

describe('arguments and ids', () => {
  it('sets, replaces and clears an argument; a node without args gets an args object', () => {
    const t = sampleTree();
    const set = setArg(t, [1], 'count', 5);
    expect(set.ok && set.changes).toEqual([{ op: 'set', path: ['root', 'children', 1, 'args', 'count'], value: 5, previous: 2 }]);
    expect(applyEdit(t, set).root.children?.[1].args).toEqual({ count: 5 });
    expect(applyEdit(t, setArg(t, [0], 'x', '$p')).root.children?.[0].args).toEqual({ x: '$p' });
    const cleared = applyEdit(t, setArg(t, [1], 'count', undefined));
    expect(cleared.root.children?.[1].args).toEqual({});
    expect(setArg(t, [0], 'nothing', undefined).ok).toBe(false);
  });

  it('copies the value it writes, so a later change to the caller\'s object does not leak in', () => {
    const t = makeTree({ type: 'goTo', args: { target: [0, 0, 0] } });
    const target = [1, 2, 3];
    const next = applyEdit(t, setArg(t, [], 'target', target));
    target[0] = 99;
    expect(next.root.args?.target).toEqual([1, 2, 3]);
  });

  it('sets and clears a node id, keeping its args and children', () => {
    const t = sampleTree();
    const named = applyEdit(t, setNodeId(t, [3], 'pick'));
    expect(named.root.children?.[3]).toEqual({ ...t.root.children?.[3], id: 'pick' });
    const { id: _id, ...rest } = t.root.children?.[3] ?? { type: '' };
    expect(applyEdit(t, setNodeId(t, [3], '')).root.children?.[3]).toEqual(rest);
    expect(setNodeId(t, [3], 'ws').ok).toBe(false);
  });

  it('never changes the document it was given', () => {
    const t = sampleTree();
    const copy = JSON.parse(JSON.stringify(t));
    for (const r of [addChild(t, registry, [0], 'wait'), removeSubtree(t, [1]), moveChild(t, [3], 2, 0), reparent(t, registry, [0], [3]), setArg(t, [1], 'count', 9)]) {
      if (r.ok) applyDocChanges(t, r.changes);
    }
    expect(t).toEqual(copy);
  });
});
