import { describe, expect, it } from 'vitest';
import { validatePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import { resolvedPositions } from '../../../src/editor/posegraph/auto-layout.ts';
import { connectTransaction, weightTransaction } from '../../../src/editor/posegraph/edge-edits.ts';
import { applyGraphChanges, type GraphTransaction } from '../../../src/editor/posegraph/graph-change.ts';
import { flagTransaction, moveTransaction } from '../../../src/editor/posegraph/layout-edits.ts';
import { addNodeTransaction, deleteTransaction, nodeParamsTransaction, renameTransaction } from '../../../src/editor/posegraph/node-edits.ts';
import { addParamTransaction, paramDefaultTransaction } from '../../../src/editor/posegraph/param-edits.ts';
import { defaultGraph, registry } from './fixtures.ts';

const apply = (graph: PoseGraphDef, t: GraphTransaction): PoseGraphDef => applyGraphChanges(graph, t.changes);

function laidOut(): PoseGraphDef {
  const graph = defaultGraph();
  const layout: Record<string, { x: number; y: number }> = {};
  for (const [id, at] of resolvedPositions(graph)) layout[id] = { ...at };
  return { ...graph, layout };
}

function ok<T>(result: { ok: true; transaction: T } | { ok: false; reason: string }): T {
  if (!result.ok) throw new Error(`refused: ${result.reason}`);
  return result.transaction;
}

describe('moving nodes', () => {
  it('changes only the layout entries of the moved nodes when every node has one', () => {
    const graph = laidOut();
    const t = moveTransaction(graph, new Map([['sit', { x: 10.4, y: -20.6 }]]));
    expect(t.label).toBe('Move sit');
    expect(t.changes).toEqual([{ op: 'set', path: ['layout', 'sit'], value: { x: 10, y: -21 }, previous: graph.layout?.sit }]);
  });

  it('freezes the drawn positions of a graph without layout, so nothing else jumps', () => {
    const graph = defaultGraph();
    const drawn = resolvedPositions(graph);
    const after = apply(graph, moveTransaction(graph, new Map([['sit', { x: 5, y: 5 }]])));
    expect(after.nodes).toBe(graph.nodes);
    expect(after.edges).toBe(graph.edges);
    expect(after.layout?.sit).toEqual({ x: 5, y: 5 });
    expect(after.layout?.gaze).toEqual(drawn.get('gaze'));
  });

  it('keeps a node\'s solo and mute flags when it moves', () => {
    const graph = apply(laidOut(), flagTransaction(laidOut(), 'sit', 'mute'));
    const after = apply(graph, moveTransaction(graph, new Map([['sit', { x: 1, y: 2 }]])));
    expect(after.layout?.sit).toEqual({ x: 1, y: 2, mute: true });
  });
});

describe('solo and mute', () => {
  it('toggle a flag in the node\'s layout entry and nothing the runtime reads', () => {
    const graph = laidOut();
    const muted = apply(graph, flagTransaction(graph, 'gaze', 'mute'));
    expect(muted.layout?.gaze).toEqual({ ...graph.layout?.gaze, mute: true });
    expect(muted.nodes).toBe(graph.nodes);
    expect(muted.edges).toBe(graph.edges);
    expect(muted.params).toBe(graph.params);
    const t = flagTransaction(muted, 'gaze', 'mute');
    expect(t.label).toBe('Unmute gaze');
    expect(apply(muted, t).layout?.gaze).toEqual(graph.layout?.gaze);
    expect(apply(graph, flagTransaction(graph, 'sit', 'solo')).layout?.sit).toEqual({ ...graph.layout?.sit, solo: true });
  });
});

describe('adding and deleting nodes', () => {
  it('adds a palette node with a fresh id at the drop point', () => {
    const graph = laidOut();
    const { transaction, id } = addNodeTransaction(graph, { type: 'blend' }, { x: 100, y: 200 });
    expect(id).toBe('blend5');
    const after = apply(graph, transaction);
    expect(after.nodes.at(-1)).toEqual({ id: 'blend5', type: 'blend' });
    expect(after.layout?.blend5).toEqual({ x: 100, y: 200 });
    const second = addNodeTransaction(after, { type: 'choreographer', choreographer: 'gaze' });
    expect(second.id).toBe('gaze2');
    expect(apply(after, second.transaction).nodes.at(-1)).toEqual({ id: 'gaze2', type: 'choreographer', choreographer: 'gaze' });
    expect(addNodeTransaction(graph, { type: 'filter', filter: 'smooth' }).id).toBe('smooth');
    expect(addNodeTransaction(graph, { type: 'output' }).id).toBe('output2');
  });

  it('deletes nodes with every edge that touches them and their layout entries', () => {
    const graph = laidOut();
    const t = deleteTransaction(graph, ['gaze']);
    expect(t.label).toBe('Delete gaze');
    const after = apply(graph, t);
    expect(after.nodes.map((n) => n.id)).not.toContain('gaze');
    expect(after.edges.some((e) => e.from === 'gaze' || e.to === 'gaze')).toBe(false);
    expect(after.edges).toHaveLength(graph.edges.length - 2);
    expect(Object.keys(after.layout ?? {})).not.toContain('gaze');
    const removals = t.changes.filter((c) => c.op === 'remove' && c.path[0] === 'edges').map((c) => c.path[1] as number);
    expect(removals).toEqual([...removals].sort((a, b) => b - a));
  });

  it('disconnects an edge by deleting it alone', () => {
    const graph = laidOut();
    const after = apply(graph, deleteTransaction(graph, [], [3]));
    expect(after.edges).toEqual(graph.edges.filter((_, i) => i !== 3));
    expect(after.nodes).toBe(graph.nodes);
  });
});

describe('connecting', () => {
  it('appends the new edge, so a blend takes it as its last input', () => {
    const graph = laidOut();
    const t = ok(connectTransaction(graph, registry, { source: 'jump', target: 'blend1' }));
    const after = apply(graph, t);
    expect(after.edges.at(-1)).toEqual({ from: 'jump', to: 'blend1' });
    expect(t.changes).toHaveLength(1);
  });
});

describe('renaming', () => {
  it('renames the node, its edge ends and its layout entry', () => {
    const graph = laidOut();
    const after = apply(graph, ok(renameTransaction(graph, 'blend1', 'upper')));
    expect(after.nodes[8].id).toBe('upper');
    expect(after.edges.filter((e) => e.from === 'upper' || e.to === 'upper')).toHaveLength(5);
    expect(after.layout?.upper).toEqual(graph.layout?.blend1);
    expect(after.layout?.blend1).toBeUndefined();
    expect(validatePoseGraph(after, registry).diagnostics).toEqual([]);
  });

  it('refuses a taken, empty or unchanged name', () => {
    const graph = defaultGraph();
    expect(renameTransaction(graph, 'blend1', 'sit')).toEqual({ ok: false, reason: 'another node is called "sit"' });
    expect(renameTransaction(graph, 'blend1', '  ').ok).toBe(false);
    expect(renameTransaction(graph, 'blend1', 'blend1').ok).toBe(false);
    expect(renameTransaction(graph, 'nobody', 'x').ok).toBe(false);
  });
});

describe('weight expressions', () => {
  it('sets a weight that parses and names known parameters', () => {
    const graph = defaultGraph();
    const t = ok(weightTransaction(graph, 3, ' 0.5*ws '));
    expect(t.changes).toEqual([{ op: 'set', path: ['edges', 3, 'weight'], value: '0.5*ws', previous: 'ws*(1-wg)' }]);
  });

  it('clears a weight given an empty text by setting the edge without it', () => {
    const graph = defaultGraph();
    const after = apply(graph, ok(weightTransaction(graph, 0, '')));
    expect(after.edges[0]).toEqual({ from: 'locomotion', to: 'blend0' });
  });

  it('refuses a weight that does not parse or names an unknown parameter', () => {
    const graph = defaultGraph();
    const bad = weightTransaction(graph, 0, '(1-wj');
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.reason).toContain('expected ")"');
    const unknown = weightTransaction(graph, 0, 'wq*(1-wj)');
    expect(unknown).toEqual({ ok: false, reason: 'unknown parameter "wq" (known: wj, ws, wg, wz, wr, wp)' });
  });
});

describe('parameters', () => {
  it('changes a default within the parameter\'s range', () => {
    const graph = defaultGraph();
    expect(ok(paramDefaultTransaction(graph, 'ws', 0.25)).changes).toEqual([{ op: 'set', path: ['params', 'ws', 'default'], value: 0.25, previous: 0.001 }]);
    expect(paramDefaultTransaction(graph, 'ws', 1.5).ok).toBe(false);
    expect(paramDefaultTransaction(graph, 'nope', 0.5).ok).toBe(false);
  });

  it('adds a parameter with a valid, new name', () => {
    const graph = defaultGraph();
    const after = apply(graph, ok(addParamTransaction(graph, 'wk', { default: 0.5 })));
    expect(after.params.wk).toEqual({ default: 0.5 });
    expect(addParamTransaction(graph, 'ws').ok).toBe(false);
    expect(addParamTransaction(graph, '1x').ok).toBe(false);
  });

  it('replaces a node\'s params, and refuses for a blend', () => {
    const graph = defaultGraph();
    const after = apply(graph, ok(nodeParamsTransaction(graph, 'gaze', { maxYawDeg: 40 })));
    expect(after.nodes[4]).toEqual({ id: 'gaze', type: 'choreographer', choreographer: 'gaze', params: { maxYawDeg: 40 } });
    const cleared = apply(after, ok(nodeParamsTransaction(after, 'gaze', undefined)));
    expect(cleared.nodes[4]).toEqual(graph.nodes[4]);
    expect(nodeParamsTransaction(graph, 'blend1', {}).ok).toBe(false);
  });
});
