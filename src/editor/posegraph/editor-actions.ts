/**
 * The editor's commands that custom nodes and edges call (rename, weight, solo and mute),
 * handed down through React context: node and edge `data` stay plain JSON, never callbacks.
 * One provider per editor instance.
 */
import { createContext, useContext } from 'react';
import type { ParamDef } from '../../core/posegraph/index.ts';

/** What a drawn node or edge may ask the editor to do. */
export interface PoseGraphActions {
  /** The graph's parameters, for checking a weight as it is typed. */
  readonly params: Readonly<Record<string, ParamDef>>;
  /** Commits a weight for edge `index`; returns why not, or null when done (or unchanged). */
  commitWeight(index: number, text: string): string | null;
  /** Renames node `id`; returns why not, or null when done (or unchanged). */
  rename(id: string, to: string): string | null;
  /** Toggles node `id`'s solo or mute flag. */
  toggleFlag(id: string, flag: 'mute' | 'solo'): void;
}

/** The context the editor provides. */
export const PoseGraphActionsContext = createContext<PoseGraphActions | null>(null);

/** The editor's actions; throws (a programmer error) outside a `<PoseGraphEditor>`. */
export function usePoseGraphActions(): PoseGraphActions {
  const actions = useContext(PoseGraphActionsContext);
  if (actions === null) throw new Error('[posegraph-editor] a pose graph node or edge was rendered outside <PoseGraphEditor>');
  return actions;
}
