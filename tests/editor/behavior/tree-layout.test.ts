/**
 * The top-down layout: dagre with rankdir TB puts every parent above its children and keeps
 * siblings left to right in document order without overlap, for every library tree and for
 * trees built to tempt dagre into reordering; the tidy fallback keeps the same rules.
 */
import { describe, expect, it } from 'vitest';
import type { TreeNodeDef } from '../../../src/behavior/tree/index.ts';
import { HEADER_ID, type BehaviorFlow } from '../../../src/editor/behavior/flow-types.ts';
import { NODE_WIDTH, treeToFlow } from '../../../src/editor/behavior/tree-to-flow.ts';
import { layoutTree, tidyCentresX, type LayoutItem } from '../../../src/editor/behavior/tree-layout.ts';
import { LIBRARY_TREES, makeTree, registry } from './fixtures.ts';

/** The rule violations of a laid-out flow (empty when it is top-down with siblings in order). */
function layoutProblems(flow: BehaviorFlow): string[] {
  const out: string[] = [];
  const box = new Map(flow.nodes.map((n) => [n.id, n]));
  const height = (id: string): number => {
    const n = box.get(id);
    if (n === undefined) return 0;
    return n.type === 'behaviorNode' ? 46 + 18 * n.data.summary.rows.length + (n.data.diagnostics.length > 0 ? 18 : 0) : 0;
  };
  for (const e of flow.edges) {
    const p = box.get(e.source), c = box.get(e.target);
    if (p === undefined || c === undefined) { out.push(`dangling edge ${e.id}`); continue; }
    if (!(c.position.y >= p.position.y + (e.source === HEADER_ID ? 1 : height(e.source)))) out.push(`${e.target} is not below ${e.source}`);
  }
  const bySource = new Map<string, { index: number; id: string }[]>();
  for (const e of flow.edges) bySource.set(e.source, [...(bySource.get(e.source) ?? []), { index: e.data?.index ?? 0, id: e.target }]);
  for (const [parent, kids] of bySource) {
    kids.sort((a, b) => a.index - b.index);
    for (let k = 1; k < kids.length; k++) {
      const l = box.get(kids[k - 1].id), r = box.get(kids[k].id);
      if (l !== undefined && r !== undefined && !(l.position.x + NODE_WIDTH <= r.position.x)) out.push(`children ${k - 1} and ${k} of ${parent} are out of order or overlap`);
    }
  }
  return out;
}

const fan = (n: number, depth: number): TreeNodeDef => (depth === 0
  ? { type: 'wait', args: { duration: 1 } }
  : { type: 'sequence', children: Array.from({ length: n }, (_, k) => (k % 2 === 0 ? fan(n, depth - 1) : { type: 'say', args: { text: 'x'.repeat(k) } })) });

describe('top-down layout', () => {
  for (const { file, doc } of LIBRARY_TREES) {
    it(`puts parents above children and siblings in order for trees/${file}`, () => {
      const flow = treeToFlow(doc, registry);
      expect(layoutProblems(flow)).toEqual([]);
      const header = flow.nodes.find((n) => n.id === HEADER_ID);
      expect(header?.position.y).toBe(0);
    });
  }

  it('keeps order in wide and deep trees with uneven subtrees', () => {
    for (const [n, depth] of [[5, 2], [3, 4], [7, 1]]) {
      expect(layoutProblems(treeToFlow(makeTree(fan(n, depth)), registry)), `${n}x${depth}`).toEqual([]);
    }
  });

  it('orders siblings by index, not by the order the items come in, and starts at the origin', () => {
    const items: LayoutItem[] = [
      { id: 'r', width: 100, height: 40, parent: null, index: 0 },
      ...[0, 1, 2, 3].map((k) => ({ id: `c${k}`, width: 60 + 20 * k, height: 30 + 10 * k, parent: 'r', index: 3 - k })),
    ];
    const at = layoutTree(items);
    const xs = ['c3', 'c2', 'c1', 'c0'].map((id) => at[id].x);
    expect([...xs].sort((a, b) => a - b)).toEqual(xs);
    expect(Math.min(...Object.values(at).map((p) => p.x))).toBe(0);
    expect(at.r.y).toBe(0);
    expect(Object.keys(layoutTree([]))).toEqual([]);
  });

  it('the tidy fallback centres parents over children that keep their order without overlap', () => {
    const items: LayoutItem[] = [
      { id: 'r', width: 100, height: 40, parent: null, index: 0 },
      { id: 'a', width: 80, height: 40, parent: 'r', index: 1 },
      { id: 'b', width: 120, height: 40, parent: 'r', index: 0 },
      { id: 'a1', width: 90, height: 40, parent: 'a', index: 0 },
      { id: 'a2', width: 90, height: 40, parent: 'a', index: 1 },
    ];
    const x = tidyCentresX(items, 10);
    expect((x.get('b') as number) + 60 + 10).toBeLessThanOrEqual((x.get('a1') as number) - 45);
    expect((x.get('a1') as number) + 45 + 10).toBeLessThanOrEqual((x.get('a2') as number) - 45);
    expect(x.get('a')).toBeCloseTo(((x.get('a1') as number) + (x.get('a2') as number)) / 2, 9);
    // the root is centred over the whole span of its children's subtrees
    expect(x.get('r')).toBeCloseTo(((x.get('b') as number) - 60 + (x.get('a2') as number) + 45) / 2, 9);
  });
});
