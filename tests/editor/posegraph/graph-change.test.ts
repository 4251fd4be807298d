import { describe, expect, it } from 'vitest';
import { applyGraphChanges } from '../../../src/editor/posegraph/graph-change.ts';
import { defaultGraph } from './fixtures.ts';

describe('applyGraphChanges', () => {
  it('sets, inserts and removes without touching the original, sharing what did not change', () => {
    const graph = defaultGraph();
    const before = JSON.stringify(graph);
    const after = applyGraphChanges(graph, [
      { op: 'set', path: ['edges', 0, 'weight'], value: 'wj' },
      { op: 'insert', path: ['nodes', 0], value: { id: 'extra', type: 'blend' } },
      { op: 'remove', path: ['edges', 14] },
      { op: 'set', path: ['layout'], value: { extra: { x: 1, y: 2 } } },
    ]);
    expect(JSON.stringify(graph)).toBe(before);
    expect(after.edges[0].weight).toBe('wj');
    expect(after.nodes[0]).toEqual({ id: 'extra', type: 'blend' });
    expect(after.nodes.slice(1)).toEqual(graph.nodes);
    expect(after.nodes[1]).toBe(graph.nodes[0]);
    expect(after.edges).toHaveLength(graph.edges.length - 1);
    expect(after.edges[1]).toBe(graph.edges[1]);
    expect(after.params).toBe(graph.params);
    expect(after.layout).toEqual({ extra: { x: 1, y: 2 } });
  });

  it('applies changes in order, each against what the earlier ones left', () => {
    const graph = defaultGraph();
    const after = applyGraphChanges(graph, [
      { op: 'remove', path: ['nodes', 12] },
      { op: 'remove', path: ['nodes', 0] },
    ]);
    expect(after.nodes.map((n) => n.id)).toEqual(graph.nodes.slice(1, 12).map((n) => n.id));
  });

  it('throws on a path that does not fit, naming it', () => {
    const graph = defaultGraph();
    expect(() => applyGraphChanges(graph, [{ op: 'set', path: ['nodes', 99, 'id'], value: 'x' }])).toThrow('[posegraph-editor]');
    expect(() => applyGraphChanges(graph, [{ op: 'remove', path: ['params', 'ws'] }])).toThrow('arrays only');
    expect(() => applyGraphChanges(graph, [{ op: 'insert', path: ['edges', 16], value: {} }])).toThrow('out of range');
    expect(() => applyGraphChanges(graph, [{ op: 'set', path: ['layout', 'a'], value: {} }])).toThrow('does not exist');
    expect(() => applyGraphChanges(graph, [{ op: 'set', path: [], value: {} }])).toThrow('empty');
  });
});
