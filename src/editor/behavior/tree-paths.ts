/**
 * Addresses of nodes inside a behavior tree document. A node is named three ways:
 * - a `NodePath`, the child indices from the root (`[]` is the root, `[2, 0]` its third
 *   child's first child);
 * - a node key, the same as a string, `'root'`, `'root/2/0'`: the React Flow node id, and
 *   the instance path the tree runner writes into the status log (outside subtree callees);
 * - a document path, the JSON path of the node in the tree document,
 *   `['root', 'children', 2, 'children', 0]`, which change objects and diagnostics use.
 */
import type { TreeNodeDef } from '../../behavior/tree/index.ts';

/** Child indices from the root; `[]` is the root. */
export type NodePath = readonly number[];

/** A JSON path into a document. */
export type DocPath = readonly (string | number)[];

/** The node key of a path: `'root'`, `'root/2/0'`. */
export function nodeKey(path: NodePath): string {
  return path.length === 0 ? 'root' : `root/${path.join('/')}`;
}

/** The path of a node key, or null when `key` is not one. */
export function parseNodeKey(key: string): number[] | null {
  const parts = key.split('/');
  if (parts[0] !== 'root') return null;
  const out: number[] = [];
  for (let i = 1; i < parts.length; i++) {
    if (!/^(0|[1-9][0-9]*)$/.test(parts[i])) return null;
    out.push(Number(parts[i]));
  }
  return out;
}

/** The key of a node's parent, or null for the root (or a string that is not a key). */
export function parentKey(key: string): string | null {
  const at = key.lastIndexOf('/');
  return at < 0 ? null : key.slice(0, at);
}

/** The document path of a node: `['root', 'children', i, ...]`. */
export function nodeDocPath(path: NodePath): (string | number)[] {
  const out: (string | number)[] = ['root'];
  for (let i = 0; i < path.length; i++) out.push('children', path[i]);
  return out;
}

/**
 * Splits a document path into the node it lies in and the rest below that node:
 * `['root', 'children', 1, 'args', 'duration']` gives `{ node: [1], rest: ['args', 'duration'] }`.
 * Null when the path does not start at the root.
 */
export function splitDocPath(path: DocPath): { node: number[]; rest: (string | number)[] } | null {
  if (path[0] !== 'root') return null;
  const node: number[] = [];
  let i = 1;
  while (i + 1 < path.length && path[i] === 'children' && typeof path[i + 1] === 'number') {
    node.push(path[i + 1] as number);
    i += 2;
  }
  return { node, rest: path.slice(i) };
}

/** The node at `path`, or undefined when there is none. */
export function nodeAt(tree: { readonly root: TreeNodeDef }, path: NodePath): TreeNodeDef | undefined {
  let node: TreeNodeDef | undefined = tree.root;
  for (let i = 0; i < path.length && node !== undefined; i++) node = node.children?.[path[i]];
  return node;
}

/** Whether `a` is `b` or one of its ancestors. */
export function isPrefixPath(a: NodePath, b: NodePath): boolean {
  if (a.length > b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** Whether two paths name the same node. */
export function samePath(a: NodePath, b: NodePath): boolean {
  return a.length === b.length && isPrefixPath(a, b);
}

/** Calls `visit` for every node, depth first in document order (parents before children). */
export function walkTree(root: TreeNodeDef, visit: (node: TreeNodeDef, path: number[]) => void): void {
  const step = (node: TreeNodeDef, path: number[]): void => {
    visit(node, path);
    const kids = node.children ?? [];
    for (let k = 0; k < kids.length; k++) step(kids[k], [...path, k]);
  };
  step(root, []);
}
