/**
 * Model <-> flow: every library tree and event goes to a canvas and back to an identical
 * document; canvas data is plain JSON; node ids are the runner's instance paths; labels
 * show the type and key arguments; a diagnostic shows on the node and argument it concerns.
 */
import { describe, expect, it } from 'vitest';
import { createNodeRegistry, instantiateTree, validateTreeLibrary, type BehaviorTreeDef } from '../../../src/behavior/tree/index.ts';
import { diagnostic } from '../../../src/core/diagnostics/index.ts';
import { HEADER_ID, type BehaviorFlow, type TreeFlowNode } from '../../../src/editor/behavior/flow-types.ts';
import { eventToFlow, flowToEvent, flowToTree, treeToFlow } from '../../../src/editor/behavior/tree-to-flow.ts';
import { LIBRARY_EVENTS, LIBRARY_TREES, libraryTree, makeTree, registry } from './fixtures.ts';

const treeNodes = (flow: BehaviorFlow): TreeFlowNode[] => flow.nodes.filter((n): n is TreeFlowNode => n.type === 'behaviorNode');

describe('tree -> flow -> tree', () => {
  it('the library has trees and events to round-trip', () => {
    expect(LIBRARY_TREES.length).toBeGreaterThanOrEqual(10);
    expect(LIBRARY_EVENTS.length).toBeGreaterThanOrEqual(6);
  });

  for (const { file, doc } of LIBRARY_TREES) {
    it(`gives back trees/${file} unchanged, through JSON too`, () => {
      const flow = treeToFlow(doc, registry);
      expect(flowToTree(flow)).toStrictEqual(doc);
      const viaJson = JSON.parse(JSON.stringify(flow)) as BehaviorFlow;
      expect(viaJson).toEqual(flow);
      expect(flowToTree(viaJson)).toStrictEqual(doc);
    });
  }

  for (const { file, doc } of LIBRARY_EVENTS) {
    it(`gives back events/${file} and its tree unchanged`, () => {
      const tree = LIBRARY_TREES.find((t) => t.doc.id === doc.tree)?.doc;
      expect(tree).toBeDefined();
      const flow = eventToFlow(doc, tree, registry);
      expect(flowToEvent(flow)).toStrictEqual(doc);
      expect(flowToTree(flow)).toStrictEqual(tree);
      expect(JSON.parse(JSON.stringify(flow))).toEqual(flow);
    });
  }

  it('keeps an absent params, an empty children list and ids as they were', () => {
    const doc = { kind: 'behavior-tree' as const, schemaVersion: 1 as const, id: 'bare', root: { type: 'sequence', id: 's', children: [] } };
    expect(flowToTree(treeToFlow(doc, registry))).toStrictEqual(doc);
    const noKids = makeTree({ type: 'sequence' });
    expect(flowToTree(treeToFlow(noKids, registry))).toStrictEqual(noKids);
  });

  it('names nodes by the instance paths the runner logs, outside subtree callees', () => {
    const v = validateTreeLibrary(LIBRARY_TREES.map((t) => t.doc), { registry: createNodeRegistry() });
    if (!v.ok) throw new Error('library invalid');
    for (const tree of Object.values(v.library) as BehaviorTreeDef[]) {
      const args = Object.fromEntries(Object.entries(tree.params).filter(([, p]) => p.default === undefined).map(([k, p]) => [k, p.type === 'point' ? [0, 0, 0] : p.type === 'number' ? 1 : 'x']));
      const inst = instantiateTree(tree, args, registry, v.library);
      if (!inst.ok) throw new Error(`${tree.id}: ${inst.diagnostics.map((d) => d.message).join('; ')}`);
      const calls = inst.nodes.filter((n) => n.spec.isSubtree === true).map((n) => `${n.path}/`);
      const own = inst.nodes.map((n) => n.path).filter((p) => !calls.some((c) => p.startsWith(c)));
      expect(treeNodes(treeToFlow(tree, registry)).map((n) => n.id).sort(), tree.id).toEqual(own.sort());
    }
  });

  it('has one edge per child, the header above the root, and the child index on each edge', () => {
    const flow = treeToFlow(libraryTree('conversation'), registry);
    expect(flow.edges.find((e) => e.source === HEADER_ID)?.target).toBe('root');
    const fromRoot = flow.edges.filter((e) => e.source === 'root').map((e) => [e.target, e.data?.index]);
    expect(fromRoot).toEqual([['root/0', 0], ['root/1', 1], ['root/2', 2]]);
    expect(flow.edges.length).toBe(treeNodes(flow).length);
  });

  it('labels each node with its type and its key arguments, marking $name references and missing ones', () => {
    const flow = treeToFlow(libraryTree('conversation'), registry);
    const goTo = treeNodes(flow).find((n) => n.id === 'root/0/0') as TreeFlowNode;
    expect(goTo.data.summary).toMatchObject({ title: 'goTo', type: 'goTo', category: 'leaf', capability: 'GoTo' });
    expect(goTo.data.summary.rows).toEqual([
      { port: 'target', type: 'target', text: '$meetA', isParam: true, isMissing: false },
      { port: 'actor', type: 'actor', text: '$a', isParam: true, isMissing: false },
    ]);
    const bare = treeToFlow(makeTree({ type: 'sequence', children: [{ type: 'say', id: 'hi' }, { type: 'goTo', args: { target: [1, 0, 2.5] } }] }), registry);
    const say = treeNodes(bare).find((n) => n.id === 'root/0') as TreeFlowNode;
    expect(say.data.summary.title).toBe('hi');
    expect(say.data.summary.rows).toEqual([{ port: 'text', type: 'string', text: '', isParam: false, isMissing: true }]);
    expect((treeNodes(bare).find((n) => n.id === 'root/1') as TreeFlowNode).data.summary.rows[0].text).toBe('(1, 0, 2.5)');
  });

  it('names a subtree call by its callee', () => {
    const flow = treeToFlow(libraryTree('wander'), registry);
    const call = treeNodes(flow).find((n) => n.data.def.type === 'subtree') as TreeFlowNode;
    expect(call.data.summary.title).toBe('→ wander-step');
  });

  it('says which nodes can take a child and which are first or last among siblings', () => {
    const flow = treeToFlow(makeTree({ type: 'sequence', children: [
      { type: 'loop', children: [{ type: 'wait', args: { duration: 1 } }] }, { type: 'invert', children: [] }, { type: 'wait', args: { duration: 1 } },
    ] }), registry);
    const byId = Object.fromEntries(treeNodes(flow).map((n) => [n.id, n.data]));
    expect([byId.root.acceptsChild, byId['root/0'].acceptsChild, byId['root/1'].acceptsChild, byId['root/2'].acceptsChild]).toEqual([true, false, true, false]);
    expect([byId['root/0'].isFirstChild, byId['root/0'].isLastChild, byId['root/2'].isLastChild]).toEqual([true, false, true]);
  });

  it('shows a diagnostic on the node and argument its path names, and tree-level ones on the header', () => {
    const tree = libraryTree('conversation');
    const flow = treeToFlow(tree, registry, [
      diagnostic('behavior/bad-argument', ['root', 'children', 2, 'args', 'count'], 'count is wrong'),
      diagnostic('behavior/unknown-node', ['root', 'children', 7, 'type'], 'stale path'),
      diagnostic('behavior/schema', ['params', 'turns', 'default'], 'bad default'),
    ]);
    const loop = treeNodes(flow).find((n) => n.id === 'root/2') as TreeFlowNode;
    expect(loop.data.diagnostics).toEqual([{ code: 'behavior/bad-argument', severity: 'error', message: 'count is wrong', port: 'count', field: ['args', 'count'] }]);
    const root = treeNodes(flow).find((n) => n.id === 'root') as TreeFlowNode;
    expect(root.data.diagnostics.map((d) => d.message)).toEqual(['stale path']);
    const header = flow.nodes.find((n) => n.id === HEADER_ID);
    expect(header?.type === 'treeHeader' && header.data.diagnostics.map((d) => d.field)).toEqual([['params', 'turns', 'default']]);
  });
});

describe('the event view', () => {
  it('shows one row per role above the tree: explicit, query, arg, default and unbound', () => {
    const tree = makeTree({ type: 'sequence', children: [] }, {
      a: { type: 'actor' }, b: { type: 'actor' }, c: { type: 'actor' }, d: { type: 'actor', default: 'dan' }, e: { type: 'actor' },
      spot: { type: 'point', default: [0, 0, 0] }, n: { type: 'number' },
    });
    const event = { id: 'ev', tree: 't', args: { c: 'cat', n: 3, extra: true }, bindings: [{ param: 'a', actor: 'ann' }, { params: ['b'], tag: 'friend', near: [0, 0, 0] as [number, number, number] }] };
    const flow = eventToFlow(event, tree, registry);
    const header = flow.nodes.find((n) => n.id === HEADER_ID);
    if (header?.type !== 'eventHeader') throw new Error('no event header');
    expect(header.data.roles.map((r) => [r.param, r.source, r.text])).toEqual([
      ['a', 'binding', 'ann'], ['b', 'query', '1st nearest idle tagged friend near (0, 0, 0)'], ['c', 'arg', 'cat'],
      ['d', 'default', 'dan'], ['e', 'unbound', 'unbound (a trigger may bind it)'],
    ]);
    expect(header.data.args.map((r) => [r.param, r.text, r.isGiven, r.isMissing, r.isUnknown])).toEqual([
      ['spot', '[(0, 0, 0)]', false, false, false], ['n', '3', true, false, false], ['extra', 'true', true, false, true],
    ]);
    const root = flow.nodes.find((n) => n.id === 'root');
    expect(root !== undefined && root.position.y > header.position.y).toBe(true);
  });

  it('shows an event whose tree is missing as its header alone', () => {
    const flow = eventToFlow({ id: 'lost', tree: 'nowhere' }, undefined, registry);
    expect(flow.nodes.map((n) => n.id)).toEqual([HEADER_ID]);
    expect(flowToTree(flow)).toBeNull();
    expect(flowToEvent(flow)).toEqual({ id: 'lost', tree: 'nowhere' });
  });
});
