import { describe, expect, it } from 'vitest';
import { parsePoseGraph, serializePoseGraph, validatePoseGraph } from '../../../src/core/posegraph/validate.ts';
import { PoseGraphSchema } from '../../../src/core/posegraph/schema.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { figure3Doc, makeFigure3Registry } from '../../helpers/posegraph-doubles.ts';

const registry = makeFigure3Registry();
const skeleton = createReferenceHumanoid();

function codes(doc: unknown): string[] {
  return validatePoseGraph(doc, registry, skeleton).diagnostics.map((d) => d.code);
}

describe('validatePoseGraph on the Figure 3 fixture', () => {
  it('accepts the paper graph with no diagnostics at all', () => {
    const result = validatePoseGraph(figure3Doc(), registry, skeleton);
    expect(result.diagnostics).toEqual([]);
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.graph.nodes.map((n) => n.id)).toEqual([
      'locomotion', 'sit', 'gesture', 'gaze', 'reach', 'ragdoll', 'blend1', 'blend2', 'blend3', 'blend4', 'output',
    ]);
    expect(Object.keys(result.graph.params)).toEqual(['ws', 'wg', 'wz', 'wr', 'wp']);
  });

  it('returns the schema-parsed graph, which equals the fixture itself', () => {
    const result = validatePoseGraph(figure3Doc(), registry);
    expect(result.ok).toBe(true);
    if (result.ok) expect(result.graph).toStrictEqual(PoseGraphSchema.parse(figure3Doc()));
  });

  it('fills the schema default for a document without params, and then flags the weights', () => {
    const { params: _params, ...doc } = figure3Doc();
    const result = validatePoseGraph(doc, registry);
    expect(result.ok).toBe(false);
    // one per distinct parameter per edge: 2 + 2 on the first two edges, 1 on the other seven
    expect(result.diagnostics.filter((d) => d.code === 'posegraph/unknown-param')).toHaveLength(11);
  });

  it('does not read the skeleton unless one is given', () => {
    const doc = figure3Doc();
    doc.nodes[3].joints = ['tail'];
    expect(validatePoseGraph(doc, registry).ok).toBe(true);
    expect(validatePoseGraph(doc, registry, skeleton).ok).toBe(false);
  });

  it('accepts valid joint lists with joint names, bone names and @masks', () => {
    const doc = figure3Doc();
    doc.nodes[3].joints = ['neck', 'head', '@head'];
    doc.nodes[4].joints = ['@rightArm'];
    expect(codes(doc)).toEqual([]);
  });
});

describe('validatePoseGraph on filters, probes and warnings', () => {
  function withFilterAndProbe() {
    const doc = figure3Doc();
    doc.nodes.push({ id: 'limit', type: 'filter', filter: 'jointLimit', params: { maxAngleDeg: 90 } });
    doc.nodes.push({ id: 'reachProbe', type: 'probe', probe: 'distance', params: { threshold: 0.6 } });
    doc.edges[12] = { from: 'blend4', to: 'limit' };
    doc.edges.push({ from: 'limit', to: 'output' }, { from: 'reach', to: 'reachProbe' });
    return doc;
  }

  it('accepts a filter in the chain and a probe as a terminal sink', () => {
    expect(codes(withFilterAndProbe())).toEqual([]);
  });

  it('accepts a pass-through probe between two nodes', () => {
    const doc = figure3Doc();
    doc.nodes.push({ id: 'watch', type: 'probe', probe: 'distance' });
    doc.edges[12] = { from: 'blend4', to: 'watch' };
    doc.edges.push({ from: 'watch', to: 'output' });
    expect(codes(doc)).toEqual([]);
  });

  it('still requires a sink probe input and reports its feeder when only the probe reads it', () => {
    const doc = withFilterAndProbe();
    doc.nodes.push({ id: 'idle', type: 'choreographer', choreographer: 'sit' });
    doc.edges.push({ from: 'idle', to: 'reachProbe' });
    const result = validatePoseGraph(doc, registry, skeleton);
    const found = result.diagnostics.map((d) => [d.code, d.path]);
    expect(found).toContainEqual(['posegraph/single-input', ['nodes', 12]]);
    expect(found).toContainEqual(['posegraph/unreachable', ['nodes', 13]]);
    expect(found).not.toContainEqual(['posegraph/unreachable', ['nodes', 12]]);
  });

  it('keeps ok true when only warnings are found', () => {
    const doc = figure3Doc();
    doc.edges[3].weight = 0.5;
    doc.edges[3].additive = false;
    const result = validatePoseGraph(doc, registry, skeleton);
    expect(result.ok).toBe(true);
    expect(result.diagnostics.map((d) => [d.code, d.severity])).toEqual([
      ['posegraph/weight-ignored', 'warning'],
      ['posegraph/additive-ignored', 'warning'],
    ]);
  });

  it('does not warn about weights and additive flags on blend inputs', () => {
    const doc = figure3Doc();
    doc.edges[5].additive = true;
    doc.edges[5].input = 1;
    doc.edges[4].input = 0;
    expect(codes(doc)).toEqual([]);
  });

  it('treats numeric weights as weights and rejects a negative one as a syntax error', () => {
    const doc = figure3Doc();
    doc.edges[5].weight = 0.25;
    expect(codes(doc)).toEqual([]);
    doc.edges[5].weight = -1;
    expect(codes(doc)).toEqual(['posegraph/weight-syntax']);
  });

  it('checks params against the parameter names own to the document, not inherited ones', () => {
    const doc = figure3Doc();
    doc.edges[5].weight = 'constructor*toString';
    expect(codes(doc)).toEqual(['posegraph/unknown-param', 'posegraph/unknown-param']);
  });
});

describe('validatePoseGraph on values that are no pose graph', () => {
  it.each([
    ['null', null],
    ['a number', 42],
    ['a string', 'posegraph'],
    ['an array', [1, 2, 3]],
    ['an empty object', {}],
    ['the wrong kind', { kind: 'scene', schemaVersion: 1, nodes: [], edges: [] }],
  ])('returns schema diagnostics for %s', (_name, value) => {
    const result = validatePoseGraph(value, registry);
    expect(result.ok).toBe(false);
    expect(result.diagnostics.length).toBeGreaterThan(0);
    expect(result.diagnostics.every((d) => d.code === 'posegraph/schema')).toBe(true);
  });

  it('reports an empty graph as having no output', () => {
    const result = validatePoseGraph({ kind: 'posegraph', schemaVersion: 1, nodes: [], edges: [] }, registry);
    expect(result.diagnostics.map((d) => d.code)).toEqual(['posegraph/missing-output']);
  });

  it('shortens a 128-character node id in messages and points at the node by index', () => {
    const doc = figure3Doc();
    const huge = 'x'.repeat(128);
    doc.nodes.push({ id: huge, type: 'blend' });
    const result = validatePoseGraph(doc, registry);
    const d = result.diagnostics.find((x) => x.code === 'posegraph/blend-inputs');
    expect(d?.path).toEqual(['nodes', 11]);
    expect(d?.message).toContain('x'.repeat(61) + '...');
    expect(d?.message.length).toBeLessThan(200);
  });
});

describe('parsePoseGraph and serializePoseGraph', () => {
  it('gives back the fixture graph from its serialized text', () => {
    const first = validatePoseGraph(figure3Doc(), registry);
    expect(first.ok).toBe(true);
    if (!first.ok) return;
    const text = serializePoseGraph(first.graph);
    const again = parsePoseGraph(text, registry, skeleton);
    expect(again.ok).toBe(true);
    if (again.ok) expect(again.graph).toStrictEqual(first.graph);
  });

  it('writes JSON with a two-space indent and the schema key order', () => {
    const graph = PoseGraphSchema.parse(figure3Doc());
    const reordered = { edges: graph.edges, nodes: graph.nodes, params: graph.params, schemaVersion: 1 as const, kind: 'posegraph' as const };
    const text = serializePoseGraph(reordered);
    expect(text).toBe(serializePoseGraph(graph));
    expect(text.startsWith('{\n  "kind": "posegraph",\n  "schemaVersion": 1,')).toBe(true);
  });

  it('keeps layout and the optional graph fields through a round trip', () => {
    const doc = figure3Doc();
    doc.layout = { locomotion: { x: 0, y: 10 }, output: { x: 400, y: 10 } };
    doc.lodThreshold = 0.02;
    doc.epsilon = 0.005;
    doc.edges[5].additive = true;
    const first = validatePoseGraph(doc, registry);
    if (!first.ok) throw new Error('fixture variant should validate');
    const again = parsePoseGraph(serializePoseGraph(first.graph), registry);
    expect(again.ok && again.graph).toStrictEqual(first.graph);
    expect(again.ok && again.graph.layout?.output).toEqual({ x: 400, y: 10 });
  });

  it('answers text that is not JSON with one schema diagnostic and no throw', () => {
    const result = parsePoseGraph('{"kind": "posegraph", nodes: [', registry);
    expect(result.ok).toBe(false);
    expect(result.diagnostics).toHaveLength(1);
    expect(result.diagnostics[0].code).toBe('posegraph/schema');
    expect(result.diagnostics[0].path).toEqual([]);
    expect(result.diagnostics[0].message).toMatch(/not JSON/);
  });
});
