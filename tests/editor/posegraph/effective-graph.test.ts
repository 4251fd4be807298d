import { describe, expect, it } from 'vitest';
import {
  PoseGraphSchema, compilePoseGraph, computeShares, createShareState, validatePoseGraph, type PoseGraphDef,
} from '../../../src/core/posegraph/index.ts';
import { withoutEditorFlags } from '../../../src/editor/posegraph/editor-layout.ts';
import { effectiveGraph } from '../../../src/editor/posegraph/effective-graph.ts';
import { defaultGraph, makeGraph, registry, skeleton } from './fixtures.ts';

/** `graph` with the given flags in its layout. */
function flagged(graph: PoseGraphDef, flags: Record<string, { mute?: boolean; solo?: boolean }>): PoseGraphDef {
  const layout: Record<string, object> = {};
  for (const [id, f] of Object.entries(flags)) layout[id] = { x: 0, y: 0, ...f };
  return { ...graph, layout } as PoseGraphDef;
}

/**
 * Each choreographer's largest provenance share over its joints at the output, with the
 * parameters at `values` (defaults elsewhere): what the per-bone view and the level of
 * detail see.
 */
function shares(graph: PoseGraphDef, values: Record<string, number> = {}): Map<string, number> {
  const plan = compilePoseGraph(graph, registry, skeleton);
  const v = plan.params.names.map((name, i) => values[name] ?? plan.params.defaults[i]);
  const { constant, start, count, param, complement } = plan.weights;
  const weights = new Float64Array(constant.length);
  for (let k = 0; k < constant.length; k++) {
    let w = constant[k];
    for (let f = start[k]; f < start[k] + count[k]; f++) w *= complement[f] === 1 ? 1 - v[param[f]] : v[param[f]];
    weights[k] = w;
  }
  const state = createShareState(plan);
  computeShares(plan, weights, state);
  const out = new Map<string, number>();
  plan.choreographers.forEach((c, i) => {
    let best = 0;
    for (let j = 0; j < plan.nJoints; j++) best = Math.max(best, state.choreographer[i * plan.nJoints + j]);
    out.set(c.nodeId, best);
  });
  return out;
}

function expectRunnable(graph: PoseGraphDef): void {
  const result = validatePoseGraph(graph, registry, skeleton);
  expect(result.diagnostics).toEqual([]);
  expect(() => compilePoseGraph(graph, registry, skeleton)).not.toThrow();
}

function weightOf(graph: PoseGraphDef, from: string, to: string): unknown {
  return graph.edges.find((e) => e.from === from && e.to === to)?.weight;
}

const HALF = { ws: 0.5, wg: 0.5, wz: 0.5, wr: 0.5, wp: 0.5, wj: 0.5 };

describe('effectiveGraph', () => {
  it('returns the graph itself when nothing is soloed or muted', () => {
    const graph = { ...defaultGraph(), layout: { sit: { x: 1, y: 2 } } };
    expect(effectiveGraph(graph)).toBe(graph);
  });

  it('gives a muted generator weight 0 into its blend and takes its share away', () => {
    const graph = flagged(defaultGraph(), { sit: { mute: true } });
    const run = effectiveGraph(graph);
    expect(weightOf(run, 'sit', 'blend1')).toBe(0);
    expect(weightOf(run, 'gesture', 'blend1')).toBe('wg');
    expect(run.nodes).toEqual(defaultGraph().nodes);
    expectRunnable(run);
    expect(shares(defaultGraph(), HALF).get('sit')).toBeGreaterThan(0.01);
    expect(shares(run, HALF).get('sit')).toBe(0);
  });

  it('passes the input of a muted transformer on through its bypass blend, keeping the node', () => {
    const graph = flagged(defaultGraph(), { gaze: { mute: true } });
    const run = effectiveGraph(graph);
    expect(weightOf(run, 'gaze', 'blend2')).toBe(0);
    expect(weightOf(run, 'blend1', 'blend2')).toBe('(1-wz)');
    expect(run.nodes.some((n) => n.id === 'gaze')).toBe(true);
    expectRunnable(run);
    expect(shares(run, HALF).get('gaze')).toBe(0);
    expect(shares(run, HALF).get('gesture')).toBeCloseTo(shares(defaultGraph(), { ...HALF, wz: 0 }).get('gesture') ?? -1, 5);
  });

  it('bypasses a muted transformer that feeds another transformer directly', () => {
    const graph = flagged(makeGraph(['loco:locomotion', 'gaze:gaze', 'reach:reach', 'out:output'], ['loco>gaze', 'gaze>reach', 'reach>out']), { gaze: { mute: true } });
    const run = effectiveGraph(graph);
    expect(run.nodes.map((n) => n.id)).toEqual(['loco', 'gaze', 'reach', 'out', 'gaze_muted']);
    expect(run.edges).toEqual([
      { from: 'loco', to: 'gaze' },
      { from: 'gaze_muted', to: 'reach' },
      { from: 'reach', to: 'out' },
      { from: 'loco', to: 'gaze_muted', weight: 1, input: 0 },
      { from: 'gaze', to: 'gaze_muted', weight: 0, input: 1 },
    ]);
    expectRunnable(run);
    const s = shares(run);
    expect(s.get('gaze')).toBe(0);
    expect(s.get('reach')).toBe(1);
    expect(s.get('loco')).toBe(1);
  });

  it('takes a muted filter out and passes its input straight on', () => {
    const graph = flagged(makeGraph(['loco:locomotion', 'f:filter=smooth', 'out:output'], ['loco>f', 'f>out']), { f: { mute: true } });
    const run = effectiveGraph(graph);
    expect(run.nodes.map((n) => n.id)).toEqual(['loco', 'out']);
    expect(run.edges).toEqual([{ from: 'loco', to: 'out' }]);
    expect(run.layout).toEqual({});
    expectRunnable(run);
  });

  it('takes a muted probe out, whether it passes its pose on or is a sink', () => {
    const sink = makeGraph(['loco:locomotion', 'p:probe=distance', 'out:output'], ['loco>out', 'loco>p']);
    expect(effectiveGraph(flagged(sink, { p: { mute: true } })).edges).toEqual([{ from: 'loco', to: 'out' }]);
    const inline = makeGraph(['loco:locomotion', 'p:probe=distance', 'out:output'], ['loco>p', 'p>out']);
    const run = effectiveGraph(flagged(inline, { p: { mute: true } }));
    expect(run.nodes.map((n) => n.id)).toEqual(['loco', 'out']);
    expect(run.edges).toEqual([{ from: 'loco', to: 'out' }]);
  });

  it('gives a soloed node full weight along its path to the output and the other inputs 0', () => {
    const graph = flagged(defaultGraph(), { gesture: { solo: true } });
    const run = effectiveGraph(graph);
    expect(weightOf(run, 'gesture', 'blend1')).toBe(1);
    expect(weightOf(run, 'blend0', 'blend1')).toBe(0);
    expect(weightOf(run, 'sit', 'blend1')).toBe(0);
    expect(weightOf(run, 'blend1', 'blend2')).toBe(1);
    expect(weightOf(run, 'gaze', 'blend2')).toBe(0);
    expect(weightOf(run, 'blend3', 'blend4')).toBe(1);
    expect(weightOf(run, 'ragdoll', 'blend4')).toBe(0);
    expect(weightOf(run, 'locomotion', 'blend0')).toBe('(1-wj)');
    expect(run.edges.find((e) => e.to === 'gaze')).toEqual({ from: 'blend1', to: 'gaze' });
    expectRunnable(run);
    const s = shares(run, HALF);
    expect(s.get('gesture')).toBe(1);
    expect(s.get('sit')).toBe(0);
    expect(s.get('reach')).toBe(0);
  });

  it('solos a transformer on top of its input', () => {
    const run = effectiveGraph(flagged(defaultGraph(), { reach: { solo: true } }));
    expect(weightOf(run, 'reach', 'blend3')).toBe(1);
    expect(weightOf(run, 'blend2', 'blend3')).toBe(0);
    expectRunnable(run);
    expect(shares(run, HALF).get('reach')).toBe(1);
  });

  it('lets mute win over solo on the same node', () => {
    const run = effectiveGraph(flagged(defaultGraph(), { gesture: { solo: true, mute: true } }));
    expect(weightOf(run, 'gesture', 'blend1')).toBe(0);
    expectRunnable(run);
  });

  it('drops the flags from the layout and leaves its argument alone', () => {
    const graph = flagged(defaultGraph(), { gesture: { solo: true }, sit: { mute: true } });
    const before = JSON.stringify(graph);
    const run = effectiveGraph(graph);
    expect(JSON.stringify(graph)).toBe(before);
    expect(run.layout).toEqual({ gesture: { x: 0, y: 0 }, sit: { x: 0, y: 0 } });
    expect(PoseGraphSchema.safeParse(run).success).toBe(true);
  });
});

describe('withoutEditorFlags', () => {
  it('keeps a flagged graph valid (the layout entry holds the flags) and strips them to the authored graph', () => {
    const graph = flagged(defaultGraph(), { sit: { mute: true } });
    expect(PoseGraphSchema.safeParse(graph).success).toBe(true);
    const plain = withoutEditorFlags(graph);
    expect(PoseGraphSchema.safeParse(plain).success).toBe(true);
    expect(plain.edges).toBe(graph.edges);
    expect(plain.layout).toEqual({ sit: { x: 0, y: 0 } });
  });
});
