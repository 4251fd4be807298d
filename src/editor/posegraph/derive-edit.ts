/**
 * "Derive graph": the paper's automatic derivation (derivePoseGraph, ADAPT section 4.5) from
 * the choreographer nodes of the graph, as one transaction that replaces the parameters,
 * nodes and edges and lays the result out. Each choreographer keeps its id, params and
 * joint list; its mask is its joint list, else its type's default joints. Blends, filters
 * and probes of the old graph are not carried over; the user edits the result.
 */
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import { derivePoseGraph, type DeriveEntry, type PoseGraphDef } from '../../core/posegraph/index.ts';
import { maskFromList, type SkeletonDef } from '../../core/skeleton/index.ts';
import { autoLayoutPositions } from './auto-layout.ts';
import { editorLayout, movedEntry, type EditorLayoutEntry } from './editor-layout.ts';
import type { EditResult } from './node-edits.ts';

/** The derivation entries for the graph's choreographer nodes of known types, and the ids skipped. */
export function deriveEntries(graph: PoseGraphDef, registry: PoseNodeRegistry, skeleton: SkeletonDef): { entries: DeriveEntry[]; skipped: string[] } {
  const entries: DeriveEntry[] = [];
  const skipped: string[] = [];
  const seen = new Set<string>();
  for (const node of graph.nodes) {
    if (node.type !== 'choreographer' || seen.has(node.id)) continue;
    seen.add(node.id);
    const type = registry.choreographers.get(node.choreographer);
    if (type === undefined) {
      skipped.push(node.id);
      continue;
    }
    const parsed = type.paramsSchema.safeParse(node.params ?? {});
    const mask = node.joints !== undefined
      ? maskFromList(skeleton, node.joints).mask
      : type.defaultJoints(skeleton, parsed.success ? parsed.data : undefined);
    entries.push({
      id: node.id, choreographer: node.choreographer, kind: type.kind, mask,
      ...(node.params !== undefined ? { params: node.params } : {}),
      ...(node.joints !== undefined ? { joints: node.joints } : {}),
    });
  }
  return { entries, skipped };
}

/**
 * The "derive graph" transaction. Refused when the graph has no choreographer of a known
 * generator type (a chain starts with a generator). Other fields (epsilon, lodThreshold)
 * stay; solo and mute flags of choreographers that remain stay too.
 */
export function deriveTransaction(graph: PoseGraphDef, registry: PoseNodeRegistry, skeleton: SkeletonDef): EditResult {
  const { entries, skipped } = deriveEntries(graph, registry, skeleton);
  if (!entries.some((e) => e.kind === 'generator')) {
    return { ok: false, reason: 'the graph has no choreographer of a known generator type to start the chain with' };
  }
  const derived = derivePoseGraph(entries, skeleton).graph;
  const old = editorLayout(graph);
  const layout: Record<string, EditorLayoutEntry> = {};
  const choreographers = new Set(entries.map((e) => e.id));
  for (const [id, at] of autoLayoutPositions(derived)) {
    layout[id] = movedEntry(choreographers.has(id) && Object.hasOwn(old, id) ? old[id] : undefined, at);
  }
  const label = skipped.length === 0 ? 'Derive graph' : `Derive graph (left out: ${skipped.join(', ')})`;
  return {
    ok: true,
    transaction: {
      label,
      changes: [
        { op: 'set', path: ['params'], value: derived.params, previous: graph.params },
        { op: 'set', path: ['nodes'], value: derived.nodes, previous: graph.nodes },
        { op: 'set', path: ['edges'], value: derived.edges, previous: graph.edges },
        { op: 'set', path: ['layout'], value: layout, previous: graph.layout },
      ],
    },
  };
}
