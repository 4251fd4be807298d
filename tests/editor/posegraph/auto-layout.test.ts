import { describe, expect, it } from 'vitest';
import { autoLayoutPositions, autoLayoutTransaction, resolvedPositions } from '../../../src/editor/posegraph/auto-layout.ts';
import { applyGraphChanges } from '../../../src/editor/posegraph/graph-change.ts';
import { defaultGraph, makeGraph, registry } from './fixtures.ts';

describe('autoLayoutPositions', () => {
  it('gives every node a finite position', () => {
    const graph = defaultGraph();
    const positions = autoLayoutPositions(graph);
    expect([...positions.keys()].sort()).toEqual(graph.nodes.map((n) => n.id).sort());
    for (const p of positions.values()) {
      expect(Number.isFinite(p.x)).toBe(true);
      expect(Number.isFinite(p.y)).toBe(true);
    }
  });

  it('lays the graph out left to right: sources left of the output, every edge pointing right', () => {
    const graph = defaultGraph();
    const positions = autoLayoutPositions(graph);
    const x = (id: string): number => positions.get(id)?.x ?? NaN;
    for (const node of graph.nodes) {
      if (node.type !== 'choreographer') continue;
      const type = registry.choreographers.get(node.choreographer);
      if (type?.kind === 'generator') expect(x(node.id)).toBeLessThan(x('output'));
    }
    for (const e of graph.edges) expect(x(e.from), `${e.from} -> ${e.to}`).toBeLessThan(x(e.to));
    expect(Math.max(...[...positions.values()].map((p) => p.x))).toBe(x('output'));
  });

  it('keeps nodes from overlapping', () => {
    const positions = [...autoLayoutPositions(defaultGraph()).values()];
    for (let i = 0; i < positions.length; i++) {
      for (let j = i + 1; j < positions.length; j++) {
        const apart = Math.abs(positions[i].x - positions[j].x) >= 200 || Math.abs(positions[i].y - positions[j].y) >= 76;
        expect(apart).toBe(true);
      }
    }
  });

  it('is deterministic and places nodes of a graph with a cycle or a dangling edge too', () => {
    expect(autoLayoutPositions(defaultGraph())).toEqual(autoLayoutPositions(defaultGraph()));
    const broken = makeGraph(['a:blend', 'b:blend', 'c:gaze'], ['a>b', 'b>a', 'c>ghost', 'c>c']);
    expect([...autoLayoutPositions(broken).keys()]).toEqual(['a', 'b', 'c']);
  });
});

describe('autoLayoutTransaction', () => {
  it('writes the whole layout in one change, keeping solo and mute flags', () => {
    const graph = { ...defaultGraph(), layout: { sit: { x: 9999, y: 9999, mute: true } } } as ReturnType<typeof defaultGraph>;
    const t = autoLayoutTransaction(graph);
    expect(t.label).toBe('Auto-layout');
    expect(t.changes).toHaveLength(1);
    expect(t.changes[0]).toMatchObject({ op: 'set', path: ['layout'] });
    const after = applyGraphChanges(graph, t.changes);
    const auto = autoLayoutPositions(graph);
    expect(after.layout?.sit).toEqual({ ...auto.get('sit'), mute: true });
    expect(Object.keys(after.layout ?? {}).sort()).toEqual(graph.nodes.map((n) => n.id).sort());
    expect(after.nodes).toBe(graph.nodes);
    expect(after.edges).toBe(graph.edges);
    expect(resolvedPositions(after)).toEqual(auto);
  });
});
