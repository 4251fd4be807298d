import { describe, expect, it } from 'vitest';
import { validatePoseGraph } from '../../../src/core/posegraph/index.ts';
import { deriveEntries, deriveTransaction } from '../../../src/editor/posegraph/derive-edit.ts';
import { applyGraphChanges } from '../../../src/editor/posegraph/graph-change.ts';
import { defaultGraph, makeGraph, registry, skeleton } from './fixtures.ts';

describe('deriveTransaction', () => {
  it('derives a valid, laid-out graph from the choreographers of the default graph in one transaction', () => {
    const graph = { ...defaultGraph(), layout: { gaze: { x: 0, y: 0, mute: true }, blend1: { x: 0, y: 0, solo: true } } } as ReturnType<typeof defaultGraph>;
    const result = deriveTransaction(graph, registry, skeleton);
    if (!result.ok) throw new Error(result.reason);
    expect(result.transaction.label).toBe('Derive graph');
    expect(result.transaction.changes.map((c) => c.path.join('.'))).toEqual(['params', 'nodes', 'edges', 'layout']);
    const after = applyGraphChanges(graph, result.transaction.changes);
    const choreographers = after.nodes.filter((n) => n.type === 'choreographer').map((n) => n.id).sort();
    expect(choreographers).toEqual(['gaze', 'gesture', 'jump', 'locomotion', 'ragdoll', 'reach', 'sit']);
    expect(after.nodes.filter((n) => n.type === 'output')).toHaveLength(1);
    expect(validatePoseGraph({ ...after, layout: {} }, registry, skeleton).diagnostics).toEqual([]);
    expect(Object.keys(after.layout ?? {}).sort()).toEqual(after.nodes.map((n) => n.id).sort());
    const layout = after.layout as Record<string, { mute?: boolean; solo?: boolean }>;
    expect(layout.gaze.mute).toBe(true);
    expect(layout.blend1?.solo).toBeUndefined();
    expect(Object.keys(after.params).every((p) => p.startsWith('w_'))).toBe(true);
  });

  it('leaves out choreographers of unknown types and says so', () => {
    const graph = makeGraph(['loco:locomotion', 'x:nosuch', 'g:gaze', 'o:output'], ['loco>g', 'g>o']);
    expect(deriveEntries(graph, registry, skeleton).skipped).toEqual(['x']);
    const result = deriveTransaction(graph, registry, skeleton);
    expect(result.ok && result.transaction.label).toBe('Derive graph (left out: x)');
  });

  it('refuses a graph without a generator', () => {
    const result = deriveTransaction(makeGraph(['g:gaze', 'o:output'], ['g>o']), registry, skeleton);
    expect(result.ok).toBe(false);
  });
});
