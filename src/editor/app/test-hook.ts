/**
 * The editor's Playwright hook (`window.__adapt` with `?test`, DESIGN.md section 9): the
 * common part (step n frames and await the drawn frame, the pose hash, time and frame) over
 * the editor's running scene, plus `editor`: the session (document store, runner, notices)
 * and the UI state, and a way to wait for autosave's writes.
 */
import type { StoreApi } from 'zustand/vanilla';
import { nextPaint, type AdaptTestHook } from '../../runtime/test-hook.ts';
import type { EditorSession } from './editor-session.ts';
import type { UiState } from './ui-state.ts';

/** What the page started. */
export interface StartedEditor {
  readonly session: EditorSession;
  readonly ui: StoreApi<UiState>;
}

/** The editor's hook: the common part plus `editor()`. */
export interface EditorTestHook extends AdaptTestHook {
  /** The session and UI state, once ready. */
  editor(): StartedEditor;
  /** Resolves when autosave has written everything due. */
  flushAutosave(): Promise<void>;
}

/** Installs `window.__adapt` over the editor being started. */
export function installEditorTestHook(started: Promise<StartedEditor>): EditorTestHook {
  let app: StartedEditor | undefined;
  const need = (): StartedEditor => {
    if (app === undefined) throw new Error('[editor] the editor is not ready; await window.__adapt.ready');
    return app;
  };
  const runner = () => need().session.runner;
  const hook: EditorTestHook = {
    ready: started.then(async (a) => { app = a; await nextPaint(); }),
    async step(n) {
      runner().step(n);
      await nextPaint();
    },
    settled: () => nextPaint(),
    hash: () => runner().state.getState().sim?.poseHash() ?? 0,
    time: () => (app === undefined ? 0 : runner().state.getState().time),
    frame: () => (app === undefined ? 0 : runner().state.getState().frame),
    mode: () => 'main',
    editor: need,
    flushAutosave: () => need().session.autosave.flush(),
  };
  window.__adapt = hook;
  return hook;
}
