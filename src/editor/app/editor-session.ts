/**
 * One open editor, made outside React and handed to it: the document store, the running
 * scene (scene-runner.ts) that follows every change of the document, autosave with its
 * recovery offer, the notices, the last share result, the assets of an opened project, and
 * the file actions of the top bar (new, open, gallery, download, project, share). Expected
 * failures become notices with their diagnostics; the current document is never replaced by
 * something that did not open.
 */
import { createStore, type StoreApi } from 'zustand/vanilla';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { SceneDocument, StandardEnv } from '../../runtime/scene/index.ts';
import {
  createAutosave, createDocumentStore, newScene, openFile, saveProject, sceneValidator, serializeScene, shareScene,
  type Autosave, type DocumentStore, type OpenResult, type Recovery, type ReplaceReason, type ShareResult, type Transaction,
} from '../document/index.ts';
import { downloadFile, withExtension, type SaveFile } from './download.ts';
import { galleryUrl } from './gallery.ts';
import { createNotices, toneOf, type NoticesState } from './notices.ts';
import { createSceneRunner, type FrameScheduler, type SceneRunner } from './scene-runner.ts';
import { openSceneLink, openSceneUrl, withConsent, type SceneSourceIo } from './scene-sources.ts';

/** The recovery offer: what the previous session left unsaved, until recovered or discarded. */
export interface RecoveryState {
  readonly offer: Recovery | null;
}

/** What the share button gave last. */
export interface ShareState {
  readonly result: ShareResult | null;
}

/** What a session starts from. */
export interface EditorSessionOptions {
  readonly env: StandardEnv;
  readonly doc: SceneDocument;
  readonly name: string;
  readonly io: SceneSourceIo;
  /** The page URL that share links are made against (its query and hash are dropped). */
  readonly pageUrl: string;
  /** IndexedDB for autosave; null: none; omitted: the page's. */
  readonly db?: IDBFactory | null;
  readonly saveFile?: SaveFile;
  readonly frames?: FrameScheduler;
  /** Copies text to the clipboard (default: navigator.clipboard, failures ignored). */
  readonly copyText?: (text: string) => void;
}

/** An open editor. */
export interface EditorSession {
  readonly env: StandardEnv;
  readonly store: DocumentStore;
  readonly runner: SceneRunner;
  readonly notices: StoreApi<NoticesState>;
  readonly recovery: StoreApi<RecoveryState>;
  readonly share: StoreApi<ShareState>;
  readonly autosave: Autosave;
  /** The local assets of the opened project, by name (saved back into project files). */
  readonly assets: Map<string, Uint8Array>;
  /** Applies an edit as one undo step (or into the last one, by merge key). */
  apply(tx: Transaction): void;
  /** Replaces the document (open, new, recover) and runs it from frame 0. */
  openDocument(doc: SceneDocument, reason: ReplaceReason, name: string, assets?: ReadonlyMap<string, Uint8Array>): void;
  newDocument(): void;
  /** Opens a picked or dropped file (.json scene or .zip project); true when it opened. */
  openFileBytes(bytes: Uint8Array, name: string): Promise<boolean>;
  /** Opens the scene of a `#scene=` link pasted into the address bar of the open editor. */
  openLink(hash: string): Promise<boolean>;
  /** Opens an example scene of the gallery. */
  openGallery(id: string): Promise<boolean>;
  /** Downloads the scene as JSON and marks it saved. */
  downloadJson(): void;
  /** Downloads the scene and its assets as a project zip and marks it saved. */
  saveProjectFile(): void;
  /** Makes the share link (copied, and kept in `share`), or offers a file past 8 KB. */
  shareLink(): ShareResult;
  /** The dropped or picked asset file hook (glTF, VRM, BVH): not built yet, says so. */
  onImportAsset(file: { readonly name: string }): void;
  recover(): void;
  discardRecovery(): void;
  dispose(): void;
}

const defaultCopy = (text: string): void => {
  void globalThis.navigator?.clipboard?.writeText(text).catch(() => undefined);
};

/** The page URL without query and hash: what a share link is made against. */
export function shareBase(pageUrl: string): string {
  const u = new URL(pageUrl);
  return `${u.origin}${u.pathname}`;
}

/** Creates a session: the store and the runner on `doc`, autosave on, recovery looked up. */
export function createEditorSession(options: EditorSessionOptions): EditorSession {
  const { env, io } = options;
  const validation = env.validation;
  const saveFile = options.saveFile ?? downloadFile;
  const copyText = options.copyText ?? defaultCopy;
  const store = createDocumentStore({ doc: options.doc, validate: sceneValidator(validation), name: options.name });
  const runner = createSceneRunner({ validation, env: env.simulation, ...(options.frames !== undefined ? { frames: options.frames } : {}) });
  const notices = createNotices();
  const recovery = createStore<RecoveryState>()(() => ({ offer: null }));
  const share = createStore<ShareState>()(() => ({ result: null }));
  const assets = new Map<string, Uint8Array>();
  const note = (title: string, diagnostics: readonly Diagnostic[]): void => {
    notices.getState().push(toneOf(diagnostics), title, diagnostics);
  };

  runner.open(options.doc);
  const unsubscribe = store.subscribe((s, prev) => {
    if (s.doc !== prev.doc) runner.load(s.doc);
  });
  const autosave = createAutosave({
    store, ...(options.db !== undefined ? { db: options.db } : {}),
    onDiagnostic: (d) => note('Autosave is off', [d]),
  });
  void autosave.recover().then((offer) => {
    if (offer !== undefined) recovery.setState({ offer });
  });

  const openDocument = (doc: SceneDocument, reason: ReplaceReason, name: string, with_?: ReadonlyMap<string, Uint8Array>): void => {
    assets.clear();
    for (const [k, v] of with_ ?? []) assets.set(k, v);
    runner.open(doc);
    store.getState().replaceDocument(doc, reason, name);
    share.setState({ result: null });
  };
  const opened = (r: OpenResult, what: string): boolean => {
    if (!r.ok) {
      note(`${what} opened nothing; the current scene is kept`, r.diagnostics);
      return false;
    }
    openDocument(r.doc, 'open', r.name);
    if (r.diagnostics.length > 0) note(`${r.name} opened with warnings`, r.diagnostics);
    return true;
  };

  return {
    env, store, runner, notices, recovery, share, autosave, assets,
    apply: (tx) => store.getState().apply(tx),
    openDocument,
    newDocument: () => openDocument(newScene(), 'new', 'untitled.json'),
    async openFileBytes(bytes, name) {
      const r = openFile(bytes, name, validation);
      if (!r.ok) return opened(r, `"${name}"`);
      const checked = await withConsent({ ok: true, doc: r.doc, name: r.name, diagnostics: r.diagnostics }, options.pageUrl, io.ask);
      if (!checked.ok) return opened(checked, `"${name}"`);
      openDocument(r.doc, 'open', r.name, r.assets);
      if (r.diagnostics.length > 0) note(`${r.name} opened with warnings`, r.diagnostics);
      return true;
    },
    async openLink(hash) {
      return opened(await openSceneLink(hash, options.pageUrl, validation, io), 'The link');
    },
    async openGallery(id) {
      return opened(await openSceneUrl(new URL(galleryUrl(id), options.pageUrl).href, validation, io), `The example "${id}"`);
    },
    downloadJson() {
      const s = store.getState();
      const name = withExtension(s.name, '.json');
      saveFile(serializeScene(s.doc), name, 'application/json');
      s.markSaved(name);
    },
    saveProjectFile() {
      const s = store.getState();
      saveFile(saveProject(s.doc, assets), withExtension(s.name, '.zip'), 'application/zip');
      s.markSaved();
    },
    shareLink() {
      const result = shareScene(store.getState().doc, shareBase(options.pageUrl));
      share.setState({ result });
      if (result.kind === 'link') copyText(result.url);
      if (result.diagnostics.length > 0) note('The link cannot carry everything', result.diagnostics);
      return result;
    },
    onImportAsset(file) {
      notices.getState().push('info', `Importing "${file.name}": import not built yet (glTF, VRM and BVH import comes with the bone-mapping dialog)`);
    },
    recover() {
      const offer = recovery.getState().offer;
      if (offer === null) return;
      recovery.setState({ offer: null });
      openDocument(offer.doc, 'recover', offer.name);
    },
    discardRecovery() {
      recovery.setState({ offer: null });
      // an edit since the load has written its own record already; otherwise the clean
      // document is written over the old one, so that the next load offers nothing
      const s = store.getState();
      if (!s.dirty) s.replaceDocument(structuredClone(s.doc), 'open', s.name);
    },
    dispose() {
      unsubscribe();
      autosave.dispose();
      runner.dispose();
    },
  };
}
