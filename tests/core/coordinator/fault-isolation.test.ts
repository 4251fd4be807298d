/**
 * Bad input at run time: a choreographer that throws, or that writes NaN, affects only its
 * own character. That character keeps its last good pose (and the frame's root claim is
 * dropped), one diagnostic names the node, and every other character's pose is exactly what
 * it is in a world without the faulty one.
 */
import { describe, expect, it } from 'vitest';
import { createDemoClips, createDemoPoseGraph, createStandardRegistry } from '../../../src/choreographers/index.ts';
import type { ChoreographerType } from '../../../src/core/coordinator/index.ts';
import { createWorld } from '../../../src/core/world/index.ts';
import { z } from '../../../src/core/zod.ts';

/** A transformer that, from frame `from` on, throws or writes NaN into the head. */
const faultyType: ChoreographerType<{ mode: 'throw' | 'nan'; from: number }> = {
  type: 'faulty', kind: 'transformer',
  paramsSchema: z.strictObject({ mode: z.enum(['throw', 'nan']), from: z.number().int() }),
  defaultJoints: (skeleton) => new Uint8Array(skeleton.parents.length).fill(1),
  create: (params) => ({
    state: {},
    update(frame, shadow) {
      if (frame.frame < params.from) return;
      if (params.mode === 'throw') throw new Error('broken on purpose');
      shadow.r[4 * 5] = NaN;
    },
    receive() {},
  }),
};

function graphWithFaulty(mode: 'throw' | 'nan') {
  const g = createDemoPoseGraph();
  return {
    ...g,
    nodes: [...g.nodes.filter((n) => n.id !== 'output'), { id: 'bad', type: 'choreographer' as const, choreographer: 'faulty', params: { mode, from: 30 } }, { id: 'output', type: 'output' as const }],
    edges: [...g.edges.filter((e) => e.to !== 'output'), { from: 'blend2', to: 'bad' }, { from: 'bad', to: 'output' }],
  };
}

function world(mode: 'throw' | 'nan', withFaulty: boolean) {
  const registry = createStandardRegistry({ extra: [faultyType] });
  return createWorld({
    seed: 2,
    characterTypes: [
      { id: 'ok', skeleton: { builtin: 'referenceHumanoid' }, posegraph: createDemoPoseGraph() },
      { id: 'bad', skeleton: { builtin: 'referenceHumanoid' }, posegraph: graphWithFaulty(mode) },
    ],
    characters: [{ id: 'a', type: 'ok' }, ...(withFaulty ? [{ id: 'b', type: 'bad', position: [2, 0, 0] as [number, number, number] }] : [])],
  }, { registry, clips: createDemoClips(), poseKernel: 'js' });
}

describe('a faulty choreographer affects only its character', () => {
  for (const mode of ['throw', 'nan'] as const) {
    it(`${mode}: the character keeps its last good pose, with one diagnostic naming the node`, () => {
      const w = world(mode, true);
      w.step(30); // frames 0..29 are good
      const b = w.character('b')!;
      const goodT = b.pose.t.slice(), goodR = b.pose.r.slice();
      w.step(60);
      expect(Array.from(b.pose.t)).toEqual(Array.from(goodT));
      expect(Array.from(b.pose.r)).toEqual(Array.from(goodR));
      expect(b.pose.r.every(Number.isFinite)).toBe(true);
      const ds = b.coordinator.diagnostics();
      expect(ds.map((d) => d.code)).toEqual([mode === 'throw' ? 'coordinator/choreographer-threw' : 'coordinator/non-finite-pose']);
      expect(ds[0].message).toContain('"bad"');
      // the other character is exactly as in a world without the faulty one
      const alone = world(mode, false);
      alone.step(90);
      const a = w.character('a')!, a2 = alone.character('a')!;
      expect(Array.from(a.pose.r)).toEqual(Array.from(a2.pose.r));
      expect(Array.from(a.pose.t)).toEqual(Array.from(a2.pose.t));
      expect(a.coordinator.diagnostics()).toEqual([]);
    });
  }
});
