/**
 * Edits of a pose graph as data: change objects `{ op, path, value?, previous? }` on the
 * graph document, with paths relative to the graph (the editor's host prefixes them with
 * the character type's path). The vocabulary the pose graph editor emits is deliberately
 * small, so any document model that applies the common change objects applies these:
 *
 * - `set` writes `value` at an object key (new or existing) or an existing array index;
 * - `insert` inserts `value` into an array at an index from 0 to its length;
 * - `remove` removes an array element.
 *
 * The editor never removes an object key: where a key must go (a layout entry of a deleted
 * node, the weight of an edge) it sets the parent object whole. Changes in a list apply in
 * order, each path against the document the earlier ones left (so removals from one array
 * come highest index first). `previous` is the value a `set` overwrote or a `remove` took
 * away, for hosts that invert changes without reading the document.
 */
import type { PoseGraphDef } from '../../core/posegraph/index.ts';

/** A path into the graph document: object keys and array indices. */
export type GraphChangePath = readonly (string | number)[];

/** One edit of the graph document (see the file header for the three operations). */
export interface GraphChange {
  readonly op: 'set' | 'insert' | 'remove';
  readonly path: GraphChangePath;
  /** The new value (`set`, `insert`). */
  readonly value?: unknown;
  /** What `set` overwrote (undefined when the key was new) or what `remove` took away. */
  readonly previous?: unknown;
}

/** An edit's changes and the label the host shows for it in undo history. */
export interface GraphTransaction {
  readonly label: string;
  readonly changes: readonly GraphChange[];
}

type Container = Record<string, unknown> | unknown[];

function isContainer(value: unknown): value is Container {
  return value !== null && typeof value === 'object';
}

function fail(change: GraphChange, why: string): never {
  throw new Error(`[posegraph-editor] cannot ${change.op} at ${JSON.stringify(change.path)}: ${why}`);
}

/** Applies `change` to `node` at `path[depth..]`, copying only the containers on the path. */
function applyAt(node: unknown, change: GraphChange, depth: number): unknown {
  if (!isContainer(node)) fail(change, `path[${depth - 1}] is not an object or array`);
  const key = change.path[depth];
  const last = depth === change.path.length - 1;
  if (Array.isArray(node)) {
    if (typeof key !== 'number' || !Number.isInteger(key)) fail(change, `path[${depth}] is not an array index`);
    const copy = node.slice();
    if (!last) {
      if (key < 0 || key >= node.length) fail(change, `index ${key} is out of range`);
      copy[key] = applyAt(node[key], change, depth + 1);
    } else if (change.op === 'insert') {
      if (key < 0 || key > node.length) fail(change, `index ${key} is out of range`);
      copy.splice(key, 0, change.value);
    } else {
      if (key < 0 || key >= node.length) fail(change, `index ${key} is out of range`);
      if (change.op === 'remove') copy.splice(key, 1);
      else copy[key] = change.value;
    }
    return copy;
  }
  if (typeof key !== 'string') fail(change, `path[${depth}] is not an object key`);
  if (!last) {
    if (!Object.hasOwn(node, key)) fail(change, `key ${JSON.stringify(key)} does not exist`);
    return { ...node, [key]: applyAt(node[key], change, depth + 1) };
  }
  if (change.op !== 'set') fail(change, 'insert and remove apply to arrays only');
  return { ...node, [key]: change.value };
}

/**
 * Applies changes in order and returns the new graph; `graph` is not changed, and every
 * object or array off the changed paths keeps its identity. Throws `[posegraph-editor]`
 * (a programmer error) on a path that does not fit the document.
 */
export function applyGraphChanges(graph: PoseGraphDef, changes: readonly GraphChange[]): PoseGraphDef {
  let doc: unknown = graph;
  for (const change of changes) {
    if (change.path.length === 0) fail(change, 'the path is empty');
    doc = applyAt(doc, change, 0);
  }
  return doc as PoseGraphDef;
}
