/**
 * What the canvas nodes may ask of the behavior editor (select, move among siblings,
 * delete), handed down through React context so that node data stays JSON only.
 */
import { createContext, useContext } from 'react';

/** The editor's actions for node components. */
export interface BehaviorEditorActions {
  readonly readOnly: boolean;
  select(key: string): void;
  /** Moves the node `delta` places among its siblings (-1: left, 1: right). */
  shift(key: string, delta: number): void;
  remove(key: string): void;
}

/** The context the editor provides around its canvas. */
export const BehaviorEditorContext = createContext<BehaviorEditorActions | null>(null);

/** The editor's actions; a node component outside an editor is a programmer error. */
export function useBehaviorEditorActions(): BehaviorEditorActions {
  const actions = useContext(BehaviorEditorContext);
  if (actions === null) throw new Error('[editor/behavior] a behavior node was rendered outside <BehaviorEditor>');
  return actions;
}
