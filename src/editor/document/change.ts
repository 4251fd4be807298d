/**
 * Change objects: one edit of a JSON document as plain data, applied by a pure function.
 * `set` writes an object key or an array element, `insert` and `remove` add or take out an
 * array element. Applying a change copies only the containers along its path: every subtree
 * it does not touch keeps its identity, so React can memo on it. Nothing is ever mutated.
 *
 * `value` is what a change writes (a `set` whose value is `undefined` deletes an object key);
 * `previous` is what it overwrote or removed (`undefined`: the key was absent). `applyChange`
 * ignores `previous`; `completeChange` fills it in from the document, and `invertChange`
 * needs a completed change. A path that does not exist, an index out of range or a key of the
 * wrong kind is a programmer error and throws (`[editor] ...`).
 */

/** One step of a path: an object key (string) or an array index (number). */
export type PathKey = string | number;
/** A path into the document, from its root. */
export type DocPath = readonly PathKey[];
/** What a change does. */
export type ChangeOp = 'set' | 'insert' | 'remove';

/** One edit of a document. */
export interface Change {
  readonly op: ChangeOp;
  /** `set`: the key or index written; `insert`/`remove`: the array index (insert: 0 to length). */
  readonly path: DocPath;
  /** What `set` writes (`undefined` deletes the key) or `insert` inserts. */
  readonly value?: unknown;
  /** What `set` overwrote (`undefined`: absent) or `remove` took out; filled by completeChange. */
  readonly previous?: unknown;
}

type JsonContainer = { readonly [key: string]: unknown } | readonly unknown[];

const isContainer = (v: unknown): v is JsonContainer => typeof v === 'object' && v !== null;

function fail(path: DocPath, why: string): never {
  throw new Error(`[editor] change at ${JSON.stringify(path)}: ${why}`);
}

/** The child of a container at `key`, checking the key's kind. `undefined` when absent. */
function childOf(container: JsonContainer, key: PathKey, path: DocPath): unknown {
  if (Array.isArray(container)) {
    if (typeof key !== 'number' || !Number.isInteger(key)) fail(path, `"${key}" indexes an array; use an integer`);
    return container[key];
  }
  if (typeof key !== 'string') fail(path, `${key} names a key of an object; use a string`);
  return Object.hasOwn(container, key) ? (container as Record<string, unknown>)[key] : undefined;
}

/** The value at `path`, or `undefined` when any step of it is missing. */
export function valueAt(doc: unknown, path: DocPath): unknown {
  let node = doc;
  for (let i = 0; i < path.length; i++) {
    if (!isContainer(node)) return undefined;
    const key = path[i];
    if (Array.isArray(node) ? typeof key !== 'number' : typeof key !== 'string') return undefined;
    node = Array.isArray(node) ? node[key as number] : Object.hasOwn(node, key) ? (node as Record<string, unknown>)[key as string] : undefined;
  }
  return node;
}

/** A copy of `container` with `key` set to `value` (an object key keeps its position). */
function withChild(container: JsonContainer, key: PathKey, value: unknown): JsonContainer {
  if (Array.isArray(container)) {
    const out = container.slice();
    out[key as number] = value;
    return out;
  }
  // a computed key defines an own property, so even "__proto__" stays data
  return { ...container, [key]: value };
}

/** A copy of the object without `key`. */
function withoutKey(container: { readonly [key: string]: unknown }, key: string): JsonContainer {
  return Object.fromEntries(Object.entries(container).filter(([k]) => k !== key));
}

/** The change's own step, on the container that holds its target. */
function applyLeaf(container: JsonContainer, change: Change): JsonContainer {
  const { op, path } = change;
  const key = path[path.length - 1];
  const current = childOf(container, key, path);
  if (Array.isArray(container)) {
    const index = key as number;
    const limit = op === 'insert' ? container.length : container.length - 1;
    if (index < 0 || index > limit) fail(path, `index ${index} is outside 0..${limit}`);
    if (op === 'remove') return container.filter((_, i) => i !== index);
    if (change.value === undefined) fail(path, 'an array element cannot be undefined');
    if (op === 'insert') return [...container.slice(0, index), change.value, ...container.slice(index)];
    return Object.is(current, change.value) ? container : withChild(container, index, change.value);
  }
  if (op !== 'set') fail(path, `${op} works on arrays; this is an object`);
  const record = container as { readonly [key: string]: unknown };
  if (change.value === undefined) return Object.hasOwn(record, key) ? withoutKey(record, key as string) : container;
  return Object.hasOwn(record, key) && Object.is(current, change.value) ? container : withChild(container, key, change.value);
}

/** Rebuilds the containers from `node` (at depth `depth`) down to the change's target. */
function applyAt(node: unknown, change: Change, depth: number): unknown {
  const { path } = change;
  if (!isContainer(node)) fail(path, `${JSON.stringify(path.slice(0, depth))} is not an object or array`);
  if (depth === path.length - 1) return applyLeaf(node, change);
  const key = path[depth];
  const child = childOf(node, key, path);
  if (child === undefined) fail(path, `${JSON.stringify(path.slice(0, depth + 1))} does not exist`);
  const next = applyAt(child, change, depth + 1);
  return next === child ? node : withChild(node, key, next);
}

/**
 * Applies one change and returns the new document; `doc` is not touched, and containers off
 * the change's path are shared with it. A change that writes what is already there returns
 * `doc` itself. An empty path `set` replaces the whole document.
 */
export function applyChange(doc: unknown, change: Change): unknown {
  if (change.path.length === 0) {
    if (change.op !== 'set') fail(change.path, `${change.op} needs an array index`);
    return change.value;
  }
  return applyAt(doc, change, 0);
}

/** The change with `previous` read from the document it is about to be applied to. */
export function completeChange(doc: unknown, change: Change): Change {
  if (change.op === 'insert') return { op: 'insert', path: change.path, value: change.value };
  const previous = valueAt(doc, change.path);
  return change.op === 'set'
    ? { op: 'set', path: change.path, value: change.value, previous }
    : { op: 'remove', path: change.path, previous };
}

/** The change that undoes a completed change (see completeChange). */
export function invertChange(change: Change): Change {
  switch (change.op) {
    case 'set': return { op: 'set', path: change.path, value: change.previous, previous: change.value };
    case 'insert': return { op: 'remove', path: change.path, previous: change.value };
    case 'remove':
      if (change.previous === undefined) fail(change.path, 'a remove without its previous value cannot be inverted (use completeChange)');
      return { op: 'insert', path: change.path, value: change.previous };
  }
}
