/**
 * Automatic layout of a pose graph with dagre, left to right: sources (generators) on the
 * left, the output on the right, every edge pointing rightwards where the graph has no
 * cycle. Used for nodes the document gives no position and by the "auto-layout" command,
 * which writes the result into `layout` as one change. Deterministic: the same graph gives
 * the same positions.
 */
import { Graph, layout as dagreLayout } from '@dagrejs/dagre';
import type { PoseGraphDef, PoseGraphNode } from '../../core/posegraph/index.ts';
import { editorLayout, movedEntry, type EditorLayoutEntry, type XY } from './editor-layout.ts';
import type { GraphChange, GraphTransaction } from './graph-change.ts';

/** Width of a node as laid out (px); the stylesheet gives nodes this width. */
export const NODE_WIDTH = 200;
/** Height of a node with one row of handles (px). */
export const NODE_HEIGHT = 76;
/** Extra height per blend input row (px). */
export const INPUT_ROW_HEIGHT = 22;

const RANK_SEP = 90;
const NODE_SEP = 36;

/** The size dagre reserves for a node with `nInputs` edges coming in. */
export function nodeSize(node: PoseGraphNode, nInputs: number): { width: number; height: number } {
  // a blend shows one handle row per input plus the free "new input" row
  const rows = node.type === 'blend' ? nInputs + 1 : 1;
  return { width: NODE_WIDTH, height: NODE_HEIGHT + (rows - 1) * INPUT_ROW_HEIGHT };
}

/**
 * A position for every node id of `graph`, ignoring its `layout`: dagre with rankdir LR
 * over the edges whose ends both exist. Positions are top-left corners, rounded to whole
 * pixels. A later node that repeats an id shares the first one's entry.
 */
export function autoLayoutPositions(graph: PoseGraphDef): Map<string, XY> {
  const g = new Graph({ multigraph: true });
  g.setGraph({ rankdir: 'LR', ranksep: RANK_SEP, nodesep: NODE_SEP, marginx: 0, marginy: 0 });
  g.setDefaultEdgeLabel(() => ({}));
  const ids = new Set(graph.nodes.map((n) => n.id));
  const nInputs = new Map<string, number>();
  for (const e of graph.edges) nInputs.set(e.to, (nInputs.get(e.to) ?? 0) + 1);
  const sizes = new Map<string, { width: number; height: number }>();
  for (const node of graph.nodes) {
    if (sizes.has(node.id)) continue;
    const size = nodeSize(node, nInputs.get(node.id) ?? 0);
    sizes.set(node.id, size);
    g.setNode(node.id, { ...size });
  }
  graph.edges.forEach((e, i) => {
    if (ids.has(e.from) && ids.has(e.to) && e.from !== e.to) g.setEdge(e.from, e.to, {}, `e${i}`);
  });
  dagreLayout(g);
  const out = new Map<string, XY>();
  for (const [id, size] of sizes) {
    const label = g.node(id) as { x?: number; y?: number };
    out.set(id, { x: Math.round((label.x ?? 0) - size.width / 2), y: Math.round((label.y ?? 0) - size.height / 2) });
  }
  return out;
}

/** True when every node of `graph` has a layout entry. */
export function isFullyLaidOut(graph: PoseGraphDef): boolean {
  const layout = editorLayout(graph);
  return graph.nodes.every((n) => Object.hasOwn(layout, n.id));
}

/**
 * Where each node is drawn: its layout entry where it has one, else its automatic position
 * (dagre runs only when some node has no entry). Keyed by node id.
 */
export function resolvedPositions(graph: PoseGraphDef): Map<string, XY> {
  const layout = editorLayout(graph);
  const auto = isFullyLaidOut(graph) ? null : autoLayoutPositions(graph);
  const out = new Map<string, XY>();
  for (const node of graph.nodes) {
    if (out.has(node.id)) continue;
    const entry = Object.hasOwn(layout, node.id) ? layout[node.id] : auto?.get(node.id);
    out.set(node.id, { x: entry?.x ?? 0, y: entry?.y ?? 0 });
  }
  return out;
}

/**
 * A complete layout for the current nodes: existing entries (flags kept) with `moves`
 * applied, automatic positions for nodes without an entry; entries of ids that are no
 * longer nodes are dropped.
 */
export function completeLayout(graph: PoseGraphDef, moves: ReadonlyMap<string, XY> = new Map()): Record<string, EditorLayoutEntry> {
  const layout = editorLayout(graph);
  const positions = resolvedPositions(graph);
  const out: Record<string, EditorLayoutEntry> = {};
  for (const [id, at] of positions) {
    const entry = Object.hasOwn(layout, id) ? layout[id] : undefined;
    out[id] = movedEntry(entry, moves.get(id) ?? (entry ?? at));
  }
  return out;
}

/** The change that sets the whole layout field to `layout`. */
export function setLayoutChange(graph: PoseGraphDef, layout: Record<string, EditorLayoutEntry>): GraphChange {
  return { op: 'set', path: ['layout'], value: layout, previous: graph.layout };
}

/** "Auto-layout": every node placed by dagre, left to right; solo and mute flags kept. */
export function autoLayoutTransaction(graph: PoseGraphDef): GraphTransaction {
  const layout = editorLayout(graph);
  const auto = autoLayoutPositions(graph);
  const value: Record<string, EditorLayoutEntry> = {};
  for (const [id, at] of auto) value[id] = movedEntry(Object.hasOwn(layout, id) ? layout[id] : undefined, at);
  return { label: 'Auto-layout', changes: [setLayoutChange(graph, value)] };
}
