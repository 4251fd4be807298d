/**
 * The documents the behavior editor edits, as they sit in the scene: a tree (its `params`
 * may be absent, the schema's default) and an event definition as written (defaults not
 * filled in), so an edit never adds fields the author did not write.
 */
import type { BehaviorTreeDef, TreeNodeDef } from '../../behavior/tree/index.ts';
import type { EventDefInput } from '../../behavior/scheduler/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';

/** A behavior tree document; `params` may be left out (it means none). */
export type TreeDocument = Omit<BehaviorTreeDef, 'params'> & { params?: BehaviorTreeDef['params'] };

/** An event definition as written in the scene. */
export type EventDocument = EventDefInput;

/** A tree document without its root: what the header of a flow carries. */
export type TreeMeta = Omit<TreeDocument, 'root'>;

/** A refused edit: why (for a toast), and for a refused connection a catalogue diagnostic. */
export interface EditRefused {
  readonly ok: false;
  readonly reason: string;
  readonly diagnostic?: Diagnostic;
}

/** The tree's declared parameters (none when `params` is absent). */
export function treeParams(tree: TreeDocument): BehaviorTreeDef['params'] {
  return tree.params ?? {};
}

/** A short name of a node for labels and messages: its id, else its type. */
export function nodeName(node: TreeNodeDef): string {
  return node.id ?? node.type;
}
