/**
 * The session as React sees it: one context holding the EditorSession (made outside React,
 * handed in by main.tsx) and the UI state store, and hooks that read the document store,
 * the runner state and the UI state through zustand selectors, so a component re-renders
 * only when what it reads changes.
 */
import { createContext, useContext } from 'react';
import { useStore } from 'zustand';
import type { StoreApi } from 'zustand/vanilla';
import type { DocumentState } from '../document/index.ts';
import type { EditorSession } from './editor-session.ts';
import type { RunnerState } from './scene-runner.ts';
import type { UiState } from './ui-state.ts';

/** What the app's components share. */
export interface AppContextValue {
  readonly session: EditorSession;
  readonly ui: StoreApi<UiState>;
}

export const AppContext = createContext<AppContextValue | null>(null);

/** The session and UI store; throws outside the app (a programmer error). */
export function useApp(): AppContextValue {
  const value = useContext(AppContext);
  if (value === null) throw new Error('[editor] a component of the app was rendered outside <EditorApp>');
  return value;
}

/** A slice of the document store. */
export function useDoc<T>(select: (s: DocumentState) => T): T {
  return useStore(useApp().session.store, select);
}

/** A slice of the runner's state. */
export function useRunner<T>(select: (s: RunnerState) => T): T {
  return useStore(useApp().session.runner.state, select);
}

/** A slice of the UI state. */
export function useUi<T>(select: (s: UiState) => T): T {
  return useStore(useApp().ui, select);
}
