/**
 * Top-down layout of a tree for the canvas: @dagrejs/dagre with rankdir TB (each parent's
 * rank above its children's), with order constraints that keep siblings left to right in
 * document order. Should dagre's ordering still swap two siblings, the x positions fall back
 * to a plain tidy layout (each subtree as wide as its children side by side) on dagre's
 * ranks, so sibling order always holds. Positions are top-left corners, as React Flow wants.
 */
import { graphlib, layout } from '@dagrejs/dagre';

/** One box to place: its size, its parent's id (null for a root) and its index among its siblings. */
export interface LayoutItem {
  readonly id: string;
  readonly width: number;
  readonly height: number;
  readonly parent: string | null;
  readonly index: number;
}

/** Spacing in flow units. */
export interface TreeLayoutOptions {
  /** Horizontal gap between neighbouring boxes. Default 28. */
  readonly nodeGap: number;
  /** Vertical gap between ranks. Default 56. */
  readonly rankGap: number;
}

export const DEFAULT_TREE_LAYOUT: TreeLayoutOptions = { nodeGap: 28, rankGap: 56 };

/** Top-left corners by id. */
export type LayoutPositions = { [id: string]: { x: number; y: number } };

function childrenOf(items: readonly LayoutItem[]): Map<string | null, LayoutItem[]> {
  const out = new Map<string | null, LayoutItem[]>();
  for (const it of items) {
    const list = out.get(it.parent) ?? [];
    list.push(it);
    out.set(it.parent, list);
  }
  for (const list of out.values()) list.sort((a, b) => a.index - b.index);
  return out;
}

/** Box centres from dagre. */
function dagreCentres(items: readonly LayoutItem[], kids: Map<string | null, LayoutItem[]>, opts: TreeLayoutOptions): Map<string, { x: number; y: number }> {
  const g = new graphlib.Graph();
  g.setGraph({ rankdir: 'TB', nodesep: opts.nodeGap, ranksep: opts.rankGap, marginx: 0, marginy: 0, rankalign: 'top' });
  g.setDefaultEdgeLabel(() => ({}));
  for (const it of items) g.setNode(it.id, { width: it.width, height: it.height });
  const constraints: { left: string; right: string }[] = [];
  for (const it of items) if (it.parent !== null) g.setEdge(it.parent, it.id);
  for (const list of kids.values()) for (let k = 1; k < list.length; k++) constraints.push({ left: list[k - 1].id, right: list[k].id });
  layout(g, { constraints });
  const out = new Map<string, { x: number; y: number }>();
  for (const it of items) {
    const n = g.node(it.id) as { x: number; y: number };
    out.set(it.id, { x: n.x, y: n.y });
  }
  return out;
}

/** Whether every parent's children run left to right in index order. */
function keepsSiblingOrder(kids: Map<string | null, LayoutItem[]>, centres: Map<string, { x: number; y: number }>): boolean {
  for (const [parent, list] of kids) {
    if (parent === null) continue;
    for (let k = 1; k < list.length; k++) {
      if ((centres.get(list[k - 1].id)?.x ?? 0) >= (centres.get(list[k].id)?.x ?? 0)) return false;
    }
  }
  return true;
}

/**
 * Tidy x centres (the fallback): each subtree gets the width of its children side by side,
 * a parent is centred above them; siblings never overlap and keep their order.
 */
export function tidyCentresX(items: readonly LayoutItem[], gap: number = DEFAULT_TREE_LAYOUT.nodeGap): Map<string, number> {
  return tidyX(childrenOf(items), gap);
}

function tidyX(kids: Map<string | null, LayoutItem[]>, gap: number): Map<string, number> {
  const width = new Map<string, number>();
  const measure = (it: LayoutItem): number => {
    const list = kids.get(it.id) ?? [];
    let sum = 0;
    for (let k = 0; k < list.length; k++) sum += measure(list[k]) + (k > 0 ? gap : 0);
    const w = Math.max(it.width, sum);
    width.set(it.id, w);
    return w;
  };
  const out = new Map<string, number>();
  const place = (it: LayoutItem, left: number): void => {
    const w = width.get(it.id) as number;
    out.set(it.id, left + w / 2);
    const list = kids.get(it.id) ?? [];
    let sum = 0;
    for (let k = 0; k < list.length; k++) sum += (width.get(list[k].id) as number) + (k > 0 ? gap : 0);
    let x = left + (w - sum) / 2;
    for (const c of list) {
      place(c, x);
      x += (width.get(c.id) as number) + gap;
    }
  };
  let left = 0;
  for (const root of kids.get(null) ?? []) {
    const w = measure(root);
    place(root, left);
    left += w + gap;
  }
  return out;
}

/**
 * Lays out a forest top-down. Every item's parent must be an item (or null); ids unique.
 * Returns top-left corners; the layout's left and top edges are at 0.
 */
export function layoutTree(items: readonly LayoutItem[], options: Partial<TreeLayoutOptions> = {}): LayoutPositions {
  const opts = { ...DEFAULT_TREE_LAYOUT, ...options };
  if (items.length === 0) return {};
  const kids = childrenOf(items);
  const centres = dagreCentres(items, kids, opts);
  if (!keepsSiblingOrder(kids, centres)) {
    const xs = tidyX(kids, opts.nodeGap);
    for (const it of items) (centres.get(it.id) as { x: number }).x = xs.get(it.id) ?? 0;
  }
  let minX = Infinity, minY = Infinity;
  for (const it of items) {
    const c = centres.get(it.id) as { x: number; y: number };
    minX = Math.min(minX, c.x - it.width / 2);
    minY = Math.min(minY, c.y - it.height / 2);
  }
  const out: LayoutPositions = {};
  for (const it of items) {
    const c = centres.get(it.id) as { x: number; y: number };
    out[it.id] = { x: c.x - it.width / 2 - minX, y: c.y - it.height / 2 - minY };
  }
  return out;
}
