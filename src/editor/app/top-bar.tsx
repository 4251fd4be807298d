/**
 * The top bar: New, Open (a .json scene or a .zip project), Download JSON, Save project
 * (zip), Share (the `#scene=` link, copied and shown in a field; past 8 KB a file is offered
 * instead), Undo and Redo with their labels, and the gallery of example scenes. The document's
 * name shows whether it has unsaved edits.
 */
import { useRef, useState } from 'react';
import { useStore } from 'zustand';
import { redoLabel, undoLabel } from '../document/index.ts';
import { takeFile } from './file-drop.ts';
import { GALLERY } from './gallery.ts';
import { useApp, useDoc } from './session-context.ts';

/** The top bar. */
export function TopBar() {
  const { session } = useApp();
  const history = useDoc((s) => s.history);
  const name = useDoc((s) => s.name);
  const dirty = useDoc((s) => s.dirty);
  const title = useDoc((s) => s.doc.title);
  const share = useStore(session.share, (s) => s.result);
  const fileInput = useRef<HTMLInputElement>(null);
  const [galleryOpen, setGalleryOpen] = useState(false);
  const undo = undoLabel(history), redo = redoLabel(history);
  return (
    <header className="ed-topbar" data-testid="topbar">
      <div className="ed-topbar-buttons" role="toolbar" aria-label="File">
        <button type="button" data-testid="tb-new" onClick={() => session.newDocument()}>New</button>
        <button type="button" data-testid="tb-open" onClick={() => fileInput.current?.click()}>Open file</button>
        <input ref={fileInput} type="file" hidden data-testid="tb-open-input" accept=".json,.zip,application/json,application/zip"
          onChange={(e) => {
            const file = e.target.files?.[0];
            e.target.value = '';
            if (file !== undefined) void takeFile(session, file);
          }} />
        <button type="button" data-testid="tb-download" onClick={() => session.downloadJson()}>Download JSON</button>
        <button type="button" data-testid="tb-save-project" onClick={() => session.saveProjectFile()}>Save project (zip)</button>
        <button type="button" data-testid="tb-share" onClick={() => session.shareLink()}>Share</button>
        <button type="button" data-testid="tb-undo" disabled={undo === undefined} title={undo === undefined ? 'Nothing to undo' : `Undo ${undo}`}
          onClick={() => session.store.getState().undo()}>Undo</button>
        <button type="button" data-testid="tb-redo" disabled={redo === undefined} title={redo === undefined ? 'Nothing to redo' : `Redo ${redo}`}
          onClick={() => session.store.getState().redo()}>Redo</button>
        <div className="ed-gallery">
          <button type="button" data-testid="tb-gallery" aria-expanded={galleryOpen} onClick={() => setGalleryOpen((o) => !o)}>Gallery ▾</button>
          {galleryOpen && (
            <ul className="ed-gallery-list" data-testid="gallery">
              {GALLERY.map((g) => (
                <li key={g.id}>
                  <button type="button" data-testid={`gallery-${g.id}`} title={g.summary}
                    onClick={() => { setGalleryOpen(false); void session.openGallery(g.id); }}>
                    <strong>{g.title}</strong><span>{g.summary}</span>
                  </button>
                </li>
              ))}
            </ul>
          )}
        </div>
      </div>
      <div className="ed-docname" data-testid="tb-doc-name" data-dirty={dirty}>
        {title ?? 'Untitled scene'} <small>{name}{dirty ? ' · unsaved' : ''}</small>
      </div>
      {share !== null && (
        <div className="ed-share" data-testid="share-panel">
          {share.kind === 'link'
            ? <input readOnly data-testid="share-link" aria-label="Share link" value={share.url} onFocus={(e) => e.target.select()} />
            : (
              <span data-testid="share-too-long">
                {share.reason.message}
                <button type="button" data-testid="share-download" onClick={() => session.downloadJson()}>Download the scene</button>
              </span>
            )}
          <button type="button" data-testid="share-close" aria-label="Close" onClick={() => session.share.setState({ result: null })}>×</button>
        </div>
      )}
    </header>
  );
}
