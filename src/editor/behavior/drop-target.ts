/**
 * What a drop on the canvas means, decided from boxes alone (no DOM): a tree node dragged
 * onto another node is a reparent under it, at the place among its children that the drop's
 * x gives; dragged sideways among its siblings (or onto its own parent) it is a move among
 * them; a palette entry dropped on a node is a new child there. The edit functions then
 * accept or refuse (a leaf, a full decorator, the node's own subtree).
 */
import { parentKey, parseNodeKey, type NodePath } from './tree-paths.ts';

/** A node's box on the canvas, flow units, top-left corner. */
export interface FlowBox {
  readonly id: string;
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** What a drop of a tree node does. */
export type NodeDrop =
  | { readonly kind: 'reparent'; readonly path: number[]; readonly parent: number[]; readonly index: number }
  | { readonly kind: 'move'; readonly parent: number[]; readonly from: number; readonly to: number }
  | { readonly kind: 'none' };

const centreX = (b: FlowBox): number => b.x + b.width / 2;

/** The tree node under a flow point (the last drawn when boxes overlap), skipping `skip`; null when none. */
export function nodeUnderPoint(boxes: readonly FlowBox[], x: number, y: number, skip: (id: string) => boolean = () => false): string | null {
  for (let i = boxes.length - 1; i >= 0; i--) {
    const b = boxes[i];
    if (skip(b.id) || parseNodeKey(b.id) === null) continue;
    if (x >= b.x && x <= b.x + b.width && y >= b.y && y <= b.y + b.height) return b.id;
  }
  return null;
}

/** The children boxes of node `key`, in child order. */
function childBoxes(boxes: readonly FlowBox[], key: string): FlowBox[] {
  return boxes.filter((b) => parentKey(b.id) === key)
    .sort((a, b) => (parseNodeKey(a.id)?.at(-1) ?? 0) - (parseNodeKey(b.id)?.at(-1) ?? 0));
}

/** Where among `children` (left to right) a drop at `x` goes: the number of them whose centre is left of it. */
export function insertIndexByX(children: readonly FlowBox[], x: number): number {
  let k = 0;
  for (const c of children) if (centreX(c) < x) k++;
  return k;
}

/**
 * The meaning of dropping tree node `key` with its box now at `dropped`: onto another
 * node (under the box's centre, not in its own subtree) a reparent; otherwise a move among
 * its siblings by x, or nothing when its place does not change.
 */
export function decideNodeDrop(key: string, dropped: FlowBox, boxes: readonly FlowBox[]): NodeDrop {
  const path = parseNodeKey(key);
  const parent = parentKey(key);
  if (path === null || parent === null) return { kind: 'none' };
  const inside = (id: string): boolean => id === key || id.startsWith(`${key}/`);
  const cx = centreX(dropped);
  const target = nodeUnderPoint(boxes, cx, dropped.y + dropped.height / 2, inside);
  if (target !== null && target !== parent) {
    return { kind: 'reparent', path, parent: parseNodeKey(target) as number[], index: insertIndexByX(childBoxes(boxes, target), cx) };
  }
  const siblings = childBoxes(boxes, parent).filter((b) => b.id !== key);
  const from = path[path.length - 1];
  const to = insertIndexByX(siblings, cx);
  return to === from ? { kind: 'none' } : { kind: 'move', parent: path.slice(0, -1), from, to };
}

/** The child index a palette drop at (x, y) gets under `parent` (its children's boxes decide). */
export function paletteDropIndex(boxes: readonly FlowBox[], parent: NodePath | string, x: number): number {
  const key = typeof parent === 'string' ? parent : parent.length === 0 ? 'root' : `root/${parent.join('/')}`;
  return insertIndexByX(childBoxes(boxes, key), x);
}
