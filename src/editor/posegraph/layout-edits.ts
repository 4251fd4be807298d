/**
 * Changes to the `layout` field: moving nodes, the solo and mute flags, and keeping the
 * drawing still across an edit. A graph without a full layout is drawn by the automatic
 * layout, which would rearrange every node after any structural edit; so an edit of such a
 * graph also writes the positions the user was looking at ("freezes" them), and nodes only
 * move when the user moves them or asks for an auto-layout.
 */
import type { PoseGraphDef } from '../../core/posegraph/index.ts';
import { resolvedPositions, setLayoutChange } from './auto-layout.ts';
import { editorLayout, flaggedEntry, layoutEntry, movedEntry, type EditorLayoutEntry, type XY } from './editor-layout.ts';
import type { GraphChange, GraphTransaction } from './graph-change.ts';

function sameEntry(a: EditorLayoutEntry | undefined, b: EditorLayoutEntry): boolean {
  return a !== undefined && a.x === b.x && a.y === b.y && a.mute === b.mute && a.solo === b.solo;
}

/**
 * The layout changes that go with an edit: `after` is the graph once the edit's other
 * changes are applied, `before` the graph as drawn, and `entries` the new or changed entries
 * by node id. Every node of `after` ends up with an entry: `entries`, else its entry in
 * `before`, else where `before` drew it (else where the automatic layout puts it in
 * `after`); entries of ids that are not nodes of `after` go. Per-key `set`s when the keys
 * stay the same, else one `set` of the whole field; none when nothing changes.
 */
export function layoutChanges(before: PoseGraphDef, after: PoseGraphDef, entries: ReadonlyMap<string, EditorLayoutEntry> = new Map()): GraphChange[] {
  const old = editorLayout(after);
  const drawn = resolvedPositions(before);
  let fallback: Map<string, XY> | null = null;
  const target: Record<string, EditorLayoutEntry> = {};
  for (const node of after.nodes) {
    const id = node.id;
    if (Object.hasOwn(target, id)) continue;
    const given = entries.get(id) ?? (Object.hasOwn(old, id) ? old[id] : undefined);
    if (given !== undefined) {
      target[id] = given;
      continue;
    }
    let at = drawn.get(id);
    if (at === undefined) {
      fallback ??= resolvedPositions(after);
      at = fallback.get(id) ?? { x: 0, y: 0 };
    }
    target[id] = { x: at.x, y: at.y };
  }
  const oldKeys = Object.keys(old);
  const newKeys = Object.keys(target);
  const sameKeys = after.layout !== undefined && oldKeys.length === newKeys.length && newKeys.every((k) => Object.hasOwn(old, k));
  if (!sameKeys) return after.layout === undefined && newKeys.length === 0 ? [] : [setLayoutChange(after, target)];
  const changes: GraphChange[] = [];
  for (const id of newKeys) {
    if (!sameEntry(old[id], target[id])) changes.push({ op: 'set', path: ['layout', id], value: target[id], previous: old[id] });
  }
  return changes;
}

/** Moves nodes (by id) to new top-left positions; only `layout` changes. */
export function moveTransaction(graph: PoseGraphDef, moves: ReadonlyMap<string, XY>): GraphTransaction {
  const entries = new Map<string, EditorLayoutEntry>();
  for (const [id, to] of moves) {
    if (graph.nodes.some((n) => n.id === id)) entries.set(id, movedEntry(layoutEntry(graph, id), { x: Math.round(to.x), y: Math.round(to.y) }));
  }
  const label = entries.size === 1 ? `Move ${[...entries.keys()][0]}` : `Move ${entries.size} nodes`;
  return { label, changes: layoutChanges(graph, graph, entries) };
}

/**
 * Turns a node's solo or mute flag on or off (`on` omitted: toggles it). The flags live in
 * the node's layout entry (see editor-layout.ts); nothing the runtime reads changes.
 */
export function flagTransaction(graph: PoseGraphDef, id: string, flag: 'mute' | 'solo', on?: boolean): GraphTransaction {
  const current = layoutEntry(graph, id);
  const value = on ?? current?.[flag] !== true;
  const at = current ?? resolvedPositions(graph).get(id) ?? { x: 0, y: 0 };
  const entry = flaggedEntry({ x: at.x, y: at.y, ...(current ?? {}) }, flag, value);
  const verb = flag === 'mute' ? (value ? 'Mute' : 'Unmute') : (value ? 'Solo' : 'Unsolo');
  return { label: `${verb} ${id}`, changes: layoutChanges(graph, graph, new Map([[id, entry]])) };
}
