/**
 * Drops decided from boxes: onto another node a reparent at the x-place among its children,
 * sideways a move among siblings, onto the node's own subtree or back in place nothing.
 */
import { describe, expect, it } from 'vitest';
import { decideNodeDrop, insertIndexByX, nodeUnderPoint, paletteDropIndex, type FlowBox } from '../../../src/editor/behavior/drop-target.ts';

const box = (id: string, x: number, y: number): FlowBox => ({ id, x, y, width: 100, height: 50 });
// root at the top; three children on the second rank; two grandchildren under root/1
const boxes: FlowBox[] = [
  box('header', 150, -100), box('root', 150, 0), box('root/0', 0, 100), box('root/1', 150, 100), box('root/2', 300, 100),
  box('root/1/0', 100, 200), box('root/1/1', 220, 200),
];

describe('drops on the canvas', () => {
  it('finds the tree node under a point, never the header', () => {
    expect(nodeUnderPoint(boxes, 160, 120)).toBe('root/1');
    expect(nodeUnderPoint(boxes, 160, -80)).toBeNull();
    expect(nodeUnderPoint(boxes, 160, 120, (id) => id === 'root/1')).toBeNull();
  });

  it('reparents onto another node at the place its x gives among that node\'s children', () => {
    expect(decideNodeDrop('root/0', box('root/0', 160, 110), boxes)).toEqual({ kind: 'reparent', path: [0], parent: [1], index: 1 });
    expect(decideNodeDrop('root/0', box('root/0', 330, 110), boxes)).toEqual({ kind: 'reparent', path: [0], parent: [2], index: 0 });
  });

  it('moves among siblings when dropped beside them or on its own parent, and does nothing in place', () => {
    expect(decideNodeDrop('root/0', box('root/0', 420, 100), boxes)).toEqual({ kind: 'move', parent: [], from: 0, to: 2 });
    expect(decideNodeDrop('root/2', box('root/2', 150, 10), boxes)).toEqual({ kind: 'move', parent: [], from: 2, to: 1 });
    expect(decideNodeDrop('root/1/1', box('root/1/1', 0, 200), boxes)).toEqual({ kind: 'move', parent: [1], from: 1, to: 0 });
    expect(decideNodeDrop('root/2', box('root/2', 310, 100), boxes)).toEqual({ kind: 'none' });
  });

  it('never drops a node into its own subtree, and never moves the root', () => {
    // over its own children: they are skipped, and its place among its siblings is unchanged
    expect(decideNodeDrop('root/1', box('root/1', 110, 200), boxes)).toEqual({ kind: 'none' });
    expect(decideNodeDrop('root/1', box('root/1', 210, 205), boxes)).toEqual({ kind: 'none' });
    expect(decideNodeDrop('root', box('root', 0, 100), boxes)).toEqual({ kind: 'none' });
  });

  it('places a palette drop among the target\'s children by x', () => {
    expect(paletteDropIndex(boxes, [1], 0)).toBe(0);
    expect(paletteDropIndex(boxes, 'root/1', 230)).toBe(1);
    expect(paletteDropIndex(boxes, [], 1000)).toBe(3);
    expect(insertIndexByX([], 5)).toBe(0);
  });
});
