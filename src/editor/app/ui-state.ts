/**
 * The app's view state, apart from the document: which tab of the editor area is open,
 * which character type the pose graph tab shows, which tree or event the behavior tab shows,
 * and the monitor's time when the user replays the status log (null: it follows the running
 * scene). The selection itself lives in the document store (src/editor/document).
 */
import { createStore, type StoreApi } from 'zustand/vanilla';

/** The tabs of the editor area. */
export type EditorTab = 'posegraph' | 'behavior';

/** A tree or an event of the document, by id. */
export interface BehaviorRef {
  readonly kind: 'tree' | 'event';
  readonly id: string;
}

export interface UiState {
  readonly tab: EditorTab;
  /** The character type whose pose graph the tab shows (null: the first). */
  readonly characterType: string | null;
  /** The tree or event the behavior tab shows (null: the first event, else the first tree). */
  readonly behavior: BehaviorRef | null;
  /** The tree instance the monitor shows for a tree (null: the first the log has). */
  readonly instance: string | null;
  /** Simulated seconds the monitor shows; null: the running scene's time. */
  readonly monitorTime: number | null;
  setTab(tab: EditorTab): void;
  showCharacterType(id: string): void;
  showBehavior(ref: BehaviorRef): void;
  setInstance(instance: string | null): void;
  setMonitorTime(time: number | null): void;
}

/** A fresh UI state: the pose graph tab, nothing chosen. */
export function createUiState(): StoreApi<UiState> {
  return createStore<UiState>()((set) => ({
    tab: 'posegraph', characterType: null, behavior: null, instance: null, monitorTime: null,
    setTab: (tab) => set({ tab }),
    showCharacterType: (id) => set({ tab: 'posegraph', characterType: id }),
    showBehavior: (behavior) => set({ tab: 'behavior', behavior, instance: null, monitorTime: null }),
    setInstance: (instance) => set({ instance }),
    setMonitorTime: (monitorTime) => set({ monitorTime }),
  }));
}
