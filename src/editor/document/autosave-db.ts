/**
 * The autosave's IndexedDB storage: database `adapt-web`, object store `autosave`, one record
 * under the key `current`. Other parts of the editor may keep their own object stores in the
 * same database, so opening never assumes a version: it opens whatever version is there and,
 * when the `autosave` store is missing, reopens one version up to add it. A connection
 * closes itself when another tab asks for a newer version.
 */

/** The database the editor keeps its data in. */
export const EDITOR_DB_NAME = 'adapt-web';
/** The object store of the autosave. */
export const AUTOSAVE_STORE_NAME = 'autosave';
const RECORD_KEY = 'current';

/** What one autosave holds. */
export interface AutosaveRecord {
  /** The document's text (serializeScene). */
  readonly text: string;
  /** When it was written, milliseconds since the Unix epoch. */
  readonly savedAtMs: number;
  /** The label of the last edit ("Move ann"). */
  readonly label: string;
  /** The document's file name. */
  readonly name: string;
  /** Whether it differed from the last explicit save or open. */
  readonly dirty: boolean;
}

function isRecord(v: unknown): v is AutosaveRecord {
  if (typeof v !== 'object' || v === null) return false;
  const r = v as Record<string, unknown>;
  return typeof r.text === 'string' && typeof r.savedAtMs === 'number' && typeof r.label === 'string'
    && typeof r.name === 'string' && typeof r.dirty === 'boolean';
}

const asError = (e: unknown, what: string): Error => (e instanceof Error ? e : new Error(`${what} failed`));

/** Opens the database at `version` (or whatever it is), creating the autosave store on upgrade. */
function openAt(factory: IDBFactory, version?: number): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const req = version === undefined ? factory.open(EDITOR_DB_NAME) : factory.open(EDITOR_DB_NAME, version);
    req.onupgradeneeded = () => {
      if (!req.result.objectStoreNames.contains(AUTOSAVE_STORE_NAME)) req.result.createObjectStore(AUTOSAVE_STORE_NAME);
    };
    let refused = false;
    req.onsuccess = () => {
      const db = req.result;
      // a blocked upgrade that goes through later finds no one waiting for it
      if (refused) { db.close(); return; }
      db.onversionchange = () => db.close();
      resolve(db);
    };
    req.onerror = () => reject(asError(req.error, 'opening IndexedDB'));
    req.onblocked = () => {
      refused = true;
      reject(new Error('another tab holds an older version of the database open'));
    };
  });
}

/** Opens the editor database with its autosave store. Rejects when IndexedDB refuses. */
export async function openAutosaveDb(factory: IDBFactory): Promise<IDBDatabase> {
  const db = await openAt(factory);
  if (db.objectStoreNames.contains(AUTOSAVE_STORE_NAME)) return db;
  const next = db.version + 1;
  db.close();
  return openAt(factory, next);
}

/** The stored record, if there is a well-formed one. */
export function readAutosave(db: IDBDatabase): Promise<AutosaveRecord | undefined> {
  return new Promise((resolve, reject) => {
    const req = db.transaction(AUTOSAVE_STORE_NAME, 'readonly').objectStore(AUTOSAVE_STORE_NAME).get(RECORD_KEY);
    req.onsuccess = () => resolve(isRecord(req.result) ? req.result : undefined);
    req.onerror = () => reject(asError(req.error, 'reading the autosave'));
  });
}

/** Writes the record; resolves when the transaction has committed. */
export function writeAutosave(db: IDBDatabase, record: AutosaveRecord): Promise<void> {
  return new Promise((resolve, reject) => {
    const tx = db.transaction(AUTOSAVE_STORE_NAME, 'readwrite');
    tx.objectStore(AUTOSAVE_STORE_NAME).put(record, RECORD_KEY);
    tx.oncomplete = () => resolve();
    tx.onerror = () => reject(asError(tx.error, 'writing the autosave'));
    tx.onabort = () => reject(asError(tx.error, 'writing the autosave'));
  });
}
