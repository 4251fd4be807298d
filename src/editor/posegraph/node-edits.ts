/**
 * Node edits as change objects: add a node from the palette, delete nodes and edges,
 * rename a node (its edges and layout entry follow), replace a node's params. Each returns
 * a transaction (changes and an undo label); an edit that cannot be made returns a reason.
 */
import type { PoseGraphDef, PoseGraphNode } from '../../core/posegraph/index.ts';
import { NODE_HEIGHT, resolvedPositions } from './auto-layout.ts';
import { layoutEntry, movedEntry, type EditorLayoutEntry, type XY } from './editor-layout.ts';
import { applyGraphChanges, type GraphChange, type GraphTransaction } from './graph-change.ts';
import { layoutChanges } from './layout-edits.ts';
import type { PaletteNodeSpec } from './palette.ts';

/** An edit, or why it cannot be made. */
export type EditResult =
  | { readonly ok: true; readonly transaction: GraphTransaction }
  | { readonly ok: false; readonly reason: string };

/** The longest node id the schema accepts. */
export const MAX_NODE_ID_LENGTH = 128;

/**
 * An id not in `taken`: `base` itself, else `base2`, `base3`, ... (with `separator` between);
 * with `numbered`, always a number, from 1 (`blend1`, `blend2`, ...).
 */
export function uniqueNodeId(taken: ReadonlySet<string>, base: string, numbered = false, separator = ''): string {
  const stem = base.slice(0, MAX_NODE_ID_LENGTH - 8) || 'node';
  if (!numbered && !taken.has(stem)) return stem;
  for (let k = numbered ? 1 : 2; ; k++) {
    const id = `${stem}${separator}${k}`;
    if (!taken.has(id)) return id;
  }
}

/** A new node for a palette entry, with an id not in `taken`. */
export function newNode(spec: PaletteNodeSpec, taken: ReadonlySet<string>): PoseGraphNode {
  switch (spec.type) {
    case 'choreographer':
      return { id: uniqueNodeId(taken, spec.choreographer), type: 'choreographer', choreographer: spec.choreographer };
    case 'blend':
      return { id: uniqueNodeId(taken, 'blend', true), type: 'blend' };
    case 'filter':
      return { id: uniqueNodeId(taken, spec.filter), type: 'filter', filter: spec.filter };
    case 'probe':
      return { id: uniqueNodeId(taken, spec.probe), type: 'probe', probe: spec.probe };
    case 'output':
      return { id: uniqueNodeId(taken, 'output'), type: 'output' };
  }
}

/** Where a node added without a drop point goes: below the drawn nodes, at their left edge. */
function freeSpot(graph: PoseGraphDef): XY {
  const positions = [...resolvedPositions(graph).values()];
  if (positions.length === 0) return { x: 0, y: 0 };
  const x = Math.min(...positions.map((p) => p.x));
  const y = Math.max(...positions.map((p) => p.y));
  return { x, y: y + NODE_HEIGHT + 40 };
}

/** Adds a node from the palette at `at` (top-left; default: below the others). */
export function addNodeTransaction(graph: PoseGraphDef, spec: PaletteNodeSpec, at?: XY): { transaction: GraphTransaction; id: string } {
  const node = newNode(spec, new Set(graph.nodes.map((n) => n.id)));
  const where = at ?? freeSpot(graph);
  const insert: GraphChange = { op: 'insert', path: ['nodes', graph.nodes.length], value: node };
  const after = applyGraphChanges(graph, [insert]);
  const entries = new Map([[node.id, movedEntry(undefined, { x: Math.round(where.x), y: Math.round(where.y) })]]);
  const label = `Add ${node.type === 'choreographer' ? node.choreographer : node.type} ${node.id}`;
  return { transaction: { label, changes: [insert, ...layoutChanges(graph, after, entries)] }, id: node.id };
}

/**
 * Deletes nodes (by id) with every edge that touches them, and edges (by index); the layout
 * entries of deleted nodes go. Removals run from the highest index down.
 */
export function deleteTransaction(graph: PoseGraphDef, nodeIds: Iterable<string>, edgeIndices: Iterable<number> = []): GraphTransaction {
  const ids = new Set(nodeIds);
  const edges = new Set([...edgeIndices].filter((i) => i >= 0 && i < graph.edges.length));
  graph.edges.forEach((e, i) => {
    if (ids.has(e.from) || ids.has(e.to)) edges.add(i);
  });
  const changes: GraphChange[] = [];
  for (const i of [...edges].sort((a, b) => b - a)) changes.push({ op: 'remove', path: ['edges', i], previous: graph.edges[i] });
  for (let i = graph.nodes.length - 1; i >= 0; i--) {
    if (ids.has(graph.nodes[i].id)) changes.push({ op: 'remove', path: ['nodes', i], previous: graph.nodes[i] });
  }
  if (changes.length === 0) return { label: 'Delete nothing', changes };
  const after = applyGraphChanges(graph, changes);
  const nNodes = graph.nodes.filter((n) => ids.has(n.id)).length;
  const label = nNodes === 0
    ? `Delete ${edges.size === 1 ? 'edge' : `${edges.size} edges`}`
    : `Delete ${nNodes === 1 ? [...ids].find((id) => graph.nodes.some((n) => n.id === id)) : `${nNodes} nodes`}`;
  return { label, changes: [...changes, ...layoutChanges(graph, after)] };
}

/**
 * Renames node `from` to `to`: the node, every edge end that names it and its layout entry.
 * Refused for an empty or too long id, an id another node has, or no node `from`.
 */
export function renameTransaction(graph: PoseGraphDef, from: string, to: string): EditResult {
  const id = to.trim();
  const index = graph.nodes.findIndex((n) => n.id === from);
  if (index < 0) return { ok: false, reason: `there is no node ${JSON.stringify(from)}` };
  if (id === from) return { ok: false, reason: 'the name is unchanged' };
  if (id.length === 0) return { ok: false, reason: 'a node needs a name' };
  if (id.length > MAX_NODE_ID_LENGTH) return { ok: false, reason: `a name has at most ${MAX_NODE_ID_LENGTH} characters` };
  if (graph.nodes.some((n) => n.id === id)) return { ok: false, reason: `another node is called ${JSON.stringify(id)}` };
  const changes: GraphChange[] = [{ op: 'set', path: ['nodes', index, 'id'], value: id, previous: from }];
  graph.edges.forEach((e, i) => {
    if (e.from === from) changes.push({ op: 'set', path: ['edges', i, 'from'], value: id, previous: from });
    if (e.to === from) changes.push({ op: 'set', path: ['edges', i, 'to'], value: id, previous: from });
  });
  const after = applyGraphChanges(graph, changes);
  // the renamed node keeps its position (and flags); other entries stay as they are
  const entry = layoutEntry(graph, from) ?? movedEntry(undefined, resolvedPositions(graph).get(from) ?? { x: 0, y: 0 });
  const entries = new Map<string, EditorLayoutEntry>([[id, entry]]);
  return { ok: true, transaction: { label: `Rename ${from} to ${id}`, changes: [...changes, ...layoutChanges(graph, after, entries)] } };
}

/**
 * Replaces the params of choreographer, filter or probe node `id` (undefined: none, so the
 * type's defaults apply). The caller checks them against the type's schema (the inspector
 * does); validation reports what it does not.
 */
export function nodeParamsTransaction(graph: PoseGraphDef, id: string, params: Record<string, unknown> | undefined): EditResult {
  const index = graph.nodes.findIndex((n) => n.id === id);
  if (index < 0) return { ok: false, reason: `there is no node ${JSON.stringify(id)}` };
  const node = graph.nodes[index];
  if (node.type === 'blend' || node.type === 'output') return { ok: false, reason: `a ${node.type} node has no params` };
  const { params: _old, ...rest } = node;
  const value = params === undefined ? rest : { ...rest, params };
  return { ok: true, transaction: { label: `Edit params of ${id}`, changes: [{ op: 'set', path: ['nodes', index], value, previous: node }] } };
}
