/**
 * One case per posegraph diagnostic code: an edit of the Figure 3 fixture that triggers it,
 * the path the diagnostic must carry and the names its message must contain.
 *
 * Fixture indices: nodes 0 locomotion, 1 sit, 2 gesture, 3 gaze, 4 reach, 5 ragdoll,
 * 6-9 blend1..blend4, 10 output; edges 0-2 into blend1, 3 blend1->gaze, 4 blend1->blend2,
 * 5 gaze->blend2, 6 blend2->reach, 7 blend2->blend3, 8 reach->blend3, 9 blend3->ragdoll,
 * 10 blend3->blend4, 11 ragdoll->blend4, 12 blend4->output.
 */
import { describe, expect, it } from 'vitest';
import { DIAGNOSTIC_CATALOGUE, type DiagnosticCode } from '../../../src/core/diagnostics/index.ts';
import { validatePoseGraph } from '../../../src/core/posegraph/validate.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { figure3Doc, makeFigure3Registry, type EditableGraphDoc } from '../../helpers/posegraph-doubles.ts';

type PosegraphCode = Extract<DiagnosticCode, `posegraph/${string}`>;

interface Case {
  /** Edits a fresh fixture copy so that the code is reported. */
  readonly edit: (doc: EditableGraphDoc) => void;
  /** The path the diagnostic must have. */
  readonly path: readonly (string | number)[];
  /** Strings its message must contain (node ids, names). */
  readonly mentions: readonly string[];
}

const CASES: Record<PosegraphCode, Case> = {
  'posegraph/schema': {
    edit: (doc) => { doc.nodes[2].choreographer = 42; },
    path: ['nodes', 2, 'choreographer'],
    mentions: ['gesture', 'expected string'],
  },
  'posegraph/duplicate-node': {
    edit: (doc) => { doc.nodes.push({ id: 'sit', type: 'choreographer', choreographer: 'sit' }); },
    path: ['nodes', 11],
    mentions: ['"sit"', 'nodes[1]'],
  },
  'posegraph/unknown-node': {
    edit: (doc) => { doc.edges[0].from = 'walker'; },
    path: ['edges', 0, 'from'],
    mentions: ['"walker"', '"blend1"'],
  },
  'posegraph/cycle': {
    edit: (doc) => { doc.edges.push({ from: 'blend2', to: 'blend1', weight: 'wg' }); },
    path: ['nodes', 3],
    mentions: ['"gaze" -> "blend2" -> "blend1" -> "gaze"'],
  },
  'posegraph/transformer-inputs': {
    edit: (doc) => { doc.edges.splice(3, 1); },
    path: ['nodes', 3],
    mentions: ['"gaze"', '0 inputs'],
  },
  'posegraph/generator-input': {
    edit: (doc) => { doc.edges.push({ from: 'locomotion', to: 'sit' }); },
    path: ['nodes', 1],
    mentions: ['"sit"'],
  },
  'posegraph/missing-output': {
    edit: (doc) => { doc.nodes.splice(10, 1); doc.edges.splice(12, 1); },
    path: ['nodes'],
    mentions: ['no output'],
  },
  'posegraph/second-output': {
    edit: (doc) => {
      doc.nodes.push({ id: 'display2', type: 'output' });
      doc.edges.push({ from: 'ragdoll', to: 'display2' });
    },
    path: ['nodes', 11],
    mentions: ['"display2"', '"output"'],
  },
  'posegraph/output-inputs': {
    edit: (doc) => { doc.edges.push({ from: 'ragdoll', to: 'output' }); },
    path: ['nodes', 10],
    mentions: ['"output"', '2 inputs'],
  },
  'posegraph/output-edge': {
    edit: (doc) => {
      doc.nodes.push({ id: 'afterOutput', type: 'probe', probe: 'distance' });
      doc.edges.push({ from: 'output', to: 'afterOutput' });
    },
    path: ['edges', 13],
    mentions: ['"output" -> "afterOutput"'],
  },
  'posegraph/unknown-choreographer': {
    edit: (doc) => { doc.nodes[4].choreographer = 'grab'; },
    path: ['nodes', 4, 'choreographer'],
    mentions: ['"reach"', '"grab"'],
  },
  'posegraph/choreographer-params': {
    edit: (doc) => { doc.nodes[0].params = { speed: 'fast' }; },
    path: ['nodes', 0, 'params'],
    mentions: ['"locomotion"', 'speed', 'expected number'],
  },
  'posegraph/unknown-param': {
    edit: (doc) => { doc.edges[2].weight = '0.5*wq'; },
    path: ['edges', 2, 'weight'],
    mentions: ['"gesture" -> "blend1"', '"wq"'],
  },
  'posegraph/weight-syntax': {
    edit: (doc) => { doc.edges[5].weight = 'wz + 1'; },
    path: ['edges', 5, 'weight'],
    mentions: ['"gaze" -> "blend2"', 'offset 3'],
  },
  'posegraph/unreachable': {
    edit: (doc) => { doc.nodes.push({ id: 'idle', type: 'choreographer', choreographer: 'sit' }); },
    path: ['nodes', 11],
    mentions: ['"idle"', '"output"'],
  },
  'posegraph/blend-inputs': {
    edit: (doc) => {
      doc.nodes.push({ id: 'emptyBlend', type: 'blend' });
      doc.edges.push({ from: 'emptyBlend', to: 'reach' });
    },
    path: ['nodes', 11],
    mentions: ['"emptyBlend"'],
  },
  'posegraph/duplicate-input-index': {
    edit: (doc) => { doc.edges[0].input = 0; doc.edges[2].input = 0; },
    path: ['edges', 2, 'input'],
    mentions: ['"blend1"', 'edges[0]', '"gesture" -> "blend1"'],
  },
  'posegraph/single-input': {
    edit: (doc) => {
      doc.nodes.push({ id: 'limit', type: 'filter', filter: 'jointLimit' });
      doc.edges[12] = { from: 'blend4', to: 'limit' };
      doc.edges.push({ from: 'limit', to: 'output' }, { from: 'ragdoll', to: 'limit' });
    },
    path: ['nodes', 11],
    mentions: ['filter "limit"', '2 inputs'],
  },
  'posegraph/unknown-filter': {
    edit: (doc) => {
      doc.nodes.push({ id: 'clampNode', type: 'filter', filter: 'clamp' });
      doc.edges[12] = { from: 'blend4', to: 'clampNode' };
      doc.edges.push({ from: 'clampNode', to: 'output' });
    },
    path: ['nodes', 11, 'filter'],
    mentions: ['"clampNode"', '"clamp"'],
  },
  'posegraph/node-params': {
    edit: (doc) => {
      doc.nodes.push({ id: 'limit', type: 'filter', filter: 'jointLimit', params: { maxAngleDeg: -5 } });
      doc.edges[12] = { from: 'blend4', to: 'limit' };
      doc.edges.push({ from: 'limit', to: 'output' });
    },
    path: ['nodes', 11, 'params'],
    mentions: ['filter "limit"', '"jointLimit"'],
  },
  'posegraph/unknown-joint': {
    edit: (doc) => { doc.nodes[3].joints = ['neck', 'tail']; },
    path: ['nodes', 3, 'joints', 1],
    mentions: ['"gaze"', '"tail"'],
  },
  'posegraph/weight-ignored': {
    edit: (doc) => { doc.edges[6].weight = 'wr'; },
    path: ['edges', 6, 'weight'],
    mentions: ['"blend2" -> "reach"'],
  },
  'posegraph/additive-ignored': {
    edit: (doc) => { doc.edges[12].additive = true; },
    path: ['edges', 12, 'additive'],
    mentions: ['"blend4" -> "output"'],
  },
};

const registry = makeFigure3Registry();
const skeleton = createReferenceHumanoid();

describe('posegraph diagnostics', () => {
  it('has a case here for every posegraph code in the catalogue', () => {
    const catalogue = Object.keys(DIAGNOSTIC_CATALOGUE).filter((c) => c.startsWith('posegraph/')).sort();
    expect(Object.keys(CASES).sort()).toEqual(catalogue);
  });

  it.each(Object.entries(CASES))('reports %s at the offending node or edge, naming it', (code, c) => {
    const doc = figure3Doc();
    c.edit(doc);
    const result = validatePoseGraph(doc, registry, skeleton);
    const found = result.diagnostics.filter((d) => d.code === code);
    expect(found, JSON.stringify(result.diagnostics, null, 1)).toHaveLength(1);
    const d = found[0];
    expect(d.path).toEqual(c.path);
    for (const m of c.mentions) expect(d.message).toContain(m);
    expect(d.severity).toBe(DIAGNOSTIC_CATALOGUE[code as PosegraphCode].severity);
    expect(result.ok).toBe(d.severity !== 'error');
  });

  it('reports an unknown probe type with the same code as an unknown filter', () => {
    const doc = figure3Doc();
    doc.nodes.push({ id: 'ruler', type: 'probe', probe: 'tapeMeasure' });
    doc.edges.push({ from: 'reach', to: 'ruler' });
    const d = validatePoseGraph(doc, registry).diagnostics;
    expect(d.map((x) => [x.code, x.path])).toEqual([['posegraph/unknown-filter', ['nodes', 11, 'probe']]]);
    expect(d[0].message).toContain('"ruler"');
  });

  it('reports a transformer with two inputs as well as one with none', () => {
    const doc = figure3Doc();
    doc.edges.push({ from: 'gesture', to: 'reach' });
    const d = validatePoseGraph(doc, registry).diagnostics;
    expect(d.map((x) => [x.code, x.path])).toEqual([['posegraph/transformer-inputs', ['nodes', 4]]]);
    expect(d[0].message).toContain('2 inputs');
  });

  it('reports a self-loop as a cycle of one node', () => {
    const doc = figure3Doc();
    doc.edges.push({ from: 'blend4', to: 'blend4', weight: 'wp' });
    const d = validatePoseGraph(doc, registry).diagnostics.filter((x) => x.code === 'posegraph/cycle');
    expect(d.map((x) => [x.path, x.message])).toEqual([[['nodes', 9], 'cycle: "blend4" -> "blend4"']]);
  });

  it('reports each separate cycle once', () => {
    const doc = figure3Doc();
    doc.edges.push({ from: 'blend2', to: 'blend1' }, { from: 'blend4', to: 'blend3' });
    const d = validatePoseGraph(doc, registry).diagnostics.filter((x) => x.code === 'posegraph/cycle');
    expect(d.map((x) => x.path)).toEqual([['nodes', 3], ['nodes', 5]]);
    expect(d[0].message).toContain('"blend1"');
    expect(d[1].message).toBe('cycle: "ragdoll" -> "blend4" -> "blend3" -> "ragdoll"');
  });

  it('reports every unknown node an edge names, from and to', () => {
    const doc = figure3Doc();
    doc.edges.push({ from: 'nowhere', to: 'nobody' });
    const d = validatePoseGraph(doc, registry).diagnostics;
    expect(d.map((x) => [x.code, x.path])).toEqual([
      ['posegraph/unknown-node', ['edges', 13, 'from']],
      ['posegraph/unknown-node', ['edges', 13, 'to']],
    ]);
  });

  it('reports schema issues of edges with the edge ends in the message', () => {
    const doc = figure3Doc();
    doc.edges[4].weight = { not: 'a weight' };
    const d = validatePoseGraph(doc, registry).diagnostics;
    expect(d.map((x) => x.code)).toEqual(['posegraph/schema']);
    expect(d[0].path).toEqual(['edges', 4, 'weight']);
    expect(d[0].message).toContain('"blend1" -> "blend2"');
  });
});
