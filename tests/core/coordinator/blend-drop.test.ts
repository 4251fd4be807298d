/**
 * Level of detail inside blends: what a set of dropped inputs means for a blend
 * (planBlendDrop), and the coordinator dropping an idle ragdoll's copy from the blend after
 * it (the blend becomes a copy of its input) until an impulse starts a reaction.
 */
import { describe, expect, test } from 'vitest';
import { DROP_NONE, DROP_WEIGHTS, planBlendDrop } from '../../../src/core/coordinator/blend-drop.ts';
import { createBlendLayout } from '../../../src/core/pose/index.ts';
import { createBuiltinClips } from '../../../src/assets/clips/index.ts';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { clipPlayerType } from '../../../src/choreographers/clip-player/index.ts';
import { createPhysicalReactionType, loadRapier } from '../../../src/choreographers/physical-reaction/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import {
  createChoreographerRegistry, createCoordinator, createPoseNodeRegistry, standardFilterTypes, standardProbeTypes, type RootState,
} from '../../../src/core/coordinator/index.ts';
import { compilePoseGraph, validatePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';

const mask = (n: number, joints: number[]): Uint8Array => {
  const m = new Uint8Array(n);
  for (const j of joints) m[j] = 1;
  return m;
};
const all = (n: number): Uint8Array => new Uint8Array(n).fill(1);

describe('planBlendDrop', () => {
  const n = 6, scratch = new Uint8Array(n);

  test('nothing dropped: the whole blend', () => {
    expect(planBlendDrop(createBlendLayout([all(n), all(n)], [false, false]), 0, scratch)).toBe(DROP_NONE);
  });

  test('one full input left: a copy of it', () => {
    const layout = createBlendLayout([all(n), all(n)], [false, false]);
    expect(planBlendDrop(layout, 0b10, scratch)).toBe(0);
    expect(planBlendDrop(layout, 0b01, scratch)).toBe(1);
  });

  test('two inputs left: the blend with the dropped weight at zero', () => {
    const layout = createBlendLayout([all(n), all(n), mask(n, [1, 2])], [false, false, false]);
    expect(planBlendDrop(layout, 0b001, scratch)).toBe(DROP_WEIGHTS);
  });

  test('a dropped input that alone owns a joint keeps the whole blend', () => {
    const layout = createBlendLayout([mask(n, [0, 1, 2]), mask(n, [3, 4, 5])], [false, false]);
    expect(planBlendDrop(layout, 0b10, scratch)).toBe(DROP_NONE);
  });

  test('a partial input left alone is not copied unless it owns every joint of the blend', () => {
    const layout = createBlendLayout([mask(n, [0, 1]), all(n), mask(n, [0, 1])], [false, false, false]);
    expect(planBlendDrop(layout, 0b011, scratch)).toBe(DROP_NONE);
    expect(planBlendDrop(layout, 0b101, scratch)).toBe(1);
  });

  test('an additive input kept needs the blend, and all dropped keeps it whole', () => {
    const layout = createBlendLayout([all(n), all(n), mask(n, [2])], [false, false, true]);
    expect(planBlendDrop(layout, 0b010, scratch)).toBe(DROP_WEIGHTS);
    expect(planBlendDrop(layout, 0b111, scratch)).toBe(DROP_NONE);
  });
});

describe('the coordinator drops a passive ragdoll from its blend', () => {
  test('idle, the blend after the ragdoll is a copy of its input; reacting, the ragdoll has its say', async () => {
    const skeleton = createBuiltinSkeleton();
    const clips = createClipLibrary(createBuiltinClips(skeleton));
    const registry = createPoseNodeRegistry(
      createChoreographerRegistry([clipPlayerType, createPhysicalReactionType(await loadRapier())]),
      [...standardFilterTypes], [...standardProbeTypes],
    );
    const doc = {
      kind: 'posegraph', schemaVersion: 1, params: { wp: { default: 0.999 } },
      nodes: [
        { id: 'clip', type: 'choreographer', choreographer: 'clipPlayer', params: { clip: 'walk' } },
        { id: 'react', type: 'choreographer', choreographer: 'physicalReaction' },
        { id: 'mix', type: 'blend' },
        { id: 'output', type: 'output' },
      ],
      edges: [
        { from: 'clip', to: 'react' }, { from: 'clip', to: 'mix', weight: '(1-wp)' },
        { from: 'react', to: 'mix', weight: 'wp' }, { from: 'mix', to: 'output' },
      ],
    };
    const v = validatePoseGraph(doc as PoseGraphDef, registry, skeleton);
    if (!v.ok) throw new Error(JSON.stringify(v.diagnostics));
    const co = createCoordinator(compilePoseGraph(v.graph, registry, skeleton), { registry, skeleton, clips });
    const rv = validatePoseGraph({
      kind: 'posegraph', schemaVersion: 1, nodes: [doc.nodes[0], doc.nodes[3]], edges: [{ from: 'clip', to: 'output' }],
    }, registry, skeleton);
    if (!rv.ok) throw new Error(JSON.stringify(rv.diagnostics));
    const ref = createCoordinator(compilePoseGraph(rv.graph, registry, skeleton), { registry, skeleton, clips });
    const root: RootState = { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
    const rng = { next: () => 0.5 };
    let frame = 0;
    const step = (): void => {
      const clock = { dt: 1 / 60, time: frame / 60, frame };
      co.update(clock, root, rng);
      ref.update(clock, root, rng);
      frame++;
    };
    for (let i = 0; i < 30; i++) step();
    // A copy, bit for bit: the blend did not run (a blend renormalizes, which moves the last bits).
    expect(co.status('react')).toBe('idle');
    expect(Array.from(co.finalPose.r)).toEqual(Array.from(ref.finalPose.r));
    expect(Array.from(co.finalPose.t)).toEqual(Array.from(ref.finalPose.t));
    expect(co.send('react', { type: 'impulse', data: { point: [0, 1.3, 0.1], impulse: [0, 0, -60] } })).toBe(true);
    for (let i = 0; i < 20; i++) step();
    expect(co.status('react')).not.toBe('idle');
    let maxDiff = 0;
    for (let i = 0; i < co.finalPose.r.length; i++) maxDiff = Math.max(maxDiff, Math.abs(co.finalPose.r[i] - ref.finalPose.r[i]));
    expect(maxDiff).toBeGreaterThan(0.05);
    // The ragdoll's shadow, for overlays: the live slot it writes, with its mask.
    const shadow = co.shadowOf('react');
    expect(shadow?.mask.some((m) => m === 1)).toBe(true);
    let shadowDiff = 0;
    for (let i = 0; i < co.finalPose.r.length; i++) shadowDiff = Math.max(shadowDiff, Math.abs(shadow!.pose.r[i] - ref.finalPose.r[i]));
    expect(shadowDiff).toBeGreaterThan(0.05);
    expect(co.shadowOf('nope')).toBeUndefined();
  });
});
