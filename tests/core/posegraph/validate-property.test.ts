/**
 * validatePoseGraph never throws: arbitrary JSON and arbitrary values, and the Figure 3
 * fixture after random structural damage (deleted, duplicated and renamed nodes and edges,
 * retargeted edges, odd weights and types). Seeds are fixed so a failure reproduces.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DIAGNOSTIC_CATALOGUE, hasErrors, type Diagnostic } from '../../../src/core/diagnostics/index.ts';
import { parsePoseGraph, serializePoseGraph, validatePoseGraph, type PoseGraphValidation } from '../../../src/core/posegraph/validate.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import { createCoordinator } from '../../../src/core/coordinator/index.ts';
import { compilePoseGraph } from '../../../src/core/posegraph/index.ts';
import { figure3Doc, makeFigure3Registry, type EditableGraphDoc } from '../../helpers/posegraph-doubles.ts';

const registry = makeFigure3Registry();
const skeleton = createReferenceHumanoid();

/** The result is well formed: catalogue codes, array paths, ok exactly when nothing is an error. */
function expectWellFormed(result: PoseGraphValidation): void {
  const diagnostics: Diagnostic[] = result.diagnostics;
  for (const d of diagnostics) {
    expect(Object.hasOwn(DIAGNOSTIC_CATALOGUE, d.code)).toBe(true);
    expect(d.severity).toBe(DIAGNOSTIC_CATALOGUE[d.code].severity);
    expect(Array.isArray(d.path)).toBe(true);
    expect(typeof d.message).toBe('string');
  }
  expect(result.ok).toBe(!hasErrors(diagnostics));
}

/** One random edit of a pose graph document; indices are taken modulo the list length. */
type Mutation =
  | { op: 'deleteNode' | 'duplicateNode' | 'deleteEdge' | 'duplicateEdge'; at: number }
  | { op: 'renameNode'; at: number; id: string }
  | { op: 'retargetEdge'; at: number; end: 'from' | 'to'; pick: number; id: string }
  | { op: 'setEdgeField'; at: number; field: 'weight' | 'input' | 'additive'; value: unknown }
  | { op: 'setNodeField'; at: number; field: string; value: unknown }
  | { op: 'addEdge'; from: number; to: number; weight?: string }
  | { op: 'addNode'; node: Record<string, unknown>; from: number; to: number }
  | { op: 'deleteParam'; name: string };

const oddId = fc.oneof(
  { arbitrary: fc.constantFrom('output', 'blend1', 'gaze', 'sit', '__proto__', 'constructor', 'toString', 'x'.repeat(128)), weight: 6 },
  { arbitrary: fc.string({ minLength: 1, maxLength: 12 }), weight: 3 },
  { arbitrary: fc.constantFrom('', 'x'.repeat(129)), weight: 1 },
);
const oddWeight = fc.oneof(
  fc.constantFrom('wg', '(1-ws)*(1-wg)', '(1-', '*', '1e400', 'nope', '(1-constructor)', '', '0.5*0.5'),
  fc.string({ maxLength: 20 }),
  fc.double(),
);
const anyField = fc.oneof(fc.constantFrom('id', 'type', 'choreographer', 'filter', 'probe', 'params', 'joints', 'accurateSteps'), fc.string({ maxLength: 6 }));
const anyValue = fc.oneof(
  fc.constantFrom('choreographer', 'blend', 'filter', 'probe', 'output', 'locomotion', 'gaze', 'jointLimit', 'distance'),
  fc.constantFrom(['neck', 'tail'], ['@upperBody'], { speed: 2 }, { speed: 'x' }, null, -1, 3),
  fc.jsonValue({ maxDepth: 3 }),
);

const newNode = fc.oneof(
  fc.record({ id: oddId, type: fc.constant('filter'), filter: fc.constantFrom('jointLimit', 'clamp') }),
  fc.record({ id: oddId, type: fc.constant('probe'), probe: fc.constantFrom('distance', 'ruler') }),
  fc.record({ id: oddId, type: fc.constant('blend') }),
  fc.record({ id: oddId, type: fc.constant('output') }),
  fc.record({
    id: oddId, type: fc.constant('choreographer'), choreographer: fc.constantFrom('sit', 'gaze', 'grab'),
    joints: fc.constantFrom(['neck'], ['@upperBody', 'tail'], ['@nope']),
  }),
);

const mutation: fc.Arbitrary<Mutation> = fc.oneof(
  { arbitrary: fc.record({ op: fc.constantFrom('deleteNode', 'duplicateNode', 'deleteEdge', 'duplicateEdge') as fc.Arbitrary<'deleteNode'>, at: fc.nat(40) }), weight: 4 },
  { arbitrary: fc.record({ op: fc.constant('renameNode' as const), at: fc.nat(40), id: oddId }), weight: 2 },
  { arbitrary: fc.record({ op: fc.constant('retargetEdge' as const), at: fc.nat(40), end: fc.constantFrom('from', 'to') as fc.Arbitrary<'from'>, pick: fc.nat(40), id: oddId }), weight: 3 },
  { arbitrary: fc.record({ op: fc.constant('setEdgeField' as const), at: fc.nat(40), field: fc.constantFrom('weight', 'input', 'additive') as fc.Arbitrary<'weight'>, value: fc.oneof(oddWeight, fc.integer({ min: -2, max: 300 }), fc.boolean()) }), weight: 2 },
  { arbitrary: fc.record({ op: fc.constant('setNodeField' as const), at: fc.nat(40), field: anyField, value: anyValue }), weight: 1 },
  { arbitrary: fc.record({ op: fc.constant('addNode' as const), node: newNode, from: fc.nat(40), to: fc.nat(40) }), weight: 3 },
  { arbitrary: fc.record({ op: fc.constant('addEdge' as const), from: fc.nat(40), to: fc.nat(40), weight: fc.option(oddWeight.filter((w): w is string => typeof w === 'string'), { nil: undefined }) }), weight: 3 },
  { arbitrary: fc.record({ op: fc.constant('deleteParam' as const), name: fc.constantFrom('ws', 'wg', 'wz', 'wr', 'wp') }), weight: 1 },
);

function apply(doc: EditableGraphDoc, m: Mutation): void {
  const { nodes, edges } = doc;
  const nodeAt = (i: number) => (nodes.length > 0 ? nodes[i % nodes.length] : undefined);
  const edgeAt = (i: number) => (edges.length > 0 ? edges[i % edges.length] : undefined);
  switch (m.op) {
    case 'deleteNode': if (nodes.length > 0) nodes.splice(m.at % nodes.length, 1); break;
    case 'duplicateNode': { const n = nodeAt(m.at); if (n) nodes.push(structuredClone(n)); break; }
    case 'deleteEdge': if (edges.length > 0) edges.splice(m.at % edges.length, 1); break;
    case 'duplicateEdge': { const e = edgeAt(m.at); if (e) edges.push(structuredClone(e)); break; }
    case 'renameNode': { const n = nodeAt(m.at); if (n) n.id = m.id; break; }
    case 'retargetEdge': {
      const e = edgeAt(m.at);
      const n = nodeAt(m.pick);
      if (e) e[m.end] = n && m.pick % 3 !== 0 ? n.id : m.id;
      break;
    }
    case 'setEdgeField': { const e = edgeAt(m.at); if (e) e[m.field] = m.value; break; }
    case 'setNodeField': { const n = nodeAt(m.at); if (n) n[m.field] = m.value; break; }
    case 'addEdge': {
      const from = nodeAt(m.from);
      const to = nodeAt(m.to);
      if (from && to) edges.push(m.weight === undefined ? { from: from.id, to: to.id } : { from: from.id, to: to.id, weight: m.weight });
      break;
    }
    case 'addNode': {
      // wire the new node in from one existing node and, half the time, out to another
      const from = nodeAt(m.from);
      const to = nodeAt(m.to);
      nodes.push(structuredClone(m.node));
      if (from) edges.push({ from: from.id, to: m.node.id });
      if (to && m.to % 2 === 0) edges.push({ from: m.node.id, to: to.id });
      break;
    }
    case 'deleteParam': delete doc.params[m.name]; break;
  }
}

const clips = createClipLibrary([]);
const root = { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
const rng = { next: () => 0.5 };

describe('validatePoseGraph never throws', () => {
  it('on arbitrary JSON text', () => {
    fc.assert(
      fc.property(fc.json({ maxDepth: 6 }), (text) => {
        expectWellFormed(parsePoseGraph(text, registry, skeleton));
      }),
      { seed: 20140101, numRuns: 2000 },
    );
  });

  it('on arbitrary values, JSON-shaped or not', () => {
    fc.assert(
      fc.property(fc.anything({
        maxDepth: 5, withNullPrototype: true, withBoxedValues: true, withSparseArray: true,
        withTypedArray: true, withMap: true, withSet: true, withDate: true, withBigInt: true,
      }), (value) => {
        expectWellFormed(validatePoseGraph(value, registry, skeleton));
      }),
      { seed: 20140102, numRuns: 2000 },
    );
  });

  it('on arbitrary values placed where a pose graph expects its parts', () => {
    const part = fc.jsonValue({ maxDepth: 4 });
    const doc = fc.record({
      kind: fc.constantFrom('posegraph', 'scene'),
      schemaVersion: fc.constantFrom(1, 2),
      params: fc.oneof(part, fc.dictionary(fc.string({ maxLength: 4 }), fc.record({ default: fc.double() }))),
      nodes: fc.array(fc.oneof(part, fc.record({ id: oddId, type: anyValue, choreographer: anyValue })), { maxLength: 12 }),
      edges: fc.array(fc.oneof(part, fc.record({ from: oddId, to: oddId, weight: oddWeight })), { maxLength: 12 }),
    }, { requiredKeys: ['kind', 'schemaVersion', 'nodes', 'edges'] });
    fc.assert(
      fc.property(doc, (value) => {
        expectWellFormed(validatePoseGraph(value, registry, skeleton));
      }),
      { seed: 20140103, numRuns: 2000 },
    );
  });

  it('on the Figure 3 fixture after random deletions, duplications, renames and retargets, and what it accepts compiles and runs', () => {
    let nValid = 0;
    const seen = new Set<string>();
    fc.assert(
      fc.property(fc.array(mutation, { minLength: 1, maxLength: 6 }), (mutations) => {
        const doc = figure3Doc();
        for (const m of mutations) apply(doc, m);
        const result = validatePoseGraph(doc, registry, skeleton);
        expectWellFormed(result);
        for (const d of result.diagnostics) seen.add(d.code);
        if (result.ok) {
          nValid++;
          const again = parsePoseGraph(serializePoseGraph(result.graph), registry, skeleton);
          expect(again.ok && again.graph).toStrictEqual(result.graph);
          // what validation accepts, the compiler and the coordinator take without throwing
          const coordinator = createCoordinator(compilePoseGraph(result.graph, registry, skeleton), { registry, skeleton, clips });
          for (let f = 0; f < 2; f++) coordinator.update({ dt: 1 / 60, time: f / 60, frame: f }, root, rng);
          expect(coordinator.finalPose.r.every((x) => Number.isFinite(x))).toBe(true);
        }
      }),
      { seed: 20140104, numRuns: 2000 },
    );
    // the mutations must not be so destructive that no valid graph is ever seen
    expect(nValid).toBeGreaterThan(0);
    // ... nor so timid that the structural checks go unexercised
    expect(seen.size).toBeGreaterThanOrEqual(18);
  });
});
