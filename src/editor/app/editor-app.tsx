/**
 * `<EditorApp session ui>`: the editor's layout. The top bar across the top, then notices
 * and the recovery offer; the outliner on the left, the 3-D viewer with the transport in the
 * middle, the inspector on the right; the editor area (pose graph, behavior) across the
 * bottom. Files dropped anywhere on the page open (file-drop.ts). Undo and redo also answer
 * Ctrl+Z and Ctrl+Shift+Z (Ctrl+Y) outside text fields.
 */
import { useEffect, useMemo, useState } from 'react';
import type { StoreApi } from 'zustand/vanilla';
import { EditorArea } from './editor-area.tsx';
import type { EditorSession } from './editor-session.ts';
import { acceptFileDrops } from './file-drop.ts';
import { Inspector } from './inspector.tsx';
import { NoticesPanel } from './notices-panel.tsx';
import { Outliner } from './outliner.tsx';
import { RecoveryBanner } from './recovery-banner.tsx';
import { AppContext, type AppContextValue } from './session-context.ts';
import { TopBar } from './top-bar.tsx';
import { TransportBar } from './transport-bar.tsx';
import type { UiState } from './ui-state.ts';
import { ViewportSlot } from './viewport-slot.tsx';
import './editor-app.css';

/** Props of {@link EditorApp}. */
export interface EditorAppProps {
  readonly session: EditorSession;
  readonly ui: StoreApi<UiState>;
}

function isTextField(target: EventTarget | null): boolean {
  return target instanceof HTMLElement && (target.tagName === 'INPUT' || target.tagName === 'TEXTAREA' || target.tagName === 'SELECT' || target.isContentEditable);
}

/** The editor. */
export function EditorApp({ session, ui }: EditorAppProps) {
  const value = useMemo<AppContextValue>(() => ({ session, ui }), [session, ui]);
  const [dragging, setDragging] = useState(false);
  useEffect(() => acceptFileDrops(window, session, setDragging), [session]);
  useEffect(() => {
    const onKey = (e: KeyboardEvent): void => {
      if (!(e.ctrlKey || e.metaKey) || isTextField(e.target)) return;
      const key = e.key.toLowerCase();
      const store = session.store.getState();
      if (key === 'z' && !e.shiftKey) store.undo();
      else if ((key === 'z' && e.shiftKey) || key === 'y') store.redo();
      else return;
      e.preventDefault();
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [session]);
  return (
    <AppContext.Provider value={value}>
      <div className={dragging ? 'ed-app ed-dragging' : 'ed-app'} data-testid="editor">
        <TopBar />
        <div className="ed-messages">
          <RecoveryBanner />
          <NoticesPanel />
        </div>
        <Outliner />
        <main className="ed-stage">
          <ViewportSlot />
          <TransportBar />
        </main>
        <Inspector />
        <EditorArea />
        {dragging && <div className="ed-drop-hint" data-testid="drop-hint">Drop a scene (.json) or project (.zip) to open it</div>}
      </div>
    </AppContext.Provider>
  );
}
