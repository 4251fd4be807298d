import { describe, expect, it } from 'vitest';
import { validatePoseGraph } from '../../../src/core/posegraph/index.ts';
import { fromFlowEdit } from '../../../src/editor/posegraph/from-flow-edit.ts';
import { edgeFlowIds } from '../../../src/editor/posegraph/flow-ids.ts';
import { toFlow } from '../../../src/editor/posegraph/to-flow.ts';
import { defaultGraph, registry } from './fixtures.ts';

describe('fromFlowEdit', () => {
  it('gives nothing for selection, measuring and a drag in progress', () => {
    const graph = defaultGraph();
    const result = fromFlowEdit(graph, registry, {
      kind: 'nodes',
      changes: [
        { id: 'sit', type: 'select', selected: true },
        { id: 'sit', type: 'dimensions', dimensions: { width: 200, height: 80 } },
        { id: 'sit', type: 'position', position: { x: 1, y: 1 }, dragging: true },
      ],
    });
    expect(result).toEqual({ kind: 'none' });
    expect(fromFlowEdit(graph, registry, { kind: 'edges', changes: [{ id: edgeFlowIds(graph)[0], type: 'select', selected: true }] })).toEqual({ kind: 'none' });
  });

  it('moves the nodes whose drag ended, touching only the layout', () => {
    const graph = defaultGraph();
    const result = fromFlowEdit(graph, registry, {
      kind: 'nodes',
      changes: [
        { id: 'sit', type: 'position', position: { x: 30, y: 40 }, dragging: false },
        { id: 'gaze', type: 'position', position: { x: 50, y: 60 }, dragging: false },
      ],
    });
    if (result.kind !== 'edit') throw new Error(result.kind);
    expect(result.transaction.label).toBe('Move 2 nodes');
    expect(result.transaction.changes.every((c) => c.path[0] === 'layout')).toBe(true);
    expect(result.graph.layout?.sit).toEqual({ x: 30, y: 40 });
    expect(result.graph.layout?.gaze).toEqual({ x: 50, y: 60 });
    expect(result.graph.nodes).toBe(graph.nodes);
  });

  it('turns a connection into a new edge, and refuses one the rules refuse with an editor notice', () => {
    const graph = defaultGraph();
    const made = fromFlowEdit(graph, registry, { kind: 'connect', connection: { source: 'jump', target: 'blend2', sourceHandle: 'out', targetHandle: 'in2' } });
    if (made.kind !== 'edit') throw new Error(made.kind);
    expect(made.graph.edges.at(-1)).toEqual({ from: 'jump', to: 'blend2' });
    const refused = fromFlowEdit(graph, registry, { kind: 'connect', connection: { source: 'jump', target: 'gaze', sourceHandle: 'out', targetHandle: 'in' } });
    if (refused.kind !== 'refused') throw new Error(refused.kind);
    expect(refused.diagnostic.code).toBe('editor/connection-refused');
    expect(refused.diagnostic.message).toContain('takes one input');
  });

  it('deletes nodes and edges React Flow deleted together, in one transaction', () => {
    const graph = defaultGraph();
    const flow = toFlow(graph, registry);
    const intoGaze = flow.edges.filter((e) => e.target === 'gaze' || e.source === 'gaze');
    const jumpEdge = flow.edges.find((e) => e.source === 'jump');
    const result = fromFlowEdit(graph, registry, { kind: 'delete', nodes: [{ id: 'gaze' }], edges: [...intoGaze, ...(jumpEdge ? [jumpEdge] : [])] });
    if (result.kind !== 'edit') throw new Error(result.kind);
    expect(result.graph.nodes.some((n) => n.id === 'gaze')).toBe(false);
    expect(result.graph.edges).toHaveLength(graph.edges.length - 3);
    expect(result.graph.edges.some((e) => e.from === 'jump')).toBe(false);
    const codes = validatePoseGraph(result.graph, registry).diagnostics.map((d) => d.code);
    expect(codes).toEqual(['posegraph/unreachable']); // jump is left dangling
  });

  it('removes an edge React Flow removed, found by its flow id', () => {
    const graph = defaultGraph();
    const ids = edgeFlowIds(graph);
    const result = fromFlowEdit(graph, registry, { kind: 'edges', changes: [{ id: ids[5], type: 'remove' }] });
    if (result.kind !== 'edit') throw new Error(result.kind);
    expect(result.graph.edges).toEqual(graph.edges.filter((_, i) => i !== 5));
  });
});
