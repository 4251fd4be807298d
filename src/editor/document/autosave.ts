/**
 * Autosave and recovery. The autosave watches a document store and writes its document to
 * IndexedDB (autosave-db.ts) `delayMs` after the last edit (debounced), at once when the
 * document becomes clean (saved, opened, undone back to the save), and on `flush()`.
 * `recover()` gives what the previous session left, when that differed from its last
 * explicit save or open: the app offers "recover unsaved edits" and, on yes, calls
 * `store.replaceDocument(doc, 'recover')`. The record is read when the autosave is created,
 * so later writes in this session do not hide it.
 *
 * Without IndexedDB (none in the page, refused in a private window, a failed write) the
 * autosave reports one `editor/storage` warning and carries on without storage.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { SceneDocument } from '../../runtime/scene/index.ts';
import { openAutosaveDb, readAutosave, writeAutosave, type AutosaveRecord } from './autosave-db.ts';
import { undoLabel } from './history.ts';
import { serializeScene } from './serialize.ts';
import type { DocumentState, DocumentStore } from './store.ts';

/** The default debounce: this long after the last change, the document is written. */
export const AUTOSAVE_DELAY_MS = 500;

/** The timer the debounce uses (injected in tests). */
export interface AutosaveTimer {
  setTimeout(callback: () => void, delayMs: number): unknown;
  clearTimeout(handle: unknown): void;
}

/** What createAutosave needs. */
export interface AutosaveOptions {
  readonly store: DocumentStore;
  /** The IndexedDB to use; omitted: the page's `indexedDB`; null: none (storage off). */
  readonly db?: IDBFactory | null;
  /** Debounce in milliseconds; default AUTOSAVE_DELAY_MS. */
  readonly delayMs?: number;
  readonly timer?: AutosaveTimer;
  /** Wall-clock milliseconds since the Unix epoch, for the record's time; default Date.now. */
  readonly now?: () => number;
  /** Called once with the `editor/storage` warning when storage is unavailable. */
  readonly onDiagnostic?: (d: Diagnostic) => void;
}

/** Unsaved edits a previous session left. */
export interface Recovery {
  /** The document as it was last written (it may be mid-edit, so validate it as it loads). */
  readonly doc: SceneDocument;
  /** When it was written, milliseconds since the Unix epoch. */
  readonly savedAtMs: number;
  /** The label of its last edit. */
  readonly label: string;
  readonly name: string;
}

/** A running autosave. */
export interface Autosave {
  /** Writes the document now if a write is due, and resolves when every write is done. */
  flush(): Promise<void>;
  /** What the previous session left unsaved, if anything. */
  recover(): Promise<Recovery | undefined>;
  /** The `editor/storage` warning, once storage has failed. */
  diagnostics(): readonly Diagnostic[];
  /** Stops watching the store, writes what is due and closes the database. */
  dispose(): void;
}

const defaultTimer: AutosaveTimer = {
  setTimeout: (callback, delayMs) => setTimeout(callback, delayMs),
  clearTimeout: (handle) => clearTimeout(handle as ReturnType<typeof setTimeout>),
};

/** The page's IndexedDB, when it has one and lets us see it. */
function pageIndexedDb(): IDBFactory | undefined {
  try {
    return (globalThis as { indexedDB?: IDBFactory }).indexedDB;
  } catch {
    return undefined;
  }
}

/** Starts autosaving a store's document. */
export function createAutosave(options: AutosaveOptions): Autosave {
  const { store } = options;
  const delayMs = options.delayMs ?? AUTOSAVE_DELAY_MS;
  const timer = options.timer ?? defaultTimer;
  const now = options.now ?? Date.now;
  const warnings: Diagnostic[] = [];
  const warn = (why: unknown): void => {
    if (warnings.length > 0) return;
    const reason = why instanceof Error ? why.message : String(why);
    const d = diagnostic('editor/storage', [], `Autosave is off: ${reason}. Edits are not kept across reloads; save the scene to keep them.`);
    warnings.push(d);
    options.onDiagnostic?.(d);
  };

  const factory = options.db === undefined ? pageIndexedDb() : options.db;
  const db: Promise<IDBDatabase | undefined> = factory === undefined || factory === null
    ? Promise.resolve(undefined).then(() => { warn('this browser gives the page no IndexedDB'); return undefined; })
    : openAutosaveDb(factory).catch((e: unknown) => { warn(e); return undefined; });
  const previous: Promise<AutosaveRecord | undefined> = db
    .then((d) => (d === undefined ? undefined : readAutosave(d)))
    .catch((e: unknown) => { warn(e); return undefined; });

  let writes: Promise<void> = previous.then(() => undefined);
  let handle: unknown;
  let due = false;

  const recordOf = (s: DocumentState): AutosaveRecord => ({
    text: serializeScene(s.doc), savedAtMs: now(), label: undoLabel(s.history) ?? 'Unsaved edits', name: s.name, dirty: s.dirty,
  });
  /** Queues a write of the store's current state after the writes before it. */
  const writeNow = (): Promise<void> => {
    if (due) timer.clearTimeout(handle);
    due = false;
    const record = recordOf(store.getState());
    writes = writes.then(async () => {
      const d = await db;
      if (d === undefined) return;
      try { await writeAutosave(d, record); } catch (e) { warn(e); }
    });
    return writes;
  };
  const schedule = (): void => {
    if (due) timer.clearTimeout(handle);
    due = true;
    handle = timer.setTimeout(() => { void writeNow(); }, delayMs);
  };

  const unsubscribe = store.subscribe((state, prev) => {
    if (state.doc === prev.doc && state.dirty === prev.dirty && state.name === prev.name) return;
    if (state.dirty) schedule();
    else void writeNow();
  });

  return {
    flush: () => (due ? writeNow() : writes),
    async recover() {
      const record = await previous;
      if (record === undefined || !record.dirty) return undefined;
      let doc: SceneDocument;
      try {
        doc = JSON.parse(record.text) as SceneDocument;
      } catch {
        return undefined;
      }
      return { doc, savedAtMs: record.savedAtMs, label: record.label, name: record.name };
    },
    diagnostics: () => warnings,
    dispose() {
      unsubscribe();
      const last = due ? writeNow() : writes;
      void last.then(() => db).then((d) => d?.close());
    },
  };
}
