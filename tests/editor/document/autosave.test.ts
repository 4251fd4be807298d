/**
 * Autosave to IndexedDB (fake-indexeddb) and recovery: an edit is written after the debounce
 * (a hand-driven timer) or on flush, a new store and autosave on the same database recover
 * it, a save or open leaves nothing to recover, and without IndexedDB there is one
 * editor/storage warning and no crash.
 */
import { IDBFactory } from 'fake-indexeddb';
import { describe, expect, it } from 'vitest';
import {
  AUTOSAVE_STORE_NAME, EDITOR_DB_NAME, createAutosave, createDocumentStore, newScene, sceneValidator, type AutosaveTimer, type DocumentStore,
} from '../../../src/editor/document/index.ts';
import { exampleDoc, makeValidation } from './fixtures.ts';

const validation = makeValidation();
const validate = sceneValidator(validation);

/** A timer driven by hand: `fire()` runs what is due. */
function manualTimer(): AutosaveTimer & { fire(): void; readonly waiting: number } {
  const pending = new Map<number, () => void>();
  let next = 1;
  return {
    setTimeout(callback) { pending.set(next, callback); return next++; },
    clearTimeout(handle) { pending.delete(handle as number); },
    fire() { const due = [...pending.values()]; pending.clear(); for (const f of due) f(); },
    get waiting() { return pending.size; },
  };
}

const makeStore = (): DocumentStore => createDocumentStore({ doc: newScene(), validate, name: 'mine.json' });
const moveAnn = (store: DocumentStore, x: number) =>
  store.getState().apply({ label: 'Move ann', changes: [{ op: 'set', path: ['characters', 0, 'position'], value: [x, 0, 0] }] });

/** What a fresh session on `db` would be offered. */
async function recoverFrom(db: IDBFactory) {
  const autosave = createAutosave({ store: makeStore(), db, timer: manualTimer() });
  const r = await autosave.recover();
  autosave.dispose();
  return r;
}

describe('autosave', () => {
  it('keeps an edit across sessions: edit, flush, a new store and autosave on the same db recover it', async () => {
    const db = new IDBFactory();
    const store = makeStore();
    const autosave = createAutosave({ store, db, timer: manualTimer(), now: () => 1234 });
    moveAnn(store, 3);
    await autosave.flush();
    autosave.dispose();

    const next = makeStore();
    const again = createAutosave({ store: next, db, timer: manualTimer() });
    const r = await again.recover();
    expect(r).toMatchObject({ savedAtMs: 1234, label: 'Move ann', name: 'mine.json' });
    expect(r?.doc.characters[0].position).toEqual([3, 0, 0]);
    next.getState().replaceDocument(r!.doc, 'recover', r!.name);
    expect(next.getState().dirty).toBe(true);
    expect(next.getState().doc).toEqual(store.getState().doc);
    again.dispose();
  });

  it('writes after the debounce, once for a burst of edits', async () => {
    const db = new IDBFactory();
    const timer = manualTimer();
    const store = makeStore();
    const autosave = createAutosave({ store, db, timer });
    for (let x = 1; x <= 5; x++) moveAnn(store, x);
    expect(timer.waiting).toBe(1);
    expect(await recoverFrom(db)).toBeUndefined();
    timer.fire();
    await autosave.flush();
    expect((await recoverFrom(db))?.doc.characters[0].position).toEqual([5, 0, 0]);
    autosave.dispose();
  });

  it('offers nothing once the edits are saved, or when another document was opened', async () => {
    const db = new IDBFactory();
    const store = makeStore();
    const autosave = createAutosave({ store, db, timer: manualTimer() });
    moveAnn(store, 2);
    await autosave.flush();
    expect(await recoverFrom(db)).toBeDefined();
    store.getState().markSaved();
    await autosave.flush();
    expect(await recoverFrom(db)).toBeUndefined();
    moveAnn(store, 4);
    await autosave.flush();
    store.getState().replaceDocument(exampleDoc('theatre', validation), 'open', 'theatre.json');
    await autosave.flush();
    expect(await recoverFrom(db)).toBeUndefined();
    autosave.dispose();
  });

  it('offers what the previous session left even after this session has written', async () => {
    const db = new IDBFactory();
    const first = makeStore();
    const a = createAutosave({ store: first, db, timer: manualTimer() });
    moveAnn(first, 7);
    await a.flush();
    a.dispose();
    const second = makeStore();
    const b = createAutosave({ store: second, db, timer: manualTimer() });
    second.getState().markSaved();
    moveAnn(second, 1);
    second.getState().undo();
    await b.flush();
    expect((await b.recover())?.doc.characters[0].position).toEqual([7, 0, 0]);
    b.dispose();
  });

  it('shares the adapt-web database with other object stores', async () => {
    const db = new IDBFactory();
    await new Promise<void>((resolve, reject) => {
      const req = db.open(EDITOR_DB_NAME, 3);
      req.onupgradeneeded = () => { req.result.createObjectStore('imported-assets'); };
      req.onsuccess = () => { req.result.close(); resolve(); };
      req.onerror = () => reject(req.error);
    });
    const store = makeStore();
    const autosave = createAutosave({ store, db, timer: manualTimer() });
    moveAnn(store, 9);
    await autosave.flush();
    autosave.dispose();
    expect(autosave.diagnostics()).toEqual([]);
    expect((await recoverFrom(db))?.doc.characters[0].position).toEqual([9, 0, 0]);
    const names = await new Promise<string[]>((resolve) => {
      const req = db.open(EDITOR_DB_NAME);
      req.onsuccess = () => { resolve([...req.result.objectStoreNames]); req.result.close(); };
    });
    expect(names.sort()).toEqual([AUTOSAVE_STORE_NAME, 'imported-assets']);
  });

  it('without IndexedDB: one editor/storage warning, and editing goes on', async () => {
    const seen: string[] = [];
    const store = makeStore();
    const autosave = createAutosave({ store, db: null, timer: manualTimer(), onDiagnostic: (d) => seen.push(d.code) });
    moveAnn(store, 1);
    await autosave.flush();
    moveAnn(store, 2);
    await autosave.flush();
    expect(await autosave.recover()).toBeUndefined();
    expect(autosave.diagnostics().map((d) => [d.code, d.severity])).toEqual([['editor/storage', 'warning']]);
    expect(seen).toEqual(['editor/storage']);
    expect(store.getState().doc.characters[0].position).toEqual([2, 0, 0]);
    autosave.dispose();
  });

  it('when IndexedDB refuses to open: the same single warning', async () => {
    const refusing = { open() { throw new DOMException('denied', 'SecurityError'); } } as unknown as IDBFactory;
    const store = makeStore();
    const autosave = createAutosave({ store, db: refusing, timer: manualTimer() });
    moveAnn(store, 1);
    await autosave.flush();
    expect(autosave.diagnostics().map((d) => d.code)).toEqual(['editor/storage']);
    expect(autosave.diagnostics()[0].message).toContain('denied');
    autosave.dispose();
  });
});
