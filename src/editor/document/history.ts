/**
 * Undo and redo over the whole document (scene, pose graphs, trees): an immutable history of
 * applied transactions, each kept as its completed changes so undo applies their inverses and
 * redo applies them again. Consecutive transactions with the same `mergeKey` coalesce into
 * one step (a slider drag), sets of one path folding into one change. The history holds at
 * most `cap` steps; the oldest fall off.
 *
 * Every state the history can return to has a revision number (the id of the step that made
 * it), so "is this the state that was saved?" is one comparison, even after undo and redo.
 */
import type { Change, DocPath } from './change.ts';
import { applyTransaction, invertChanges, replayChanges, type Transaction } from './transaction.ts';

/** The default number of undo steps kept. */
export const DEFAULT_HISTORY_CAP = 200;

/** One undo step. */
export interface HistoryEntry {
  /** The revision of the document this step leaves; unique within a history. */
  readonly id: number;
  readonly label: string;
  readonly mergeKey?: string;
  /** Completed changes, in the order they were applied. */
  readonly changes: readonly Change[];
}

/** Undo and redo stacks. Treat as a value: every function returns a new one. */
export interface History {
  /** Steps that can be undone, oldest first. */
  readonly past: readonly HistoryEntry[];
  /** Steps that can be redone, the next redo last. */
  readonly future: readonly HistoryEntry[];
  readonly cap: number;
  readonly nextId: number;
  /** The revision of the state with nothing left to undo. */
  readonly baseRevision: number;
  /** Whether the last step may still absorb a transaction with its merge key. */
  readonly mergeOpen: boolean;
}

/** A document and the history that goes with it. */
export interface HistoryState {
  readonly doc: unknown;
  readonly history: History;
}

/** An empty history; `cap` (default DEFAULT_HISTORY_CAP) is the most undo steps kept. */
export function createHistory(options: { readonly cap?: number } = {}): History {
  const cap = options.cap ?? DEFAULT_HISTORY_CAP;
  if (!Number.isInteger(cap) || cap < 1) throw new RangeError(`[editor] history cap must be a positive integer, not ${cap}`);
  return { past: [], future: [], cap, nextId: 1, baseRevision: 0, mergeOpen: false };
}

/** The revision of the document the history is at. */
export function revision(history: History): number {
  const top = history.past[history.past.length - 1];
  return top === undefined ? history.baseRevision : top.id;
}

const samePath = (a: DocPath, b: DocPath): boolean => a.length === b.length && a.every((k, i) => k === b[i]);

/** `earlier` followed by `later`, with consecutive sets of one path folded into one. */
function mergeChanges(earlier: readonly Change[], later: readonly Change[]): Change[] {
  const out = earlier.slice();
  for (const c of later) {
    const last = out[out.length - 1];
    if (last !== undefined && last.op === 'set' && c.op === 'set' && samePath(last.path, c.path)) {
      out[out.length - 1] = { op: 'set', path: c.path, value: c.value, previous: last.previous };
    } else {
      out.push(c);
    }
  }
  return out;
}

/** Adds an applied transaction as a step (or into the last one, when it merges). */
function record(history: History, tx: Transaction, changes: readonly Change[]): History {
  const top = history.past[history.past.length - 1];
  const merges = history.mergeOpen && top !== undefined && tx.mergeKey !== undefined && top.mergeKey === tx.mergeKey;
  const entry: HistoryEntry = {
    id: history.nextId,
    label: merges ? top.label : tx.label,
    ...(tx.mergeKey !== undefined ? { mergeKey: tx.mergeKey } : {}),
    changes: merges ? mergeChanges(top.changes, changes) : changes,
  };
  const past = merges ? [...history.past.slice(0, -1), entry] : [...history.past, entry];
  const dropped = past.length > history.cap ? past.splice(0, past.length - history.cap) : [];
  return {
    past, future: [], cap: history.cap, nextId: history.nextId + 1,
    baseRevision: dropped.length > 0 ? dropped[dropped.length - 1].id : history.baseRevision,
    mergeOpen: tx.mergeKey !== undefined,
  };
}

/**
 * Applies a transaction and records it as an undo step. A transaction that changes nothing
 * (no changes, or only writes of what is there) leaves document and history as they are.
 * Throws, changing nothing, when a change does not fit the document.
 */
export function commitTransaction(state: HistoryState, tx: Transaction): HistoryState {
  const applied = applyTransaction(state.doc, tx.changes);
  if (applied.doc === state.doc) return state;
  return { doc: applied.doc, history: record(state.history, tx, applied.changes) };
}

/** Undoes the last step; the state itself when there is nothing to undo. */
export function undo(state: HistoryState): HistoryState {
  const { history } = state;
  const top = history.past[history.past.length - 1];
  if (top === undefined) return state;
  return {
    doc: replayChanges(state.doc, invertChanges(top.changes)),
    history: { ...history, past: history.past.slice(0, -1), future: [...history.future, top], mergeOpen: false },
  };
}

/** Redoes the last undone step; the state itself when there is nothing to redo. */
export function redo(state: HistoryState): HistoryState {
  const { history } = state;
  const next = history.future[history.future.length - 1];
  if (next === undefined) return state;
  return {
    doc: replayChanges(state.doc, next.changes),
    history: { ...history, past: [...history.past, next], future: history.future.slice(0, -1), mergeOpen: false },
  };
}

/** Whether there is a step to undo. */
export const canUndo = (history: History): boolean => history.past.length > 0;
/** Whether there is a step to redo. */
export const canRedo = (history: History): boolean => history.future.length > 0;
/** The label of the step undo would undo, if any. */
export const undoLabel = (history: History): string | undefined => history.past[history.past.length - 1]?.label;
/** The label of the step redo would redo, if any. */
export const redoLabel = (history: History): string | undefined => history.future[history.future.length - 1]?.label;

/** The labels of every step, nearest first: what undo would undo, then what redo would redo. */
export function historyLabels(history: History): { readonly undo: readonly string[]; readonly redo: readonly string[] } {
  return {
    undo: history.past.map((e) => e.label).reverse(),
    redo: history.future.map((e) => e.label).reverse(),
  };
}
