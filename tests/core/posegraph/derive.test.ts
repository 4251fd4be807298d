import { describe, expect, it } from 'vitest';
import {
  DERIVED_WEIGHT_DEFAULT, analyseChoreographers, derivePoseGraph, specificityOrder, type DeriveEntry,
} from '../../../src/core/posegraph/derive.ts';
import { parsePoseGraph, serializePoseGraph, validatePoseGraph } from '../../../src/core/posegraph/validate.ts';
import { createReferenceHumanoid, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import {
  DOUBLE_KIND, doubleDefaultJoints, makeFigure3Registry, type Figure3Type,
} from '../../helpers/posegraph-doubles.ts';

const skeleton = createReferenceHumanoid();
const registry = makeFigure3Registry();

/** An entry for a Figure 3 double, with its default joints on the reference humanoid. */
function entry(type: Figure3Type, id: string = type, extra: Partial<DeriveEntry> = {}): DeriveEntry {
  return { id, choreographer: type, kind: DOUBLE_KIND[type], mask: doubleDefaultJoints(type, skeleton), ...extra };
}

/** Depth computed here by walking parents to joint 0 (the hips), independent of maskDepth. */
function depthByWalking(skel: SkeletonDef, mask: Uint8Array): number {
  let best = 0;
  for (let j = 0; j < mask.length; j++) {
    if (mask[j] !== 1) continue;
    let links = 0;
    for (let k = j; skel.parents[k] >= 0; k = skel.parents[k]) links++;
    best = Math.max(best, links);
  }
  return best;
}

describe('analyseChoreographers', () => {
  it('measures the four choreographers of the paper figure 4 on the 32-joint humanoid', () => {
    expect(skeleton.jointNames).toHaveLength(32);
    expect(skeleton.jointNames[0]).toBe('hips');
    const types: Figure3Type[] = ['locomotion', 'gesture', 'gaze', 'reach'];
    const analyses = analyseChoreographers(types.map((t) => ({ id: t, type: t, mask: doubleDefaultJoints(t, skeleton) })), skeleton);
    console.table(analyses.map((a) => ({ ...a, specificity: Number(a.specificity.toFixed(4)) })));
    expect(analyses.map((a) => [a.id, a.depth, a.coverage])).toEqual([
      ['locomotion', 9, 32], // the thumb tips: hips spine chest upperChest shoulder upperArm lowerArm hand thumb1 thumb2
      ['gesture', 9, 23], // spine subtree: 5 spine-to-head, 2 eyes, 2 x 8 arm joints
      ['gaze', 5, 5], // spine, chest, upperChest, neck, head
      ['reach', 9, 8], // right shoulder to thumb tip; 8 arm joints
    ]);
    for (const [i, t] of types.entries()) {
      expect(analyses[i].depth).toBe(depthByWalking(skeleton, doubleDefaultJoints(t, skeleton)));
      expect(analyses[i].specificity).toBe(analyses[i].depth / analyses[i].coverage);
    }
  });

  it('gives an empty mask infinite specificity so that it sorts last', () => {
    const [a] = analyseChoreographers([{ id: 'none', mask: new Uint8Array(32) }], skeleton);
    expect(a).toEqual({ id: 'none', depth: 0, coverage: 0, specificity: Infinity });
  });

  it('throws a programmer error for a mask of the wrong length', () => {
    expect(() => analyseChoreographers([{ id: 'short', mask: new Uint8Array(3) }], skeleton)).toThrow(/^\[posegraph\].*"short"/);
  });

  it('breaks specificity ties by the input order', () => {
    const analyses = [
      { id: 'b', depth: 1, coverage: 2, specificity: 0.5 },
      { id: 'a', depth: 2, coverage: 4, specificity: 0.5 },
      { id: 'c', depth: 1, coverage: 4, specificity: 0.25 },
    ];
    expect(specificityOrder(analyses)).toEqual([2, 0, 1]);
  });
});

describe('derivePoseGraph', () => {
  const shuffled = (): DeriveEntry[] => [entry('reach'), entry('gaze'), entry('locomotion'), entry('gesture')];

  it('orders shuffled choreographers broad to specific: locomotion, gesture, gaze, reach', () => {
    const { order } = derivePoseGraph(shuffled(), skeleton);
    expect(order.map((a) => a.id)).toEqual(['locomotion', 'gesture', 'gaze', 'reach']);
    const s = order.map((a) => a.specificity);
    expect(s).toEqual([9 / 32, 9 / 23, 1, 9 / 8]);
  });

  it('derives a graph that validates with no diagnostics', () => {
    const { graph } = derivePoseGraph(shuffled(), skeleton);
    const result = validatePoseGraph(graph, registry, skeleton);
    expect(result.diagnostics).toEqual([]);
    expect(result.ok).toBe(true);
  });

  it('chains generators into blends and gives each transformer a bypass blend', () => {
    const { graph } = derivePoseGraph(shuffled(), skeleton);
    expect(graph.nodes.map((n) => `${n.type}:${n.id}`)).toEqual([
      'choreographer:locomotion', 'choreographer:gesture', 'choreographer:gaze', 'choreographer:reach',
      'blend:blend1', 'blend:blend2', 'blend:blend3', 'output:output',
    ]);
    expect(graph.edges).toEqual([
      { from: 'locomotion', to: 'blend1', weight: '(1-w_gesture)', input: 0 },
      { from: 'gesture', to: 'blend1', weight: 'w_gesture', input: 1 },
      { from: 'blend1', to: 'gaze' },
      { from: 'blend1', to: 'blend2', weight: '(1-w_gaze)', input: 0 },
      { from: 'gaze', to: 'blend2', weight: 'w_gaze', input: 1 },
      { from: 'blend2', to: 'reach' },
      { from: 'blend2', to: 'blend3', weight: '(1-w_reach)', input: 0 },
      { from: 'reach', to: 'blend3', weight: 'w_reach', input: 1 },
      { from: 'blend3', to: 'output' },
    ]);
    expect(graph.params).toEqual({
      w_gesture: { default: 0.001 }, w_gaze: { default: 0.001 }, w_reach: { default: 0.001 },
    });
    expect(DERIVED_WEIGHT_DEFAULT).toBe(0.001);
  });

  it('round-trips the derived graph through serialize and parse', () => {
    const { graph } = derivePoseGraph(shuffled(), skeleton);
    const result = parsePoseGraph(serializePoseGraph(graph), registry, skeleton);
    expect(result.ok).toBe(true);
    if (result.ok) expect(result.graph).toStrictEqual(graph);
  });

  it('derives a valid graph for all six figure 3 choreographers, ties kept in input order', () => {
    const types: Figure3Type[] = ['sit', 'ragdoll', 'reach', 'locomotion', 'gaze', 'gesture'];
    const { graph, order } = derivePoseGraph(types.map((t) => entry(t)), skeleton);
    // sit and locomotion tie at 9/32, ragdoll and gesture at 9/23: input order decides
    expect(order.map((a) => a.id)).toEqual(['sit', 'locomotion', 'ragdoll', 'gesture', 'gaze', 'reach']);
    expect(validatePoseGraph(graph, registry, skeleton).diagnostics).toEqual([]);
    expect(Object.keys(graph.params)).toEqual(['w_locomotion', 'w_ragdoll', 'w_gesture', 'w_gaze', 'w_reach']);
    const round = parsePoseGraph(serializePoseGraph(graph), registry);
    expect(round.ok && round.graph).toStrictEqual(graph);
  });

  it('starts the chain at the first generator when a transformer is the broadest', () => {
    const wideRagdoll = entry('ragdoll', 'ragdoll', { mask: doubleDefaultJoints('locomotion', skeleton) });
    const { graph, order } = derivePoseGraph([wideRagdoll, entry('gesture')], skeleton);
    expect(order.map((a) => a.id)).toEqual(['gesture', 'ragdoll']);
    expect(order[1].specificity).toBeLessThan(order[0].specificity);
    expect(graph.edges).toEqual([
      { from: 'gesture', to: 'ragdoll' },
      { from: 'gesture', to: 'blend1', weight: '(1-w_ragdoll)', input: 0 },
      { from: 'ragdoll', to: 'blend1', weight: 'w_ragdoll', input: 1 },
      { from: 'blend1', to: 'output' },
    ]);
    expect(validatePoseGraph(graph, registry, skeleton).diagnostics).toEqual([]);
  });

  it('links a single generator straight to the output with no parameters', () => {
    const { graph, order } = derivePoseGraph([entry('sit', 'idle')], skeleton);
    expect(order.map((a) => a.id)).toEqual(['idle']);
    expect(graph.params).toEqual({});
    expect(graph.edges).toEqual([{ from: 'idle', to: 'output' }]);
    expect(validatePoseGraph(graph, registry).diagnostics).toEqual([]);
  });

  it('avoids id clashes and sanitizes parameter names, and still validates', () => {
    const entries = [entry('locomotion', 'output'), entry('gesture', 'blend1'), entry('reach', 'right-hand reach')];
    const { graph } = derivePoseGraph(entries, skeleton);
    expect(graph.nodes.filter((n) => n.type !== 'choreographer').map((n) => n.id)).toEqual(['blend1_2', 'blend2', 'output_2']);
    expect(Object.keys(graph.params)).toEqual(['w_blend1', 'w_right_hand_reach']);
    expect(validatePoseGraph(graph, registry, skeleton).diagnostics).toEqual([]);
  });

  it('gives distinct parameters to ids that sanitize to the same name', () => {
    const entries = [entry('locomotion'), entry('gaze', 'a-b'), entry('reach', 'a_b')];
    const { graph } = derivePoseGraph(entries, skeleton);
    expect(Object.keys(graph.params).sort()).toEqual(['w_a_b', 'w_a_b_2']);
    expect(validatePoseGraph(graph, registry).ok).toBe(true);
  });

  it('copies params and joints into the nodes without aliasing the entries', () => {
    const params = { speed: 1.5, target: 'door' };
    const joints = ['neck', 'head'];
    const entries = [entry('locomotion', 'walk', { params }), entry('gaze', 'look', { joints })];
    const { graph } = derivePoseGraph(entries, skeleton);
    const walk = graph.nodes.find((n) => n.id === 'walk');
    const look = graph.nodes.find((n) => n.id === 'look');
    expect(walk?.type === 'choreographer' && walk.params).toEqual(params);
    expect(look?.type === 'choreographer' && look.joints).toEqual(joints);
    params.speed = 99;
    joints.push('tail');
    expect(walk?.type === 'choreographer' && walk.params).toEqual({ speed: 1.5, target: 'door' });
    expect(look?.type === 'choreographer' && look.joints).toEqual(['neck', 'head']);
    expect(validatePoseGraph(graph, registry, skeleton).diagnostics).toEqual([]);
  });

  it('throws programmer errors for no entries, no generator and duplicate ids', () => {
    expect(() => derivePoseGraph([], skeleton)).toThrow(/^\[posegraph\] .*at least one/);
    expect(() => derivePoseGraph([entry('gaze'), entry('reach')], skeleton)).toThrow(/^\[posegraph\] .*generator/);
    expect(() => derivePoseGraph([entry('sit', 'x'), entry('gaze', 'x')], skeleton)).toThrow(/^\[posegraph\] .*duplicate.*"x"/);
  });
});
