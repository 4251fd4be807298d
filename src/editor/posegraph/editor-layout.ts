/**
 * The editor-only part of a pose graph: node positions and the solo and mute flags, all in
 * the graph's `layout` field, which the runtime never reads.
 *
 * Today's `PoseGraphSchema` types a layout entry as the strict `{ x, y }`; the flags need
 * the entry widened to `{ x, y, mute?: boolean, solo?: boolean }` (the schema change this
 * folder's README proposes). `effectiveGraph` strips the flags, so the graph the runtime
 * runs never carries them either way.
 */
import type { PoseGraphDef } from '../../core/posegraph/index.ts';

/** A node's layout entry: its position (React Flow coordinates, top-left) and flags. */
export interface EditorLayoutEntry {
  readonly x: number;
  readonly y: number;
  /** Muted: the node's contribution is taken out of the graph the runtime runs. */
  readonly mute?: boolean;
  /** Solo: only the soloed nodes' paths to the output count, at full weight. */
  readonly solo?: boolean;
}

/** The layout field with its editor-only flags. */
export type EditorLayout = Readonly<Record<string, EditorLayoutEntry>>;

/** A position in React Flow coordinates. */
export interface XY {
  readonly x: number;
  readonly y: number;
}

/** The layout field of `graph`, flags included (empty when absent). */
export function editorLayout(graph: PoseGraphDef): EditorLayout {
  return (graph.layout ?? {}) as EditorLayout;
}

/** The layout entry of node `id`, if it has one. */
export function layoutEntry(graph: PoseGraphDef, id: string): EditorLayoutEntry | undefined {
  const layout = editorLayout(graph);
  return Object.hasOwn(layout, id) ? layout[id] : undefined;
}

/** True when node `id` is muted. */
export function isMuted(graph: PoseGraphDef, id: string): boolean {
  return layoutEntry(graph, id)?.mute === true;
}

/** True when node `id` is soloed. */
export function isSolo(graph: PoseGraphDef, id: string): boolean {
  return layoutEntry(graph, id)?.solo === true;
}

/** True when any node is muted or soloed. */
export function hasSoloOrMute(graph: PoseGraphDef): boolean {
  const layout = editorLayout(graph);
  for (const id of Object.keys(layout)) {
    if (layout[id].mute === true || layout[id].solo === true) return true;
  }
  return false;
}

/** A layout entry with its position replaced and its flags kept. */
export function movedEntry(entry: EditorLayoutEntry | undefined, to: XY): EditorLayoutEntry {
  return entry === undefined ? { x: to.x, y: to.y } : { ...entry, x: to.x, y: to.y };
}

/** A layout entry with one flag set (true) or taken out (false); the position is kept. */
export function flaggedEntry(entry: EditorLayoutEntry, flag: 'mute' | 'solo', on: boolean): EditorLayoutEntry {
  const { mute, solo, ...position } = entry;
  const flags = { mute, solo, [flag]: on };
  return {
    ...position,
    ...(flags.mute === true ? { mute: true } : {}),
    ...(flags.solo === true ? { solo: true } : {}),
  };
}

/**
 * `graph` with the solo and mute flags taken out of its layout entries (nodes, edges and
 * positions as they are): what today's strict schema accepts, for validating a graph the
 * editor has flagged without the flags being reported as schema errors.
 */
export function withoutEditorFlags(graph: PoseGraphDef): PoseGraphDef {
  if (!hasSoloOrMute(graph)) return graph;
  const layout = editorLayout(graph);
  const plain: Record<string, XY> = {};
  for (const id of Object.keys(layout)) plain[id] = { x: layout[id].x, y: layout[id].y };
  return { ...graph, layout: plain };
}
