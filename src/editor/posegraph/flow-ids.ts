/**
 * React Flow ids for a pose graph's nodes and edges. A node's flow id is its graph id (a
 * later node repeating an id, which validation reports, gets a distinct one so React Flow
 * still draws it). An edge has no id in the document; its flow id names its two ends and
 * counts repeats, so it stays the same while other edges come and go.
 */
import type { PoseGraphDef } from '../../core/posegraph/index.ts';

/** The flow id of an edge from `from` to `to`, the `occurrence`-th such edge (from 0). */
export function edgeFlowId(from: string, to: string, occurrence = 0): string {
  const base = `${encodeURIComponent(from)}>${encodeURIComponent(to)}`;
  return occurrence === 0 ? base : `${base}#${occurrence}`;
}

/** Per edge index: its flow id. */
export function edgeFlowIds(graph: Pick<PoseGraphDef, 'edges'>): string[] {
  const seen = new Map<string, number>();
  return graph.edges.map((e) => {
    const base = edgeFlowId(e.from, e.to);
    const k = seen.get(base) ?? 0;
    seen.set(base, k + 1);
    return edgeFlowId(e.from, e.to, k);
  });
}

/** Per node index: its flow id. */
export function nodeFlowIds(graph: Pick<PoseGraphDef, 'nodes'>): string[] {
  const seen = new Set<string>();
  return graph.nodes.map((n, i) => {
    if (!seen.has(n.id)) {
      seen.add(n.id);
      return n.id;
    }
    return `#duplicate-${i}:${n.id}`;
  });
}

/** Flow id -> edge index. */
export function edgeIndexByFlowId(graph: Pick<PoseGraphDef, 'edges'>): Map<string, number> {
  return new Map(edgeFlowIds(graph).map((id, i) => [id, i]));
}

/** Flow id -> node index. */
export function nodeIndexByFlowId(graph: Pick<PoseGraphDef, 'nodes'>): Map<string, number> {
  return new Map(nodeFlowIds(graph).map((id, i) => [id, i]));
}
