/**
 * The demo's own undo history: snapshots of the graph with their labels. The app keeps one
 * history for the whole scene document (src/editor/document); the demo, which shows the
 * pose graph editor alone, needs only this much.
 */
import type { PoseGraphDef } from '../../core/posegraph/index.ts';
import { applyGraphChanges, type GraphChange } from './graph-change.ts';

/** A graph with the steps before and after it. */
export interface DemoHistory {
  readonly graph: PoseGraphDef;
  readonly past: readonly { readonly graph: PoseGraphDef; readonly label: string }[];
  readonly future: readonly { readonly graph: PoseGraphDef; readonly label: string }[];
}

/** A history at `graph`, with nothing to undo or redo. */
export function createDemoHistory(graph: PoseGraphDef): DemoHistory {
  return { graph, past: [], future: [] };
}

/** The history after an edit: the edit is undoable, nothing is redoable. */
export function recordEdit(history: DemoHistory, changes: readonly GraphChange[], label: string): DemoHistory {
  return { graph: applyGraphChanges(history.graph, changes), past: [...history.past, { graph: history.graph, label }], future: [] };
}

/** One step back (unchanged when there is none). */
export function undoEdit(history: DemoHistory): DemoHistory {
  const last = history.past.at(-1);
  if (last === undefined) return history;
  return { graph: last.graph, past: history.past.slice(0, -1), future: [{ graph: history.graph, label: last.label }, ...history.future] };
}

/** One step forward (unchanged when there is none). */
export function redoEdit(history: DemoHistory): DemoHistory {
  const next = history.future[0];
  if (next === undefined) return history;
  return { graph: next.graph, past: [...history.past, { graph: history.graph, label: next.label }], future: history.future.slice(1) };
}
