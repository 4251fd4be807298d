/**
 * What the editor tells the user outside the thing it concerns: why a file or a link opened
 * nothing (its diagnostics, by JSON path), a share link's warnings, a refused connection, a
 * step that failed. A small zustand store; the notices panel shows the list, newest first,
 * and each can be dismissed.
 */
import { createStore, type StoreApi } from 'zustand/vanilla';
import type { Diagnostic, Severity } from '../../core/diagnostics/index.ts';

/** One notice. */
export interface Notice {
  readonly id: number;
  readonly tone: Severity;
  /** One line: what happened ("scene.json opened nothing"). */
  readonly title: string;
  /** The diagnostics behind it, each shown with its JSON path. */
  readonly diagnostics: readonly Diagnostic[];
}

/** The notices and how to change them. */
export interface NoticesState {
  readonly notices: readonly Notice[];
  /** Adds a notice; returns its id. */
  push(tone: Severity, title: string, diagnostics?: readonly Diagnostic[]): number;
  dismiss(id: number): void;
  clear(): void;
}

/** The most notices kept; older ones fall off. */
export const MAX_NOTICES = 20;

/** Creates an empty notices store. */
export function createNotices(): StoreApi<NoticesState> {
  let nextId = 1;
  return createStore<NoticesState>()((set, get) => ({
    notices: [],
    push(tone, title, diagnostics = []) {
      const id = nextId++;
      set({ notices: [{ id, tone, title, diagnostics }, ...get().notices].slice(0, MAX_NOTICES) });
      return id;
    },
    dismiss(id) {
      set({ notices: get().notices.filter((n) => n.id !== id) });
    },
    clear() {
      set({ notices: [] });
    },
  }));
}

/** The tone of a list of diagnostics: its worst severity (info when empty). */
export function toneOf(diagnostics: readonly Diagnostic[]): Severity {
  if (diagnostics.some((d) => d.severity === 'error')) return 'error';
  if (diagnostics.some((d) => d.severity === 'warning')) return 'warning';
  return 'info';
}
