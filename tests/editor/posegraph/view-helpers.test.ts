import { describe, expect, it } from 'vitest';
import { diagnostic } from '../../../src/core/diagnostics/index.ts';
import { createDemoHistory, recordEdit, redoEdit, undoEdit } from '../../../src/editor/posegraph/demo-history.ts';
import { graphRelativeDiagnostics, mapDiagnostics, worstSeverity } from '../../../src/editor/posegraph/diagnostics-map.ts';
import { flowSelection, mergeFlowEdges, mergeFlowNodes } from '../../../src/editor/posegraph/flow-merge.ts';
import { edgeFlowId, edgeFlowIds, nodeFlowIds } from '../../../src/editor/posegraph/flow-ids.ts';
import { paletteItems, paletteSpecFromText } from '../../../src/editor/posegraph/palette.ts';
import { toFlow } from '../../../src/editor/posegraph/to-flow.ts';
import { checkWeightText } from '../../../src/editor/posegraph/weight-text.ts';
import { defaultGraph, makeGraph, registry } from './fixtures.ts';

describe('flow ids', () => {
  it('name an edge by its ends, count repeats and cannot be confused by odd node ids', () => {
    const graph = makeGraph(['a>b:blend', 'c:blend', 'a:blend', 'b>c:blend'], []);
    graph.edges = [{ from: 'a>b', to: 'c' }, { from: 'a', to: 'b>c' }, { from: 'a>b', to: 'c' }];
    expect(edgeFlowIds(graph)).toEqual([edgeFlowId('a>b', 'c'), edgeFlowId('a', 'b>c'), `${edgeFlowId('a>b', 'c')}#1`]);
    expect(new Set(edgeFlowIds(graph)).size).toBe(3);
  });

  it('give a repeated node id a distinct flow id', () => {
    const ids = nodeFlowIds(makeGraph(['a:blend', 'a:blend', 'b:blend'], []));
    expect(ids[0]).toBe('a');
    expect(ids[2]).toBe('b');
    expect(new Set(ids).size).toBe(3);
  });
});

describe('mergeFlowNodes and mergeFlowEdges', () => {
  it('keep what React Flow measured, the selection and a drag in progress across a redraw', () => {
    const graph = defaultGraph();
    const first = toFlow(graph, registry);
    const previous = first.nodes.map((n) => (n.id === 'sit'
      ? { ...n, measured: { width: 200, height: 80 }, selected: true, dragging: true, position: { x: 1, y: 2 } }
      : { ...n, measured: { width: 200, height: 76 } }));
    const redrawn = toFlow({ ...graph, params: { ...graph.params } }, registry);
    const merged = mergeFlowNodes(redrawn.nodes, previous);
    const sit = merged.find((n) => n.id === 'sit');
    expect(sit?.measured).toEqual({ width: 200, height: 80 });
    expect(sit?.selected).toBe(true);
    expect(sit?.position).toEqual({ x: 1, y: 2 });
    const gaze = merged.find((n) => n.id === 'gaze');
    expect(gaze?.selected).toBeUndefined();
    expect(gaze?.position).toEqual(redrawn.nodes.find((n) => n.id === 'gaze')?.position);
    const edges = mergeFlowEdges(redrawn.edges, first.edges.map((e, i) => (i === 2 ? { ...e, selected: true } : e)));
    expect(flowSelection(merged, edges)).toEqual({ nodes: ['sit'], edges: [2] });
  });
});

describe('diagnostics on the graph', () => {
  it('sort by what they concern and rank by severity', () => {
    const ds = [
      diagnostic('posegraph/cycle', ['nodes', 1], 'c'),
      diagnostic('posegraph/weight-ignored', ['edges', 0, 'weight'], 'w'),
      diagnostic('posegraph/missing-output', ['nodes'], 'm'),
      diagnostic('posegraph/unknown-param', ['edges', 9, 'weight'], 'out of range'),
    ];
    const t = mapDiagnostics(2, 2, ds);
    expect(t.byNode.get(1)?.map((d) => d.message)).toEqual(['c']);
    expect(t.byEdge.get(0)?.map((d) => d.message)).toEqual(['w']);
    expect(t.graphLevel.map((d) => d.message)).toEqual(['m', 'out of range']);
    expect(worstSeverity(ds)).toBe('error');
    expect(worstSeverity([ds[1]])).toBe('warning');
    expect(worstSeverity([])).toBeNull();
  });

  it('take one graph\'s share of a scene\'s diagnostics, relative to the graph', () => {
    const scene = [
      diagnostic('posegraph/cycle', ['characterTypes', 1, 'posegraph', 'nodes', 3], 'mine'),
      diagnostic('posegraph/cycle', ['characterTypes', 0, 'posegraph', 'nodes', 3], 'other'),
      diagnostic('scene/schema', ['characters'], 'scene'),
    ];
    const mine = graphRelativeDiagnostics(scene, ['characterTypes', 1, 'posegraph']);
    expect(mine).toEqual([{ ...scene[0], path: ['nodes', 3] }]);
  });
});

describe('checkWeightText', () => {
  const params = defaultGraph().params;
  it('accepts an expression over known parameters, trimmed, and an empty text as no weight', () => {
    expect(checkWeightText(' (1-ws)*wg ', params)).toEqual({ ok: true, weight: '(1-ws)*wg' });
    expect(checkWeightText('0.25', params)).toEqual({ ok: true, weight: '0.25' });
    expect(checkWeightText('  ', params)).toEqual({ ok: true, weight: undefined });
  });

  it('says where an expression stops parsing and which parameters are unknown', () => {
    expect(checkWeightText('ws+wg', params)).toEqual({ ok: false, error: 'expected "*" between factors (at character 3)' });
    expect(checkWeightText('a*b*a', {})).toEqual({ ok: false, error: 'unknown parameters "a", "b" (the graph has no parameters)' });
  });
});

describe('paletteItems', () => {
  it('lists every registered type once, generators and transformers apart, with the built-in nodes', () => {
    const items = paletteItems(registry);
    const choreographers = items.filter((i) => i.spec.type === 'choreographer').map((i) => i.label);
    expect(choreographers.sort()).toEqual(registry.choreographers.types().sort());
    expect(items.filter((i) => i.group === 'generators').every((i) => i.spec.type === 'choreographer' && registry.choreographers.get(i.spec.choreographer)?.kind === 'generator')).toBe(true);
    expect(items.filter((i) => i.group === 'filters').map((i) => i.label)).toEqual([...registry.filters.keys()].sort());
    expect(items.filter((i) => i.group === 'probes').map((i) => i.label)).toEqual([...registry.probes.keys()].sort());
    expect(items.map((i) => i.testId)).toContain('pg-palette-blend');
    expect(items.map((i) => i.testId)).toContain('pg-palette-output');
    expect(new Set(items.map((i) => i.testId)).size).toBe(items.length);
  });

  it('takes back only a dropped spec that is in the palette', () => {
    const items = paletteItems(registry);
    expect(paletteSpecFromText(JSON.stringify({ type: 'filter', filter: 'smooth' }), items)).toEqual({ type: 'filter', filter: 'smooth' });
    expect(paletteSpecFromText(JSON.stringify({ type: 'filter', filter: 'nosuch' }), items)).toBeNull();
    expect(paletteSpecFromText('{', items)).toBeNull();
  });
});

describe('demo history', () => {
  it('undoes and redoes edits back to the same graphs', () => {
    const start = createDemoHistory(defaultGraph());
    const one = recordEdit(start, [{ op: 'set', path: ['params', 'ws', 'default'], value: 0.5 }], 'ws');
    const two = recordEdit(one, [{ op: 'remove', path: ['edges', 0] }], 'cut');
    expect(undoEdit(undoEdit(two)).graph).toBe(start.graph);
    expect(redoEdit(undoEdit(two)).graph).toBe(two.graph);
    expect(undoEdit(two).future.map((s) => s.label)).toEqual(['cut']);
    expect(recordEdit(undoEdit(two), [], 'x').future).toEqual([]);
    expect(undoEdit(start)).toBe(start);
  });
});
