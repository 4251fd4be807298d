/**
 * Copy and paste of pose graph nodes: a copy holds the selected nodes, the edges between
 * them (edges to nodes left behind are not copied), their positions and the parameters
 * their weights name, as plain JSON with its own zod schema, so that text pasted from the
 * system clipboard is parsed at the boundary. A paste gives every node a new id and adds
 * the parameters the graph lacks. The output is never copied: a graph has one.
 */
import { ParamDefSchema, PoseGraphEdgeSchema, PoseGraphNodeSchema, parseWeightExpr, weightExprParams, type ParamDef, type PoseGraphDef } from '../../core/posegraph/index.ts';
import { z } from '../../core/zod.ts';
import { resolvedPositions } from './auto-layout.ts';
import { movedEntry, type EditorLayoutEntry, type XY } from './editor-layout.ts';
import { applyGraphChanges, type GraphChange, type GraphTransaction } from './graph-change.ts';
import { layoutChanges } from './layout-edits.ts';
import { uniqueNodeId } from './node-edits.ts';

/** The clipboard document. */
export const PoseGraphClipboardSchema = z.strictObject({
  kind: z.literal('posegraph-clipboard'),
  nodes: z.array(PoseGraphNodeSchema).max(1024),
  edges: z.array(PoseGraphEdgeSchema).max(4096),
  /** Top-left positions of the copied nodes, by their ids at copy time. */
  positions: z.record(z.string(), z.strictObject({ x: z.number(), y: z.number() })),
  /** The parameters the copied weights name, as the source graph defined them. */
  params: z.record(z.string(), ParamDefSchema),
});

/** What a copy holds. */
export type PoseGraphClipboard = z.infer<typeof PoseGraphClipboardSchema>;

/** How far a paste lands from the copied nodes (px). */
export const PASTE_OFFSET: XY = { x: 40, y: 40 };

function weightParams(weight: string | number | undefined): string[] {
  const parsed = parseWeightExpr(weight);
  return parsed.ok ? weightExprParams(parsed.expr) : [];
}

/** Copies nodes `ids` (document order, output left out) with the edges among them. */
export function copyNodes(graph: PoseGraphDef, ids: Iterable<string>): PoseGraphClipboard {
  const wanted = new Set(ids);
  const nodes = graph.nodes.filter((n, i) => wanted.has(n.id) && n.type !== 'output' && graph.nodes.findIndex((m) => m.id === n.id) === i);
  const kept = new Set(nodes.map((n) => n.id));
  const edges = graph.edges.filter((e) => kept.has(e.from) && kept.has(e.to));
  const drawn = resolvedPositions(graph);
  const positions: Record<string, XY> = {};
  for (const n of nodes) positions[n.id] = drawn.get(n.id) ?? { x: 0, y: 0 };
  const params: Record<string, ParamDef> = {};
  for (const e of edges) {
    for (const name of weightParams(e.weight)) {
      if (graph.params !== undefined && Object.hasOwn(graph.params, name)) params[name] = graph.params[name];
    }
  }
  return structuredClone({ kind: 'posegraph-clipboard', nodes, edges, positions, params });
}

/** The clipboard's JSON text. */
export function serializeClipboard(clip: PoseGraphClipboard): string {
  return JSON.stringify(clip);
}

/** Parses clipboard text; null for text that is not a pose graph copy. */
export function parseClipboard(text: string): PoseGraphClipboard | null {
  let doc: unknown;
  try {
    doc = JSON.parse(text);
  } catch {
    return null;
  }
  const parsed = PoseGraphClipboardSchema.safeParse(doc);
  return parsed.success ? parsed.data : null;
}

/**
 * Pastes a copy into `graph`: new nodes (ids `<id>_2`, `<id>_3`... where the id is taken),
 * their edges between them, missing parameters, and positions `offset` from the copied
 * ones. Returns the transaction and the new ids in the copy's order.
 */
export function pasteTransaction(graph: PoseGraphDef, clip: PoseGraphClipboard, offset: XY = PASTE_OFFSET): { transaction: GraphTransaction; ids: string[] } {
  const taken = new Set(graph.nodes.map((n) => n.id));
  const rename = new Map<string, string>();
  const changes: GraphChange[] = [];
  const entries = new Map<string, EditorLayoutEntry>();
  clip.nodes.forEach((node, k) => {
    const id = rename.get(node.id) ?? uniqueNodeId(taken, node.id, false, '_');
    taken.add(id);
    rename.set(node.id, id);
    changes.push({ op: 'insert', path: ['nodes', graph.nodes.length + k], value: { ...structuredClone(node), id } });
    const at = clip.positions[node.id] ?? { x: 0, y: 0 };
    entries.set(id, movedEntry(undefined, { x: at.x + offset.x, y: at.y + offset.y }));
  });
  let nEdges = graph.edges.length;
  for (const edge of clip.edges) {
    const from = rename.get(edge.from);
    const to = rename.get(edge.to);
    if (from === undefined || to === undefined) continue;
    changes.push({ op: 'insert', path: ['edges', nEdges++], value: { ...structuredClone(edge), from, to } });
  }
  const params = graph.params ?? {};
  const missing = Object.keys(clip.params).filter((name) => !Object.hasOwn(params, name));
  if (graph.params === undefined && missing.length > 0) {
    changes.push({ op: 'set', path: ['params'], value: Object.fromEntries(missing.map((name) => [name, clip.params[name]])) });
  } else {
    for (const name of missing) changes.push({ op: 'set', path: ['params', name], value: clip.params[name] });
  }
  const ids = [...rename.values()];
  const after = applyGraphChanges(graph, changes);
  const label = ids.length === 1 ? `Paste ${ids[0]}` : `Paste ${ids.length} nodes`;
  return { transaction: { label, changes: [...changes, ...layoutChanges(graph, after, entries)] }, ids };
}
