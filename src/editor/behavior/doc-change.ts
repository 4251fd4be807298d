/**
 * Edits as data: a change object names an operation on a JSON document at a path, relative
 * to the document being edited (a tree or an event; the caller prefixes the document's own
 * path inside the scene). `set` writes an object key or an array index; `insert` and
 * `remove` work on arrays only (the path's last step is the index). A list of changes
 * applies in order, each to the result of the one before. `previous` carries what a `set`
 * overwrote or a `remove` took away (absent when a `set` wrote a new key), so a history can
 * invert a change without the document. The shape matches the editor's document model.
 */
import type { DocPath } from './tree-paths.ts';

/** One edit of a JSON document. */
export interface DocChange {
  readonly op: 'set' | 'insert' | 'remove';
  readonly path: DocPath;
  /** The value written (`set`, `insert`). */
  readonly value?: unknown;
  /** The value replaced (`set`) or removed (`remove`). */
  readonly previous?: unknown;
}

type Json = unknown;

function fail(msg: string, change: DocChange): never {
  throw new Error(`[editor/behavior] ${msg} (${change.op} at ${JSON.stringify(change.path)})`);
}

/** A copy of `container` with `key` written, or the change applied below it. */
function applyAt(container: Json, change: DocChange, depth: number): Json {
  const key = change.path[depth];
  const last = depth === change.path.length - 1;
  if (Array.isArray(container)) {
    if (typeof key !== 'number' || !Number.isInteger(key) || key < 0) fail('an array step needs an index', change);
    const out = container.slice();
    if (!last) {
      if (key >= container.length) fail('no such index', change);
      out[key] = applyAt(container[key], change, depth + 1);
      return out;
    }
    if (change.op === 'insert') {
      if (key > container.length) fail('insert past the end', change);
      out.splice(key, 0, change.value);
    } else if (change.op === 'remove') {
      if (key >= container.length) fail('no such index', change);
      out.splice(key, 1);
    } else {
      if (key >= container.length) fail('set past the end', change);
      out[key] = change.value;
    }
    return out;
  }
  if (container !== null && typeof container === 'object') {
    if (typeof key !== 'string') fail('an object step needs a key', change);
    const obj = container as { [k: string]: Json };
    if (!last) {
      if (!Object.hasOwn(obj, key)) fail('no such key', change);
      return { ...obj, [key]: applyAt(obj[key], change, depth + 1) };
    }
    if (change.op !== 'set') fail(`${change.op} works on arrays only`, change);
    return { ...obj, [key]: change.value };
  }
  return fail('the path runs through a value that is not an object or array', change);
}

/**
 * Applies changes in order and returns the new document; never mutates `doc`, and subtrees
 * the changes do not touch keep their identity. Throws (a programmer error) on a path that
 * does not exist or an operation that does not fit.
 */
export function applyDocChanges<T>(doc: T, changes: readonly DocChange[]): T {
  let out: Json = doc;
  for (const change of changes) {
    if (change.path.length === 0) {
      if (change.op !== 'set') fail('the whole document can only be set', change);
      out = change.value;
    } else {
      out = applyAt(out, change, 0);
    }
  }
  return out as T;
}

/** The value at `path`, or undefined. */
export function valueAt(doc: unknown, path: DocPath): unknown {
  let at: unknown = doc;
  for (const key of path) {
    if (at === null || typeof at !== 'object') return undefined;
    at = (at as { [k: string]: unknown })[key as string];
  }
  return at;
}

/** A deep copy of a JSON value (what flow node data and change values hold). */
export function cloneJson<T>(value: T): T {
  return value === undefined ? value : (JSON.parse(JSON.stringify(value)) as T);
}
