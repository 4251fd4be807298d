/**
 * What the coordinator gives a choreographer besides its shadow: message schemas checked at
 * send time, reported diagnostics, the ground query, the root-motion request applied by the
 * world, and morph weights.
 */
import { describe, expect, test } from 'vitest';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import {
  createChoreographerRegistry, createCoordinator, createPoseNodeRegistry, MAX_COORDINATOR_DIAGNOSTICS,
  type ChoreographerType, type RootState,
} from '../../../src/core/coordinator/index.ts';
import { diagnostic } from '../../../src/core/diagnostics/index.ts';
import { FlatGround } from '../../../src/core/ground/index.ts';
import { compilePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import { createReferenceHumanoid, namedMask } from '../../../src/core/skeleton/index.ts';
import { createWorld } from '../../../src/core/world/index.ts';
import { z } from '../../../src/core/zod.ts';

interface ProbeState { targets: number[]; groundY: number; claims: number }

/** A generator that records targets, samples the ground, and claims the root after `hop`. */
const probeType: ChoreographerType<{ morph: string }> = {
  type: 'probe', kind: 'generator',
  paramsSchema: z.strictObject({ morph: z.string().default('') }),
  messages: { goTo: z.strictObject({ target: z.tuple([z.number(), z.number(), z.number()]) }), hop: z.strictObject({}) },
  defaultJoints: (s) => namedMask(s, 'fullBody'),
  create(params, bind) {
    const state: ProbeState = { targets: [], groundY: NaN, claims: 0 };
    const io = new Float64Array(6);
    const morph = bind.morphTargets.indexOf(params.morph);
    let hop = false;
    return {
      state,
      receive(m) {
        if (m.type === 'goTo') state.targets.push(...(m.data as { target: number[] }).target);
        if (m.type === 'hop') { hop = true; bind.report(diagnostic('choreographer/missing-joints', ['probe'], 'reported from receive')); }
      },
      update(frame) {
        io[0] = frame.root.position[0]; io[2] = frame.root.position[2];
        frame.ground.sample(io, 0);
        state.groundY = io[1];
        if (morph >= 0) bind.morphWeights[morph] = 0.5;
        if (hop) {
          const c = frame.rootClaim;
          c.active = true; c.owner = bind.id;
          c.position[0] = frame.root.position[0] + 0.01; c.position[1] = 0.2; c.position[2] = frame.root.position[2];
          c.heading = 0.5;
          state.claims++;
        }
      },
    };
  },
};

const registry = createPoseNodeRegistry(createChoreographerRegistry([probeType]), [], []);
const graph: PoseGraphDef = {
  kind: 'posegraph', schemaVersion: 1, params: {},
  nodes: [{ id: 'p', type: 'choreographer', choreographer: 'probe', params: { morph: 'Angry' } }, { id: 'out', type: 'output' }],
  edges: [{ from: 'p', to: 'out' }],
};
const root = (): RootState => ({ position: new Float64Array([1, 0, 2]), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 });

function make(ground = new FlatGround(0.3)) {
  const skeleton = createReferenceHumanoid();
  return createCoordinator(compilePoseGraph(graph, registry, skeleton), { registry, skeleton, clips: createClipLibrary([]), ground, morphTargets: ['Sad', 'Angry'] });
}

describe('choreographer services', () => {
  test('a message its schema refuses (NaN, Infinity, unknown type) never reaches the choreographer and leaves a diagnostic', () => {
    const c = make();
    expect(c.send('p', { type: 'goTo', data: { target: [NaN, 0, 0] } })).toBe(false);
    expect(c.send('p', { type: 'goTo', data: { target: [0, Infinity, 0] } })).toBe(false);
    expect(c.send('p', { type: 'dance' })).toBe(false);
    expect(c.send('p', { type: 'goTo', data: { target: [1, 2, 3] } })).toBe(true);
    c.update({ dt: 1 / 60, time: 0, frame: 0 }, root(), { next: () => 0 });
    expect((c.snapshot().nodeStates[0] as ProbeState).targets).toEqual([1, 2, 3]);
    expect(c.diagnostics().map((d) => d.code)).toEqual(['choreographer/bad-message', 'choreographer/bad-message', 'choreographer/unknown-message']);
    expect(c.diagnostics()[0].path).toEqual(['nodes', 'p', 'messages', 'goTo', 'target', '0']);
    c.clearDiagnostics();
    for (let i = 0; i < MAX_COORDINATOR_DIAGNOSTICS + 5; i++) c.send('p', { type: 'dance' });
    expect(c.diagnostics()).toHaveLength(MAX_COORDINATOR_DIAGNOSTICS);
  });

  test('the ground query and morph weights reach the choreographer', () => {
    const c = make();
    c.update({ dt: 1 / 60, time: 0, frame: 0 }, root(), { next: () => 0 });
    const state = (c.snapshot().nodeStates[0]) as ProbeState;
    expect(state.groundY).toBeCloseTo(0.3, 12);
    expect(Array.from(c.morphWeights)).toEqual([0, 0.5]);
  });

  test('the world applies a root claim with its implied velocity, and only while it is made', () => {
    const scene = {
      seed: 1,
      characterTypes: [{ id: 't', skeleton: { builtin: 'referenceHumanoid' }, posegraph: graph }],
      characters: [{ id: 'a', type: 't', position: [1, 0, 2] }],
    };
    const world = createWorld(scene, { registry, clips: createClipLibrary([]), poseKernel: 'js' });
    const a = world.character('a')!;
    world.step(2);
    expect(Array.from(a.root.position)).toEqual([1, 0, 2]);
    expect(a.coordinator.rootClaim.active).toBe(false);
    a.coordinator.send('p', { type: 'hop' });
    world.step(2); // delivered at the first of these frames, claimed in both
    expect(a.root.position[0]).toBeCloseTo(1.02, 12);
    expect(a.root.position[1]).toBeCloseTo(0.2, 12);
    expect(a.root.velocity[0]).toBeCloseTo(0.6, 9);
    expect(a.root.velocity[1]).toBeCloseTo(0, 9);
    expect(a.root.heading).toBe(0.5);
    expect(a.coordinator.rootClaim.owner).toBe('p');
    expect(a.coordinator.diagnostics()[0].code).toBe('choreographer/missing-joints');
  });
});

describe('a root claim on a character that navigation walks', () => {
  /** A generator that, once told `hop`, holds the root 1 m to the side of where it was for 60 frames. */
  const holdType: ChoreographerType<Record<string, never>> = {
    type: 'holder', kind: 'generator', paramsSchema: z.strictObject({}), messages: { hop: z.strictObject({}) },
    defaultJoints: (s) => namedMask(s, 'fullBody'),
    create(_params, bind) {
      const state = { left: 0, x: 0, z: 0 };
      return {
        state,
        receive() { state.left = 60; state.x = NaN; },
        update(frame) {
          if (state.left <= 0) return;
          if (Number.isNaN(state.x)) { state.x = frame.root.position[0]; state.z = frame.root.position[2] + 1; }
          const c = frame.rootClaim;
          c.active = true; c.owner = bind.id;
          c.position[0] = state.x; c.position[1] = 0; c.position[2] = state.z; c.heading = frame.root.heading;
          state.left--;
        },
      };
    },
  };
  const reg = createPoseNodeRegistry(createChoreographerRegistry([holdType]), [], []);
  const scene = () => ({
    seed: 1,
    characterTypes: [{ id: 't', skeleton: { builtin: 'referenceHumanoid' }, posegraph: {
      kind: 'posegraph', schemaVersion: 1, params: {},
      nodes: [{ id: 'h', type: 'choreographer', choreographer: 'holder' }, { id: 'out', type: 'output' }], edges: [{ from: 'h', to: 'out' }],
    } }],
    environment: { navigator: 'simple', ground: { min: [-10, -10], max: [10, 10] } },
    characters: [{ id: 'a', type: 't', position: [-5, 0, 0], nav: { goals: [[5, 0, 0]] } }],
  });

  test('navigation holds the agent where the claim puts the root, then walks on from there with no jump', () => {
    const world = createWorld(scene(), { registry: reg, clips: createClipLibrary([]), poseKernel: 'js' });
    const a = world.character('a')!, nav = world.navigation!;
    world.step(30);
    a.coordinator.send('h', { type: 'hop' });
    world.step(1);
    const held = Array.from(a.root.position);
    world.step(59); // claimed: the root and the agent stay put although the goal is ahead
    expect(Array.from(a.root.position)).toEqual(held);
    const agent = nav.agentOf('a');
    expect(nav.layer!.agents.pos[3 * agent]).toBeCloseTo(held[0], 6);
    expect(nav.layer!.agents.pos[3 * agent + 2]).toBeCloseTo(held[2], 6);
    const snap = world.snapshot();
    let worstStep = 0, prev = Array.from(a.root.position);
    for (let f = 0; f < 600; f++) {
      world.step(1);
      worstStep = Math.max(worstStep, Math.hypot(a.root.position[0] - prev[0], a.root.position[2] - prev[2]));
      prev = Array.from(a.root.position);
    }
    expect(worstStep).toBeLessThan(0.05); // walking speed, never a snap back to where the agent was
    expect(Math.hypot(a.root.position[0] - 5, a.root.position[2])).toBeLessThan(0.5);
    const end = world.poseHash();
    world.restore(snap);
    world.step(600);
    expect(world.poseHash()).toBe(end);
    world.dispose();
  });
});
