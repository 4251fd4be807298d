/**
 * The document store: one zustand vanilla store per open document, holding the scene
 * document, its diagnostics, the selection, whether it differs from the last save or open,
 * and the undo history. Every edit goes through `apply(transaction)`; after each change the
 * document is validated with the injected validator (synchronously) and the diagnostics
 * kept. An edit that makes the document invalid is applied all the same (the user is
 * mid-edit): the diagnostics say where, by JSON path. React subscribes through zustand's
 * `useStore`; nothing here knows about React.
 */
import { createStore, type StoreApi } from 'zustand/vanilla';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { SceneDocument } from '../../runtime/scene/index.ts';
import { commitTransaction, createHistory, redo, revision, undo, type History, type HistoryState } from './history.ts';
import { selectionExists, type Selection } from './selection.ts';
import type { Transaction } from './transaction.ts';
import type { DocumentValidator } from './validator.ts';

/** Why the whole document was replaced: opened or new (clean), or recovered from autosave (unsaved). */
export type ReplaceReason = 'open' | 'new' | 'recover';

/** The store's state and actions. */
export interface DocumentState {
  /** The document being edited; may be invalid mid-edit (see diagnostics). */
  readonly doc: SceneDocument;
  /** The file name it was opened as or will be saved as. */
  readonly name: string;
  /** What validation says about `doc`, with JSON paths. */
  readonly diagnostics: readonly Diagnostic[];
  readonly selection: Selection | null;
  /** Whether `doc` differs from the last save or open (undo back to it makes this false). */
  readonly dirty: boolean;
  readonly history: History;
  /** The history revision that was last saved or opened; -1 when none is in this history. */
  readonly savedRevision: number;
  /** Applies a transaction as one undo step (or into the last, when its mergeKey matches). */
  apply(tx: Transaction): void;
  /** Undoes the last step; false when there was none. */
  undo(): boolean;
  /** Redoes the last undone step; false when there was none. */
  redo(): boolean;
  /** Selects a thing, or nothing. */
  select(selection: Selection | null): void;
  /** Replaces the document and starts a fresh history (open, new, recover). */
  replaceDocument(doc: SceneDocument, reason: ReplaceReason, name?: string): void;
  /** Marks the current document as saved (after a download or project save). */
  markSaved(name?: string): void;
}

/** A document store. */
export type DocumentStore = StoreApi<DocumentState>;

/** What a store starts from. */
export interface DocumentStoreOptions {
  readonly doc: SceneDocument;
  /** Runs after every change; see sceneValidator. */
  readonly validate: DocumentValidator;
  /** Default "untitled.json". */
  readonly name?: string;
  /** Undo steps kept (default DEFAULT_HISTORY_CAP). */
  readonly historyCap?: number;
}

/** Creates the store of one open document (clean, with an empty history). */
export function createDocumentStore(options: DocumentStoreOptions): DocumentStore {
  const { validate } = options;
  const historyCap = options.historyCap;
  const freshHistory = (): History => createHistory(historyCap !== undefined ? { cap: historyCap } : {});
  const initialHistory = freshHistory();

  return createStore<DocumentState>()((set, get) => {
    /** The state after the document moved to `next` (an edit, an undo or a redo). */
    const moveTo = (next: HistoryState): void => {
      const s = get();
      if (next.doc === s.doc && next.history === s.history) return;
      const doc = next.doc as SceneDocument;
      const selection = s.selection !== null && !selectionExists(doc, s.selection) ? null : s.selection;
      set({
        doc, history: next.history, selection,
        diagnostics: next.doc === s.doc ? s.diagnostics : validate(doc),
        dirty: revision(next.history) !== s.savedRevision,
      });
    };
    return {
      doc: options.doc,
      name: options.name ?? 'untitled.json',
      diagnostics: validate(options.doc),
      selection: null,
      dirty: false,
      history: initialHistory,
      savedRevision: revision(initialHistory),
      apply(tx) {
        const s = get();
        moveTo(commitTransaction({ doc: s.doc, history: s.history }, tx));
      },
      undo() {
        const s = get();
        if (s.history.past.length === 0) return false;
        moveTo(undo({ doc: s.doc, history: s.history }));
        return true;
      },
      redo() {
        const s = get();
        if (s.history.future.length === 0) return false;
        moveTo(redo({ doc: s.doc, history: s.history }));
        return true;
      },
      select(selection) {
        if (selection !== null && !selectionExists(get().doc, selection)) {
          throw new Error(`[editor] cannot select ${selection.kind} "${selection.id}": it is not in the document`);
        }
        set({ selection });
      },
      replaceDocument(doc, reason, name) {
        const history = freshHistory();
        set({
          doc, history, selection: null, diagnostics: validate(doc),
          ...(name !== undefined ? { name } : {}),
          savedRevision: reason === 'recover' ? -1 : revision(history),
          dirty: reason === 'recover',
        });
      },
      markSaved(name) {
        set({ savedRevision: revision(get().history), dirty: false, ...(name !== undefined ? { name } : {}) });
      },
    };
  });
}
