/**
 * Structural edits of a behavior tree as change objects relative to the tree document: add
 * a child from the palette, delete a subtree, move a child among its siblings, reparent a
 * node onto another composite. Refusals (a leaf as a parent, a decorator that already has a
 * child, a move into the node's own subtree, moving the root) come back as results with an
 * `editor/connection-refused` diagnostic, never as throws. A weighted composite's literal
 * `weights` list (one weight per child) follows its children: a new child gets weight 1, a
 * removed or moved child takes its weight along.
 */
import type { NodeTypeRegistry, NodeTypeSpec, TreeNodeDef } from '../../behavior/tree/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import { cloneJson, type DocChange } from './doc-change.ts';
import { nodeName, type EditRefused, type TreeDocument } from './tree-document.ts';
import { isPrefixPath, nodeAt, nodeDocPath, samePath, type NodePath } from './tree-paths.ts';

/** An accepted edit: the changes, a label for undo, and the node to select afterwards. */
export interface EditAccepted {
  readonly ok: true;
  readonly changes: DocChange[];
  readonly label: string;
  readonly select?: number[];
}

/** The result of an edit. */
export type EditResult = EditAccepted | EditRefused;

function refuse(reason: string, path: NodePath): EditRefused {
  return { ok: false, reason, diagnostic: diagnostic('editor/connection-refused', nodeDocPath(path), reason) };
}

/** Why `parent` cannot take one more child, or null when it can. */
export function childRefusal(parent: TreeNodeDef, registry: NodeTypeRegistry): string | null {
  const spec = registry[parent.type];
  if (spec === undefined) return `${nodeName(parent)} has an unknown node type and takes no children`;
  if (spec.category === 'leaf') return `${nodeName(parent)} is a leaf (${parent.type}) and takes no children`;
  if (spec.category === 'decorator' && (parent.children?.length ?? 0) >= 1) {
    return `${nodeName(parent)} is a decorator (${parent.type}) and already has its one child`;
  }
  return null;
}

/** The weights list of a weighted composite when it is a literal list with one weight per child. */
function syncedWeights(node: TreeNodeDef): number[] | null {
  const w = node.args?.weights;
  const n = node.children?.length ?? 0;
  return Array.isArray(w) && w.length === n && w.every((x) => typeof x === 'number') ? (w as number[]) : null;
}

/** Changes that insert `child` as child `index` of the node at `parent` (as it is in the document now). */
function insertChild(parentNode: TreeNodeDef, parent: NodePath, index: number, child: TreeNodeDef): DocChange[] {
  const at = nodeDocPath(parent);
  const out: DocChange[] = parentNode.children === undefined
    ? [{ op: 'set', path: [...at, 'children'], value: [child] }]
    : [{ op: 'insert', path: [...at, 'children', index], value: child }];
  if (syncedWeights(parentNode) !== null) out.push({ op: 'insert', path: [...at, 'args', 'weights', index], value: 1 });
  return out;
}

/** Changes that remove child `index` of the node at `parent`, and the weight it took along (null when none). */
function removeChild(parentNode: TreeNodeDef, parent: NodePath, index: number): { changes: DocChange[]; weight: number | null } {
  const at = nodeDocPath(parent);
  const changes: DocChange[] = [{ op: 'remove', path: [...at, 'children', index], previous: parentNode.children?.[index] }];
  const w = syncedWeights(parentNode);
  if (w !== null) changes.push({ op: 'remove', path: [...at, 'args', 'weights', index], previous: w[index] });
  return { changes, weight: w === null ? null : w[index] };
}

/** A required number port's starting value: 1 within its bounds. */
function startNumber(min: number | undefined, max: number | undefined): number {
  let v = 1;
  if (min !== undefined && v < min) v = min;
  if (max !== undefined && v > max) v = max;
  return v;
}

/** A fresh node of a palette type: required enum and number ports filled with a first value. */
export function newNode(spec: NodeTypeSpec): TreeNodeDef {
  const args: { [k: string]: number | string } = {};
  for (const [name, port] of Object.entries(spec.ports)) {
    if (port.required !== true) continue;
    if (port.type === 'enum' && port.values !== undefined && port.values.length > 0) args[name] = port.values[0];
    else if (port.type === 'number') args[name] = startNumber(port.min, port.max);
  }
  return Object.keys(args).length > 0 ? { type: spec.type, args } : { type: spec.type };
}

/**
 * Adds a new node of `type` as child `index` (default: last) of the node at `parent`.
 * Refused for a leaf or full decorator parent and an unknown type.
 */
export function addChild(tree: TreeDocument, registry: NodeTypeRegistry, parent: NodePath, type: string, index?: number): EditResult {
  const parentNode = nodeAt(tree, parent);
  if (parentNode === undefined) return refuse('no such node', parent);
  const spec = registry[type];
  if (spec === undefined) return refuse(`unknown node type ${JSON.stringify(type)}`, parent);
  const why = childRefusal(parentNode, registry);
  if (why !== null) return refuse(why, parent);
  const n = parentNode.children?.length ?? 0;
  const at = index === undefined ? n : Math.max(0, Math.min(n, index));
  return { ok: true, changes: insertChild(parentNode, parent, at, newNode(spec)), label: `Add ${type}`, select: [...parent, at] };
}

/** Deletes the node at `path` and everything below it. The root cannot be deleted. */
export function removeSubtree(tree: TreeDocument, path: NodePath): EditResult {
  if (path.length === 0) return refuse('the root cannot be deleted (replace its children instead)', path);
  const node = nodeAt(tree, path);
  if (node === undefined) return refuse('no such node', path);
  const parent = path.slice(0, -1);
  const { changes } = removeChild(nodeAt(tree, parent) as TreeNodeDef, parent, path[path.length - 1]);
  return { ok: true, changes, label: `Delete ${nodeName(node)}`, select: parent };
}

/** Moves child `from` of the node at `parent` to index `to` among its siblings. */
export function moveChild(tree: TreeDocument, parent: NodePath, from: number, to: number): EditResult {
  const parentNode = nodeAt(tree, parent);
  const kids = parentNode?.children ?? [];
  if (parentNode === undefined || from < 0 || from >= kids.length) return refuse('no such child', parent);
  const target = Math.max(0, Math.min(kids.length - 1, to));
  if (target === from) return refuse('the node is already there', [...parent, from]);
  const at = nodeDocPath(parent);
  const { changes, weight } = removeChild(parentNode, parent, from);
  changes.push({ op: 'insert', path: [...at, 'children', target], value: kids[from] });
  if (weight !== null) changes.push({ op: 'insert', path: [...at, 'args', 'weights', target], value: weight });
  const verb = target < from ? 'left' : 'right';
  return { ok: true, changes, label: `Move ${nodeName(kids[from])} ${verb}`, select: [...parent, target] };
}

/** Moves the node at `path` by `delta` places among its siblings (the up / down buttons). */
export function shiftAmongSiblings(tree: TreeDocument, path: NodePath, delta: number): EditResult {
  if (path.length === 0) return refuse('the root has no siblings', path);
  const i = path[path.length - 1];
  const n = nodeAt(tree, path.slice(0, -1))?.children?.length ?? 0;
  if (i + delta < 0 || i + delta >= n) return refuse(delta < 0 ? 'already the first child' : 'already the last child', path);
  return moveChild(tree, path.slice(0, -1), i, i + delta);
}

/** Why the node at `path` cannot move under the node at `parent`, or null when it can. */
export function reparentRefusal(tree: TreeDocument, registry: NodeTypeRegistry, path: NodePath, parent: NodePath): string | null {
  if (path.length === 0) return 'the root cannot be moved';
  if (nodeAt(tree, path) === undefined) return 'no such node';
  const target = nodeAt(tree, parent);
  if (target === undefined) return 'no such parent';
  if (isPrefixPath(path, parent)) return `${nodeName(target)} is inside the moved subtree; a node cannot move into its own subtree`;
  if (samePath(path.slice(0, -1), parent)) return null;
  return childRefusal(target, registry);
}

/** The parent path `parent` once the node at `removed` is gone (later siblings shift left). */
function afterRemoval(parent: NodePath, removed: NodePath): number[] {
  const out = [...parent];
  const depth = removed.length - 1;
  if (out.length > depth && isPrefixPath(removed.slice(0, -1), out) && out[depth] > removed[depth]) out[depth] -= 1;
  return out;
}

/**
 * Moves the node at `path` (with its subtree) to be child `index` (default: last) of the
 * node at `parent`. Under its own parent this is a move among siblings. Refused: the root,
 * a leaf or full decorator as the new parent, a parent inside the moved subtree.
 */
export function reparent(tree: TreeDocument, registry: NodeTypeRegistry, path: NodePath, parent: NodePath, index?: number): EditResult {
  const why = reparentRefusal(tree, registry, path, parent);
  if (why !== null) return refuse(why, path);
  const oldParent = path.slice(0, -1);
  const from = path[path.length - 1];
  const node = nodeAt(tree, path) as TreeNodeDef;
  const targetNode = nodeAt(tree, parent) as TreeNodeDef;
  if (samePath(oldParent, parent)) {
    const n = targetNode.children?.length ?? 0;
    return moveChild(tree, parent, from, index === undefined ? n - 1 : index);
  }
  const { changes } = removeChild(nodeAt(tree, oldParent) as TreeNodeDef, oldParent, from);
  const newParent = afterRemoval(parent, path);
  const n = targetNode.children?.length ?? 0;
  const at = index === undefined ? n : Math.max(0, Math.min(n, index));
  changes.push(...insertChild(targetNode, newParent, at, node));
  return { ok: true, changes, label: `Move ${nodeName(node)} under ${nodeName(targetNode)}`, select: [...newParent, at] };
}

/**
 * Sets argument `port` of the node at `path` to `value` (a literal or a `"$name"`); undefined
 * clears it. The value is not checked here: validation reports a bad one on the node.
 */
export function setArg(tree: TreeDocument, path: NodePath, port: string, value: unknown): EditResult {
  const node = nodeAt(tree, path);
  if (node === undefined) return refuse('no such node', path);
  const at = nodeDocPath(path);
  const label = `Set ${port} of ${nodeName(node)}`;
  if (value === undefined) {
    if (node.args?.[port] === undefined) return refuse(`${port} is not set`, path);
    const rest = { ...node.args };
    delete rest[port];
    return { ok: true, changes: [{ op: 'set', path: [...at, 'args'], value: rest, previous: node.args }], label: `Clear ${port} of ${nodeName(node)}` };
  }
  const v = cloneJson(value);
  if (node.args === undefined) return { ok: true, changes: [{ op: 'set', path: [...at, 'args'], value: { [port]: v } }], label };
  const previous = node.args[port];
  return { ok: true, changes: [{ op: 'set', path: [...at, 'args', port], value: v, ...(previous !== undefined ? { previous } : {}) }], label };
}

/** Sets (or, undefined or empty, clears) the optional id of the node at `path`. */
export function setNodeId(tree: TreeDocument, path: NodePath, id: string | undefined): EditResult {
  const node = nodeAt(tree, path);
  if (node === undefined) return refuse('no such node', path);
  const next = id === undefined || id === '' ? undefined : id;
  if (node.id === next) return refuse('the id is unchanged', path);
  const value: TreeNodeDef = {
    type: node.type,
    ...(next !== undefined ? { id: next } : {}),
    ...(node.args !== undefined ? { args: node.args } : {}),
    ...(node.children !== undefined ? { children: node.children } : {}),
  };
  const at = nodeDocPath(path);
  return { ok: true, changes: [{ op: 'set', path: at, value, previous: node }], label: `Rename ${nodeName(node)}` };
}
