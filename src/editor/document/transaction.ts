/**
 * Transactions: the changes of one user action under a label ("Move ann", "Connect gaze to
 * blend2"), applied in order, each to the document the one before it left. `mergeKey` marks
 * transactions that coalesce into one undo step while they follow each other (every step of
 * one slider drag); give each gesture its own key (`param:ws#drag7`) so that two drags stay
 * two steps.
 */
import { applyChange, completeChange, invertChange, type Change } from './change.ts';

/** The changes of one user action. */
export interface Transaction {
  /** What the UI shows for it ("Undo Move ann"). */
  readonly label: string;
  readonly changes: readonly Change[];
  /** Consecutive transactions with the same key become one undo step. */
  readonly mergeKey?: string;
}

/** A transaction as applied: every change completed with what it overwrote or removed. */
export interface AppliedTransaction {
  readonly doc: unknown;
  readonly changes: readonly Change[];
}

/**
 * Applies a transaction's changes in order and returns the new document with the completed
 * changes (for undo). Throws on a change that does not fit the document (see applyChange);
 * since nothing is mutated, the caller's document is then as it was.
 */
export function applyTransaction(doc: unknown, changes: readonly Change[]): AppliedTransaction {
  let out = doc;
  const done: Change[] = [];
  for (let i = 0; i < changes.length; i++) {
    const change = completeChange(out, changes[i]);
    out = applyChange(out, change);
    done.push(change);
  }
  return { doc: out, changes: done };
}

/** The changes that undo completed changes: each inverted, last first. */
export function invertChanges(changes: readonly Change[]): Change[] {
  const out: Change[] = [];
  for (let i = changes.length - 1; i >= 0; i--) out.push(invertChange(changes[i]));
  return out;
}

/** Applies completed changes without re-reading what they overwrite (undo and redo). */
export function replayChanges(doc: unknown, changes: readonly Change[]): unknown {
  let out = doc;
  for (let i = 0; i < changes.length; i++) out = applyChange(out, changes[i]);
  return out;
}
