import { describe, expect, it } from 'vitest';
import { diagnostic } from '../../../src/core/diagnostics/index.ts';
import { serializePoseGraph, validatePoseGraph } from '../../../src/core/posegraph/index.ts';
import { graphFromFlow } from '../../../src/editor/posegraph/flow-to-graph.ts';
import { toFlow } from '../../../src/editor/posegraph/to-flow.ts';
import { defaultGraph, defaultTypeText, makeGraph, registry, skeleton } from './fixtures.ts';

describe('toFlow and graphFromFlow', () => {
  it('give back the default character type graph unchanged', () => {
    const graph = defaultGraph();
    const flow = toFlow(graph, registry, [], { skeleton });
    const back = graphFromFlow(graph, flow.nodes, flow.edges);
    expect(back).toStrictEqual(defaultGraph());
    expect(JSON.stringify(back)).toBe(JSON.stringify((JSON.parse(defaultTypeText) as { posegraph: unknown }).posegraph));
    expect(back.layout).toBeUndefined();
  });

  it('give back a graph with a layout, flags and a stale entry unchanged', () => {
    const graph = { ...defaultGraph(), layout: { locomotion: { x: 1, y: 2 }, gaze: { x: 3, y: 4, mute: true }, ghost: { x: 0, y: 0 } } };
    const flow = toFlow(graph, registry);
    expect(graphFromFlow(graph, flow.nodes, flow.edges)).toStrictEqual(graph);
  });

  it('draws one flow node per graph node and one edge per graph edge', () => {
    const graph = defaultGraph();
    const flow = toFlow(graph, registry, [], { skeleton });
    expect(flow.nodes.map((n) => n.id)).toEqual(graph.nodes.map((n) => n.id));
    expect(flow.nodes.map((n) => n.type)).toEqual(graph.nodes.map((n) => `pose-${n.type}`));
    expect(flow.edges.map((e) => [e.source, e.target])).toEqual(graph.edges.map((e) => [e.from, e.to]));
    expect(new Set(flow.edges.map((e) => e.id)).size).toBe(graph.edges.length);
  });

  it('places nodes from the layout where it has them and lays out the rest', () => {
    const graph = { ...defaultGraph(), layout: { locomotion: { x: -500, y: 70 } } };
    const flow = toFlow(graph, registry);
    const loco = flow.nodes.find((n) => n.id === 'locomotion');
    expect(loco?.position).toEqual({ x: -500, y: 70 });
    expect(loco?.data.placed).toBe('layout');
    const output = flow.nodes.find((n) => n.id === 'output');
    expect(output?.data.placed).toBe('auto');
    expect(Number.isFinite(output?.position.x)).toBe(true);
  });

  it('gives a full-body generator a full pose handle and a partial one a shadow handle', () => {
    const flow = toFlow(defaultGraph(), registry, [], { skeleton });
    const loco = flow.nodes.find((n) => n.id === 'locomotion');
    const gesture = flow.nodes.find((n) => n.id === 'gesture');
    expect(loco?.data.inputs).toEqual([]);
    expect(loco?.data.outputs.map((h) => [h.id, h.flow])).toEqual([['out', 'pose']]);
    expect(loco?.data.outputs[0].title).toContain('full pose');
    expect(gesture?.data.outputs[0].flow).toBe('shadow');
    expect(gesture?.data.outputs[0].className).toContain('pg-handle--shadow');
    expect(gesture?.data.outputs[0].title).toBe('shadow and its mask (23 of 32 joints)');
    const edge = flow.edges.find((e) => e.source === 'gesture');
    expect(edge?.data?.flow).toBe('shadow');
  });

  it('gives a transformer one input and one output, and the output one input', () => {
    const flow = toFlow(defaultGraph(), registry, [], { skeleton });
    const gaze = flow.nodes.find((n) => n.id === 'gaze');
    expect(gaze?.data.role).toBe('transformer');
    expect(gaze?.data.inputs.map((h) => h.id)).toEqual(['in']);
    expect(gaze?.data.outputs.map((h) => h.id)).toEqual(['out']);
    const output = flow.nodes.find((n) => n.id === 'output');
    expect(output?.data.inputs.map((h) => h.id)).toEqual(['in']);
    expect(output?.data.outputs).toEqual([]);
  });

  it('gives a blend one handle per input and a free one after the last', () => {
    const flow = toFlow(defaultGraph(), registry);
    const blend1 = flow.nodes.find((n) => n.id === 'blend1');
    expect(blend1?.data.inputs.map((h) => [h.id, h.connected])).toEqual([['in0', true], ['in1', true], ['in2', true], ['in3', false]]);
    const intoBlend1 = flow.edges.filter((e) => e.target === 'blend1');
    expect(intoBlend1.map((e) => [e.source, e.targetHandle])).toEqual([['blend0', 'in0'], ['sit', 'in1'], ['gesture', 'in2']]);
  });

  it('orders blend handles by explicit input indices before edges without one', () => {
    const graph = makeGraph(['a:locomotion', 'b:sit', 'c:gesture', 'm:blend', 'o:output'], ['a>m', 'b>m', 'c>m', 'm>o']);
    graph.edges[2] = { ...graph.edges[2], input: 0 };
    const flow = toFlow(graph, registry);
    expect(flow.edges.filter((e) => e.target === 'm').map((e) => [e.source, e.targetHandle])).toEqual([['a', 'in1'], ['b', 'in2'], ['c', 'in0']]);
  });

  it('labels edges with their weight expressions', () => {
    const flow = toFlow(defaultGraph(), registry);
    const sit = flow.edges.find((e) => e.source === 'sit');
    expect(sit?.data?.weightText).toBe('ws*(1-wg)');
    expect(sit?.data?.intoBlend).toBe(true);
    const toGaze = flow.edges.find((e) => e.target === 'gaze');
    expect(toGaze?.data?.weightText).toBe('');
    expect(toGaze?.data?.intoBlend).toBe(false);
  });

  it('puts each diagnostic on the node or edge its path names and keeps the rest for the graph', () => {
    const graph = makeGraph(['a:locomotion', 'b:nosuch', 'm:blend'], ['a>m[zz]', 'b>m']);
    const diagnostics = validatePoseGraph(graph, registry).diagnostics;
    const flow = toFlow(graph, registry, diagnostics);
    const b = flow.nodes.find((n) => n.id === 'b');
    expect(b?.data.severity).toBe('error');
    expect(b?.data.messages.join(' ')).toContain('unknown choreographer type');
    expect(b?.data.role).toBe('unknown-choreographer');
    const edge = flow.edges.find((e) => e.source === 'a');
    expect(edge?.data?.severity).toBe('error');
    expect(edge?.className).toContain('pg-edge--error');
    expect(flow.graphDiagnostics.map((d) => d.code)).toContain('posegraph/missing-output');
    const a = flow.nodes.find((n) => n.id === 'a');
    expect(a?.data.severity).toBeNull();
  });

  it('keeps a warning a warning', () => {
    const graph = makeGraph(['a:locomotion', 'o:output'], ['a>o']);
    const flow = toFlow(graph, registry, [diagnostic('posegraph/weight-ignored', ['edges', 0, 'weight'], 'ignored')]);
    expect(flow.edges[0].data?.severity).toBe('warning');
    expect(flow.edges[0].className).toContain('pg-edge--warning');
  });

  it('still draws a broken graph: an input into a generator, an unknown end, a repeated id', () => {
    const graph = makeGraph(['a:locomotion', 'b:sit', 'a:blend', 'o:output'], ['b>a', 'a>ghost', 'o>b']);
    const flow = toFlow(graph, registry);
    expect(new Set(flow.nodes.map((n) => n.id)).size).toBe(4);
    const a = flow.nodes[0];
    expect(a.data.inputs.map((h) => h.className)).toEqual(['pg-handle pg-handle--pose pg-handle--invalid']);
    expect(flow.edges[1].hidden).toBe(true);
    const o = flow.nodes[3];
    expect(o.data.outputs.map((h) => h.id)).toEqual(['out']);
    expect(graphFromFlow(graph, flow.nodes, flow.edges)).toStrictEqual(graph);
  });

  it('draws the solo and mute flags and keeps the serialized graph as the schema orders it', () => {
    const graph = { ...defaultGraph(), layout: { gaze: { x: 0, y: 0, solo: true }, sit: { x: 0, y: 0, mute: true } } };
    const flow = toFlow(graph, registry);
    expect(flow.nodes.find((n) => n.id === 'gaze')?.data.solo).toBe(true);
    expect(flow.nodes.find((n) => n.id === 'sit')?.data.muted).toBe(true);
    expect(flow.nodes.find((n) => n.id === 'jump')?.data.muted).toBe(false);
    const plain = defaultGraph();
    const flowPlain = toFlow(plain, registry);
    expect(serializePoseGraph(graphFromFlow(plain, flowPlain.nodes, flowPlain.edges))).toBe(serializePoseGraph(plain));
  });
});
