import { describe, expect, it } from 'vitest';
import {
  buildGraphStructure, cycleInComponent, cyclicComponents, reachesNode, topologicalOrder,
} from '../../../src/core/posegraph/graph-structure.ts';
import type { PoseGraphDef } from '../../../src/core/posegraph/schema.ts';
import { figure3Doc } from '../../helpers/posegraph-doubles.ts';

type Shape = Pick<PoseGraphDef, 'nodes' | 'edges'>;

/** A graph of blend nodes named by `ids` with edges "a>b". */
function shape(ids: string[], edges: string[]): Shape {
  return {
    nodes: ids.map((id) => ({ id, type: 'blend' as const })),
    edges: edges.map((e) => {
      const [from, to] = e.split('>');
      return { from, to };
    }),
  };
}

describe('graph structure helpers', () => {
  it('orders the Figure 3 graph so that every node follows its inputs', () => {
    const doc = figure3Doc() as unknown as Shape;
    const s = buildGraphStructure(doc);
    const order = topologicalOrder(s);
    expect(order).not.toBeNull();
    const ids = (order ?? []).map((i) => doc.nodes[i].id);
    expect(ids).toEqual(['locomotion', 'sit', 'gesture', 'blend1', 'gaze', 'blend2', 'reach', 'blend3', 'ragdoll', 'blend4', 'output']);
    const position = new Map(ids.map((id, k) => [id, k]));
    for (const e of doc.edges) expect(position.get(e.from)).toBeLessThan(position.get(e.to) as number);
  });

  it('returns no topological order for a graph with a cycle', () => {
    expect(topologicalOrder(buildGraphStructure(shape(['a', 'b', 'c'], ['a>b', 'b>c', 'c>b'])))).toBeNull();
  });

  it('finds each cyclic component and one simple cycle inside it', () => {
    const s = buildGraphStructure(shape(['a', 'b', 'c', 'd', 'e'], ['a>b', 'b>c', 'c>a', 'b>a', 'd>d', 'd>e']));
    const components = cyclicComponents(s);
    expect(components).toEqual([[0, 1, 2], [3]]);
    expect(cycleInComponent(s, components[0])).toEqual([0, 1, 2]);
    expect(cycleInComponent(s, components[1])).toEqual([3]);
  });

  it('handles a chain of a thousand nodes without deep recursion', () => {
    const ids = Array.from({ length: 1000 }, (_, i) => `n${i}`);
    const edges = ids.slice(1).map((id, i) => `${ids[i]}>${id}`);
    const s = buildGraphStructure(shape(ids, [...edges, 'n999>n0']));
    const components = cyclicComponents(s);
    expect(components).toHaveLength(1);
    expect(components[0]).toHaveLength(1000);
    expect(cycleInComponent(s, components[0])).toHaveLength(1000);
  });

  it('marks exactly the nodes that reach a target', () => {
    const s = buildGraphStructure(shape(['a', 'b', 'c', 'd'], ['a>b', 'c>d']));
    expect([...reachesNode(s, 1)]).toEqual([1, 1, 0, 0]);
    expect([...reachesNode(s, -1)]).toEqual([0, 0, 0, 0]);
  });

  it('indexes only the first node of a duplicated id and counts inputs from unknown sources', () => {
    const s = buildGraphStructure(shape(['a', 'b', 'a'], ['a>b', 'ghost>b']));
    expect(s.indexOf.get('a')).toBe(0);
    expect(s.inputEdges[1]).toEqual([0, 1]);
    expect(s.pred[1]).toEqual([0]);
    expect(s.endpoints).toEqual([[0, 1], [-1, 1]]);
    expect(topologicalOrder(s)).toEqual([0, 1]);
  });
});
