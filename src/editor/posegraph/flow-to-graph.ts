/**
 * Flow -> model for a flow snapshot: the graph a set of drawn nodes and edges shows, built
 * from the graph nodes and edges their data carries, in their document order, with the
 * positions of the nodes that have a layout entry. A flow made by `toFlow` and not edited
 * gives back a graph deep-equal to the one it was drawn from. Edits do not go this way:
 * they are change objects (from-flow-edit.ts), because the graph is the source of truth.
 */
import type { PoseGraphDef } from '../../core/posegraph/index.ts';
import { editorLayout, movedEntry, type EditorLayoutEntry } from './editor-layout.ts';
import type { PoseFlowEdge, PoseFlowNode } from './flow-types.ts';

/**
 * The graph that `nodes` and `edges` show, with every other field (kind, params, epsilon...)
 * and the flags and stale entries of `layout` taken from `base`. Nodes placed automatically
 * get no layout entry; a node with an entry gets its drawn position.
 */
export function graphFromFlow(base: PoseGraphDef, nodes: readonly PoseFlowNode[], edges: readonly PoseFlowEdge[]): PoseGraphDef {
  const byIndex = [...nodes].sort((a, b) => a.data.index - b.data.index);
  const edgeList = [...edges].sort((a, b) => (a.data?.index ?? 0) - (b.data?.index ?? 0));
  const graph: PoseGraphDef = {
    ...base,
    nodes: byIndex.map((n) => n.data.def),
    edges: edgeList.flatMap((e) => (e.data === undefined ? [] : [e.data.def])),
  };
  const old = editorLayout(base);
  const placed = byIndex.filter((n) => n.data.placed === 'layout');
  if (base.layout === undefined && placed.length === 0) return graph;
  const layout: Record<string, EditorLayoutEntry> = { ...old };
  const written = new Set<string>();
  for (const n of placed) {
    const id = n.data.def.id;
    if (written.has(id)) continue; // a repeated id shares the first node's entry
    written.add(id);
    const entry = Object.hasOwn(old, id) ? old[id] : undefined;
    layout[id] = entry !== undefined && entry.x === n.position.x && entry.y === n.position.y ? entry : movedEntry(entry, n.position);
  }
  return { ...graph, layout };
}
