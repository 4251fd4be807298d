/**
 * The sit, jump, gesture and face choreographers inside a world: each on its own character
 * type (a one-node graph on the reference humanoid), driven through coordinator.send (whose
 * message schemas refuse bad data), with the world applying their root claims and the
 * coordinator holding the face's morph weights.
 */
import { describe, expect, test } from 'vitest';
import { createBuiltinClips, sitGeometry } from '../../../src/assets/clips/index.ts';
import { faceType } from '../../../src/choreographers/face/index.ts';
import { gestureType } from '../../../src/choreographers/gesture/index.ts';
import { jumpType } from '../../../src/choreographers/jump/index.ts';
import { sitType } from '../../../src/choreographers/sit/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import { createChoreographerRegistry, createPoseNodeRegistry } from '../../../src/core/coordinator/index.ts';
import type { PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import { createReferenceHumanoid, computeWorldTransforms } from '../../../src/core/skeleton/index.ts';
import { createWorld } from '../../../src/core/world/index.ts';

const registry = createPoseNodeRegistry(createChoreographerRegistry([sitType, jumpType, gestureType, faceType]), [], []);
const oneNode = (type: string): PoseGraphDef => ({
  kind: 'posegraph', schemaVersion: 1, params: {},
  nodes: [{ id: 'c', type: 'choreographer', choreographer: type }, { id: 'out', type: 'output' }],
  edges: [{ from: 'c', to: 'out' }],
});

function makeWorld() {
  const skeleton = createReferenceHumanoid();
  const types = ['sit', 'jump', 'gesture', 'face'];
  const scene = {
    seed: 5,
    characterTypes: types.map((t) => ({ id: t, skeleton: { builtin: 'referenceHumanoid' }, posegraph: oneNode(t) })),
    characters: types.map((t, i) => ({ id: t, type: t, position: [3 * i, 0, 0] })),
  };
  const world = createWorld(scene, {
    registry, clips: createClipLibrary(createBuiltinClips(skeleton)), poseKernel: 'js',
    morphTargets: { face: ['Angry', 'Surprised', 'Sad', 'EyeBlink'] },
  });
  return { world, skeleton };
}

describe('the four choreographers in a world', () => {
  test('jump and sit move the root through the world by their claims; bad data is refused at send', () => {
    const { world, skeleton } = makeWorld();
    const jumper = world.character('jump')!, sitter = world.character('sit')!;
    expect(jumper.coordinator.send('c', { type: 'jump', data: { target: [3, 0, Number.NaN] } })).toBe(false);
    expect(jumper.coordinator.diagnostics()[0].code).toBe('choreographer/bad-message');
    expect(jumper.coordinator.send('c', { type: 'jump', data: { target: [3, 0, 2.8] } })).toBe(true); // beyond 2 m the flight lengthens and the root rises
    let highest = 0;
    for (let i = 0; i < 130; i++) { world.step(1); highest = Math.max(highest, jumper.root.position[1]); }
    expect(jumper.coordinator.status('c')).toBe('done');
    expect(Math.hypot(jumper.root.position[0] - 3, jumper.root.position[2] - 2.8)).toBeLessThan(0.01);
    expect(highest).toBeGreaterThan(0.05);

    const g = sitGeometry(skeleton);
    const seat = [0, g.seatHeight, g.seatPoint[2] + 0.1];
    expect(sitter.coordinator.send('c', { type: 'sitDown', data: { seat, facing: 0 } })).toBe(true);
    for (let i = 0; i < 200; i++) world.step(1);
    expect(sitter.coordinator.status('c')).toBe('done');
    const pose = sitter.coordinator.finalPose, n = skeleton.parents.length, hips = skeleton.humanoid.hips!;
    const wt = new Float64Array(3 * n), wr = new Float64Array(4 * n);
    computeWorldTransforms(skeleton, pose.t, pose.r, wt, wr);
    const h = sitter.root.heading, c = Math.cos(h), s = Math.sin(h);
    const x = sitter.root.position[0] + c * wt[3 * hips] + s * wt[3 * hips + 2];
    const y = sitter.root.position[1] + wt[3 * hips + 1];
    const z = sitter.root.position[2] - s * wt[3 * hips] + c * wt[3 * hips + 2];
    expect(Math.hypot(x - seat[0], y - seat[1] - g.hipsAboveSeat, z - seat[2])).toBeLessThan(0.03);
    world.dispose();
  });

  test('gesture reports a missing clip through the coordinator; face writes the morph weights the world holds', () => {
    const { world } = makeWorld();
    const gesturer = world.character('gesture')!, face = world.character('face')!;
    expect(gesturer.coordinator.send('c', { type: 'play', data: { clip: 'juggle' } })).toBe(true);
    world.step(1);
    expect(gesturer.coordinator.status('c')).toBe('failed');
    expect(gesturer.coordinator.diagnostics().map((d) => d.code)).toContain('choreographer/unknown-clip');
    gesturer.coordinator.send('c', { type: 'play', data: { clip: 'wave' } });
    world.step(1);
    expect(gesturer.coordinator.status('c')).toBe('playing');
    expect(face.coordinator.send('c', { type: 'expression', data: { name: 'Surprised', weight: 2 } })).toBe(false);
    expect(face.coordinator.send('c', { type: 'expression', data: { name: 'Surprised', fadeTime: 0.2 } })).toBe(true);
    world.step(30);
    expect(face.coordinator.morphWeights[1]).toBeCloseTo(1, 5);
    world.dispose();
  });
});
