/**
 * What the user has selected: a kind and the id of the thing, which is how the outliner, the
 * viewer, the graph editors and the inspector talk about it. Pose graph nodes and edges are
 * scoped by their character type. Edges have no ids in the document; `posegraphEdgeIds`
 * gives each a stable one (`from->to`, then `from->to~1` for a second edge between the same
 * nodes), the same the graph editor uses for React Flow.
 */
import type { SceneDocument } from '../../runtime/scene/index.ts';

/** The top-level things of a scene that can be selected, by their `id`. */
export type SceneSelectionKind = 'character' | 'characterType' | 'smartObject' | 'prop' | 'event' | 'trigger' | 'tree';

/** A selected thing. */
export type Selection =
  | { readonly kind: SceneSelectionKind; readonly id: string }
  | { readonly kind: 'posegraphNode' | 'posegraphEdge'; readonly characterType: string; readonly id: string };

/** The document array that holds each kind. */
const LISTS: Readonly<Record<SceneSelectionKind, keyof SceneDocument>> = {
  character: 'characters', characterType: 'characterTypes', smartObject: 'smartObjects', prop: 'props',
  event: 'events', trigger: 'triggers', tree: 'trees',
};

/** The ids of a pose graph's edges, in edge order (see the file comment). */
export function posegraphEdgeIds(edges: readonly { readonly from: string; readonly to: string }[]): string[] {
  const seen = new Map<string, number>();
  return edges.map((e) => {
    const base = `${e.from}->${e.to}`;
    const n = seen.get(base) ?? 0;
    seen.set(base, n + 1);
    return n === 0 ? base : `${base}~${n}`;
  });
}

/** A list's entries, when the (possibly mid-edit) document has that list. */
function entries(doc: SceneDocument, key: keyof SceneDocument): readonly { readonly id?: unknown }[] {
  const list = (doc as unknown as Record<string, unknown>)[key];
  return Array.isArray(list) ? list : [];
}

/** Whether the selected thing is in the document (a deleted or undone thing is not). */
export function selectionExists(doc: SceneDocument, selection: Selection): boolean {
  if (selection.kind !== 'posegraphNode' && selection.kind !== 'posegraphEdge') {
    return entries(doc, LISTS[selection.kind]).some((e) => e?.id === selection.id);
  }
  const type = entries(doc, 'characterTypes').find((t) => t?.id === selection.characterType) as { posegraph?: { nodes?: unknown; edges?: unknown } } | undefined;
  const graph = type?.posegraph;
  if (selection.kind === 'posegraphNode') {
    return Array.isArray(graph?.nodes) && graph.nodes.some((n: { id?: unknown } | null) => n?.id === selection.id);
  }
  return Array.isArray(graph?.edges) && posegraphEdgeIds(graph.edges).includes(selection.id);
}
