/**
 * Keeping React Flow's view state across a new drawing of the graph. The editor redraws the
 * flow from the graph after every edit (the graph is the source of truth), but what React
 * Flow measured (node sizes), what is selected and where a node being dragged is at the
 * moment belong to the view and are carried over from the previous flow by id.
 */
import type { PoseFlowEdge, PoseFlowNode } from './flow-types.ts';

/** The derived nodes with `measured`, `selected` and an unfinished drag taken from `previous`. */
export function mergeFlowNodes(derived: readonly PoseFlowNode[], previous: readonly PoseFlowNode[]): PoseFlowNode[] {
  const before = new Map(previous.map((n) => [n.id, n]));
  return derived.map((node) => {
    const old = before.get(node.id);
    if (old === undefined) return node;
    const merged: PoseFlowNode = { ...node };
    if (old.measured !== undefined) merged.measured = old.measured;
    if (old.selected === true) merged.selected = true;
    if (old.dragging === true) {
      merged.dragging = true;
      merged.position = old.position;
    }
    return merged;
  });
}

/** The derived edges with `selected` taken from `previous`. */
export function mergeFlowEdges(derived: readonly PoseFlowEdge[], previous: readonly PoseFlowEdge[]): PoseFlowEdge[] {
  const selected = new Set(previous.filter((e) => e.selected === true).map((e) => e.id));
  return derived.map((edge) => (selected.has(edge.id) ? { ...edge, selected: true } : edge));
}

/** What is selected, in graph terms: node ids and edge indices. */
export interface PoseGraphSelection {
  readonly nodes: readonly string[];
  readonly edges: readonly number[];
}

/** The selection a flow shows. */
export function flowSelection(nodes: readonly PoseFlowNode[], edges: readonly PoseFlowEdge[]): PoseGraphSelection {
  return {
    nodes: nodes.filter((n) => n.selected === true).map((n) => n.data.def.id),
    edges: edges.flatMap((e) => (e.selected === true && e.data !== undefined ? [e.data.index] : [])),
  };
}

/** True when two selections hold the same nodes and edges in the same order. */
export function sameSelection(a: PoseGraphSelection, b: PoseGraphSelection): boolean {
  return a.nodes.length === b.nodes.length && a.edges.length === b.edges.length
    && a.nodes.every((id, i) => id === b.nodes[i]) && a.edges.every((e, i) => e === b.edges[i]);
}
