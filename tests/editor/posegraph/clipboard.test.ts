import { describe, expect, it } from 'vitest';
import { validatePoseGraph } from '../../../src/core/posegraph/index.ts';
import { copyNodes, parseClipboard, pasteTransaction, serializeClipboard } from '../../../src/editor/posegraph/clipboard.ts';
import { resolvedPositions } from '../../../src/editor/posegraph/auto-layout.ts';
import { applyGraphChanges } from '../../../src/editor/posegraph/graph-change.ts';
import { defaultGraph, makeGraph, registry } from './fixtures.ts';

describe('copyNodes', () => {
  it('copies the selected nodes with the edges between them only', () => {
    const clip = copyNodes(defaultGraph(), ['sit', 'gesture', 'blend1', 'gaze']);
    expect(clip.nodes.map((n) => n.id)).toEqual(['sit', 'gesture', 'gaze', 'blend1']);
    expect(clip.edges.map((e) => `${e.from}>${e.to}`)).toEqual(['sit>blend1', 'gesture>blend1', 'blend1>gaze']);
    expect(Object.keys(clip.params).sort()).toEqual(['wg', 'ws']);
    expect(Object.keys(clip.positions).sort()).toEqual(['blend1', 'gaze', 'gesture', 'sit']);
  });

  it('leaves the output out', () => {
    expect(copyNodes(defaultGraph(), ['blend4', 'output']).nodes.map((n) => n.id)).toEqual(['blend4']);
  });

  it('survives its own text and refuses text that is not a copy', () => {
    const clip = copyNodes(defaultGraph(), ['sit', 'blend1']);
    expect(parseClipboard(serializeClipboard(clip))).toEqual(clip);
    expect(parseClipboard('not json')).toBeNull();
    expect(parseClipboard(JSON.stringify({ kind: 'posegraph-clipboard', nodes: [{ id: 'x' }], edges: [], positions: {}, params: {} }))).toBeNull();
  });
});

describe('pasteTransaction', () => {
  it('gives pasted nodes new ids and rewires their internal edges to them', () => {
    const graph = defaultGraph();
    const clip = copyNodes(graph, ['sit', 'gesture', 'blend1']);
    const { transaction, ids } = pasteTransaction(graph, clip);
    expect(ids).toEqual(['sit_2', 'gesture_2', 'blend1_2']);
    const after = applyGraphChanges(graph, transaction.changes);
    expect(after.nodes.slice(graph.nodes.length)).toEqual([
      { id: 'sit_2', type: 'choreographer', choreographer: 'sit' },
      { id: 'gesture_2', type: 'choreographer', choreographer: 'gesture' },
      { id: 'blend1_2', type: 'blend' },
    ]);
    expect(after.edges.slice(graph.edges.length)).toEqual([
      { from: 'sit_2', to: 'blend1_2', weight: 'ws*(1-wg)' },
      { from: 'gesture_2', to: 'blend1_2', weight: 'wg' },
    ]);
    expect(after.nodes.slice(0, graph.nodes.length)).toEqual(graph.nodes);
    expect(after.params).toBe(graph.params);
    expect(new Set(after.nodes.map((n) => n.id)).size).toBe(after.nodes.length);
  });

  it('pastes again with fresh ids, offset from the copied positions', () => {
    const graph = defaultGraph();
    const clip = copyNodes(graph, ['sit']);
    const once = applyGraphChanges(graph, pasteTransaction(graph, clip).transaction.changes);
    const { transaction, ids } = pasteTransaction(once, clip);
    expect(ids).toEqual(['sit_3']);
    const twice = applyGraphChanges(once, transaction.changes);
    const at = resolvedPositions(graph).get('sit');
    expect(twice.layout?.sit_2).toEqual({ x: (at?.x ?? 0) + 40, y: (at?.y ?? 0) + 40 });
    // the nodes that were drawn automatically stay where they were drawn
    expect(twice.layout?.blend4).toEqual(resolvedPositions(graph).get('blend4'));
  });

  it('brings the parameters its weights name into another graph', () => {
    const clip = copyNodes(defaultGraph(), ['sit', 'gesture', 'blend1']);
    const other = makeGraph(['loco:locomotion', 'out:output'], ['loco>out']);
    const { transaction, ids } = pasteTransaction(other, clip);
    expect(ids).toEqual(['sit', 'gesture', 'blend1']);
    const after = applyGraphChanges(other, transaction.changes);
    expect(after.params).toEqual({ ws: defaultGraph().params.ws, wg: defaultGraph().params.wg });
    const codes = validatePoseGraph(after, registry).diagnostics.map((d) => d.code);
    expect(codes).not.toContain('posegraph/unknown-param');
  });
});
