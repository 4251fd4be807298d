/**
 * The physical reaction against the bars: a 60 N s push on the chest from the front
 * buckles the upper body (> 10 deg off the input at some frame), the feet stay within 5 cm of
 * the ground while it buckles, every joint is back within 1 deg of the input after
 * recoverTime, elbows and knees keep to their limits, two runs give the same bits, a
 * restored snapshot replays the rest of the reaction, and bad impulses are refused.
 */
import { describe, expect, test } from 'vitest';
import { createBuiltinClips } from '../../../src/assets/clips/index.ts';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { clipPlayerType } from '../../../src/choreographers/clip-player/index.ts';
import {
  createPhysicalReactionType, PhysicalReactionParamsSchema, physicalReactionUnavailableType, type PhysicalReactionState,
} from '../../../src/choreographers/physical-reaction/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import {
  createChoreographerRegistry, createCoordinator, createPoseNodeRegistry, type BindContext, type RootState, CoordinatorShared, sharedBindServices } from '../../../src/core/coordinator/index.ts';
import type { Diagnostic } from '../../../src/core/diagnostics/index.ts';
import { compilePoseGraph, validatePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import { namedMask } from '../../../src/core/skeleton/index.ts';
import { allFinite, angleDeg, DT, flexionDeg, hit, makeReactionRig, modelSpace, rapier, worldPoint, type ReactionRig } from './rig.ts';

const FRONT_PUSH: [number, number, number] = [0, 0, -60]; // from the front: toward -Z in the character's frame

interface Measured {
  maxChestDeg: number;
  worstToeM: number;
  worstAnkleM: number;
  statuses: Set<string>;
  finalWorstDeg: number;
  finite: boolean;
}

/** Runs a reaction to its end (recoverTime plus a few frames) and measures it against the twin. */
function runReaction(rig: ReactionRig, recoverTime: number): Measured {
  const sk = rig.skeleton, h = sk.humanoid;
  const chest = h.chest as number;
  const toes = [h.leftToes as number, h.rightToes as number], ankles = [h.leftFoot as number, h.rightFoot as number];
  const m: Measured = { maxChestDeg: 0, worstToeM: 0, worstAnkleM: 0, statuses: new Set(), finalWorstDeg: 0, finite: true };
  const frames = Math.ceil(recoverTime / DT) + 5;
  for (let i = 0; i < frames; i++) {
    rig.step();
    const out = rig.coordinator.finalPose, ref = rig.reference.finalPose;
    m.finite &&= allFinite(out.t, out.r);
    const a = modelSpace(sk, out.t, out.r), b = modelSpace(sk, ref.t, ref.r);
    m.maxChestDeg = Math.max(m.maxChestDeg, angleDeg(a.r, 4 * chest, b.r, 4 * chest));
    const status = rig.coordinator.status('react') ?? '';
    m.statuses.add(status);
    if (status !== 'idle') {
      for (const j of toes) m.worstToeM = Math.max(m.worstToeM, Math.abs(worldPoint(rig.root, a.t, j)[1] - 0));
      for (const j of ankles) {
        const pa = worldPoint(rig.root, a.t, j), pb = worldPoint(rig.root, b.t, j);
        m.worstAnkleM = Math.max(m.worstAnkleM, Math.hypot(pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]));
      }
    }
    if (i === frames - 1) {
      for (let j = 0; j < sk.parents.length; j++) m.finalWorstDeg = Math.max(m.finalWorstDeg, angleDeg(a.r, 4 * j, b.r, 4 * j));
    }
  }
  return m;
}

describe('physicalReaction', () => {
  for (const mode of ['upperBody', 'fullBody'] as const) {
    test(`${mode}: a 60 N s push on the chest buckles the upper body, keeps the feet down and recovers`, async () => {
      const rig = await makeReactionRig({ mode, recoverTime: 1 }, 'idle', 0.6);
      for (let i = 0; i < 30; i++) rig.step();
      expect(rig.coordinator.status('react')).toBe('idle');
      expect(hit(rig, 'chest', FRONT_PUSH)).toBe(true);
      const m = runReaction(rig, 1);
      console.log(`[physicalReaction ${mode}] chest off the input at most ${m.maxChestDeg.toFixed(1)} deg; worst toe height ${(m.worstToeM * 100).toFixed(2)} cm; worst ankle drift from the input ${(m.worstAnkleM * 100).toFixed(2)} cm; after recoverTime worst joint ${m.finalWorstDeg.toFixed(3)} deg`);
      expect(m.finite).toBe(true);
      expect(m.maxChestDeg).toBeGreaterThan(10);
      expect(m.worstToeM).toBeLessThan(0.05);
      expect(m.worstAnkleM).toBeLessThan(0.05);
      expect(m.finalWorstDeg).toBeLessThan(1);
      expect([...m.statuses]).toEqual(expect.arrayContaining(['reacting', 'recovering', 'idle']));
      expect(rig.coordinator.status('react')).toBe('idle');
      expect(rig.coordinator.diagnostics()).toEqual([]);
    });
  }

  test('elbows and knees stay within their revolute limits (and would leave them without)', async () => {
    // Hinges in the built-in humanoid's joint frames (identity rest): flexion positive.
    const hinges: [string, [number, number, number]][] = [
      ['leftLowerArm', [0, -1, 0]], ['rightLowerArm', [0, 1, 0]], ['leftLowerLeg', [1, 0, 0]], ['rightLowerLeg', [1, 0, 0]],
    ];
    const range = async (params: Record<string, unknown>): Promise<Map<string, [number, number]>> => {
      // recoverTime 10 s keeps the ragdoll's weight above 0.97 over the second measured.
      const rig = await makeReactionRig({ mode: 'fullBody', recoverTime: 10, ...params });
      for (let i = 0; i < 30; i++) rig.step();
      hit(rig, 'chest', FRONT_PUSH);
      const out = new Map<string, [number, number]>(hinges.map(([n]) => [n, [Infinity, -Infinity]]));
      for (let i = 0; i < 60; i++) {
        rig.step();
        for (const [name, axis] of hinges) {
          const f = flexionDeg(rig.coordinator.finalPose.r, rig.skeleton.jointNames.indexOf(name), axis);
          const mm = out.get(name) as [number, number];
          mm[0] = Math.min(mm[0], f); mm[1] = Math.max(mm[1], f);
        }
      }
      return out;
    };
    const tight = { elbowMinDeg: 10, elbowMaxDeg: 18, kneeMinDeg: 12, kneeMaxDeg: 30 };
    const free = await range({});
    const limited = await range(tight);
    const tol = 2;
    let worstOver = -Infinity, freeOver = -Infinity;
    for (const [name] of hinges) {
      const [lo, hi] = name.endsWith('Arm') ? [tight.elbowMinDeg, tight.elbowMaxDeg] : [tight.kneeMinDeg, tight.kneeMaxDeg];
      const [a, b] = limited.get(name) as [number, number];
      const [fa, fb] = free.get(name) as [number, number];
      worstOver = Math.max(worstOver, lo - a, b - hi);
      freeOver = Math.max(freeOver, lo - fa, fb - hi);
      console.log(`[physicalReaction limits] ${name}: limits [${lo}, ${hi}] deg, seen [${a.toFixed(1)}, ${b.toFixed(1)}]; with the default limits [${fa.toFixed(1)}, ${fb.toFixed(1)}]`);
    }
    expect(freeOver).toBeGreaterThan(tol); // the push does drive the hinges past the tight limits
    expect(worstOver).toBeLessThan(tol);
  });

  test('two runs give the same bits', async () => {
    const runs: Float32Array[][] = [];
    for (let k = 0; k < 2; k++) {
      const rig = await makeReactionRig({ mode: 'fullBody' });
      for (let i = 0; i < 20; i++) rig.step();
      hit(rig, 'upperChest', [10, 0, -50]);
      const poses: Float32Array[] = [];
      for (let i = 0; i < 70; i++) {
        rig.step();
        poses.push(new Float32Array(rig.coordinator.finalPose.r), new Float32Array(rig.coordinator.finalPose.t));
      }
      runs.push(poses);
    }
    for (let i = 0; i < runs[0].length; i++) expect(Buffer.from(runs[1][i].buffer).equals(Buffer.from(runs[0][i].buffer))).toBe(true);
  });

  test('a snapshot taken mid-reaction and restored (here or in a fresh character) replays the rest', async () => {
    const rig = await makeReactionRig({ mode: 'upperBody' });
    for (let i = 0; i < 20; i++) rig.step();
    hit(rig, 'chest', FRONT_PUSH);
    for (let i = 0; i < 15; i++) rig.step();
    hit(rig, 'leftLowerArm', [0, 20, 0]); // a second impulse into the same reaction
    for (let i = 0; i < 5; i++) rig.step();
    expect(rig.coordinator.status('react')).toBe('reacting');
    const snap = rig.coordinator.snapshot(), frame = rig.frame;
    const record = (r: ReactionRig): Float32Array[] => {
      const out: Float32Array[] = [];
      for (let i = 0; i < 50; i++) {
        r.step();
        out.push(new Float32Array(r.coordinator.finalPose.r));
      }
      return out;
    };
    const first = record(rig);
    rig.coordinator.restore(snap);
    rig.frame = frame;
    const again = record(rig);
    const fresh = await makeReactionRig({ mode: 'upperBody' });
    fresh.coordinator.restore(snap);
    fresh.frame = frame;
    const elsewhere = record(fresh);
    let moved = 0;
    for (let i = 0; i < first.length; i++) {
      expect(Buffer.from(again[i].buffer).equals(Buffer.from(first[i].buffer))).toBe(true);
      expect(Buffer.from(elsewhere[i].buffer).equals(Buffer.from(first[i].buffer))).toBe(true);
      if (i > 0) moved = Math.max(moved, angleDeg(first[i], 4 * 2, first[i - 1], 4 * 2));
    }
    expect(moved).toBeGreaterThan(0); // the replayed part is still moving
  });

  test('an impulse naming a joint goes to that joint\'s body; an unknown name falls back to the nearest', async () => {
    const headTurn = async (joint?: string): Promise<{ deg: number; codes: string[] }> => {
      const rig = await makeReactionRig({ mode: 'upperBody' });
      for (let i = 0; i < 20; i++) rig.step();
      const m = modelSpace(rig.skeleton, rig.coordinator.finalPose.t, rig.coordinator.finalPose.r);
      const point = worldPoint(rig.root, m.t, rig.skeleton.humanoid.chest as number);
      rig.coordinator.send('react', { type: 'impulse', data: { point, impulse: [0, 0, -8], ...(joint ? { joint } : {}) } });
      const head = rig.skeleton.humanoid.head as number;
      let deg = 0;
      for (let i = 0; i < 20; i++) {
        rig.step();
        deg = Math.max(deg, angleDeg(rig.coordinator.finalPose.r, 4 * head, rig.reference.finalPose.r, 4 * head));
      }
      return { deg, codes: rig.coordinator.diagnostics().map((d) => d.code) };
    };
    const nearest = await headTurn(), named = await headTurn('head'), unknown = await headTurn('noSuchJoint');
    console.log(`[physicalReaction joint] head's local turn: ${nearest.deg.toFixed(2)} deg hit at the chest, ${named.deg.toFixed(2)} deg with joint "head"`);
    expect(named.deg).toBeGreaterThan(2 * nearest.deg);
    expect(unknown.deg).toBe(nearest.deg);
    expect(unknown.codes).toEqual(['choreographer/bad-message']);
  });

  test('a NaN or infinite impulse is refused with a diagnostic; direct calls are defended too', async () => {
    const rig = await makeReactionRig({});
    for (let i = 0; i < 5; i++) rig.step();
    expect(rig.coordinator.send('react', { type: 'impulse', data: { point: [Number.NaN, 1, 0], impulse: [0, 0, -50] } })).toBe(false);
    expect(rig.coordinator.send('react', { type: 'impulse', data: { point: [0, 1, 0], impulse: [0, Number.POSITIVE_INFINITY, 0] } })).toBe(false);
    expect(rig.coordinator.diagnostics().map((d) => d.code)).toEqual(['choreographer/bad-message', 'choreographer/bad-message']);
    rig.step();
    expect(rig.coordinator.status('react')).toBe('idle');
    expect(Buffer.from(rig.coordinator.finalPose.r.buffer).equals(Buffer.from(rig.reference.finalPose.r.buffer))).toBe(true);
    // receive() called directly (broadcasts and direct calls bypass the schema)
    const sk = createBuiltinSkeleton();
    const reports: Diagnostic[] = [];
    const bind: BindContext = {
      skeleton: sk, clips: createClipLibrary([]), mask: namedMask(sk, 'fullBody'), id: 'r',
      paramIndex: () => -1, clip: () => undefined, report: (d) => reports.push(d), morphTargets: [], morphWeights: new Float32Array(0), ...sharedBindServices(new CoordinatorShared(), sk, 'test'),
    };
    const c = createPhysicalReactionType(await rapier()).create(PhysicalReactionParamsSchema.parse({}), bind);
    c.receive({ type: 'impulse', data: { point: [0, Number.NaN, 0], impulse: [1, 0, 0] } });
    expect((c.state as PhysicalReactionState).pending).toBe(false);
    expect(reports.map((d) => d.code)).toEqual(['choreographer/bad-message']);
  });

  test('without Rapier the stand-in reports physics-unavailable and passes its input through', () => {
    const skeleton = createBuiltinSkeleton();
    const clips = createClipLibrary(createBuiltinClips(skeleton));
    const registry = createPoseNodeRegistry(createChoreographerRegistry([clipPlayerType, physicalReactionUnavailableType]), [], []);
    const doc = {
      kind: 'posegraph', schemaVersion: 1,
      nodes: [
        { id: 'clip', type: 'choreographer', choreographer: 'clipPlayer', params: { clip: 'idle' } },
        { id: 'react', type: 'choreographer', choreographer: 'physicalReaction', params: { mode: 'fullBody' } },
        { id: 'output', type: 'output' },
      ],
      edges: [{ from: 'clip', to: 'react' }, { from: 'react', to: 'output' }],
    };
    const make = (d: unknown) => {
      const v = validatePoseGraph(d as PoseGraphDef, registry, skeleton);
      if (!v.ok) throw new Error(JSON.stringify(v.diagnostics));
      return createCoordinator(compilePoseGraph(v.graph, registry, skeleton), { registry, skeleton, clips });
    };
    const c = make(doc);
    const ref = make({ ...doc, nodes: [doc.nodes[0], doc.nodes[2]], edges: [{ from: 'clip', to: 'output' }] });
    expect(c.diagnostics().map((d) => d.code)).toContain('choreographer/physics-unavailable');
    const root: RootState = { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
    expect(c.send('react', { type: 'impulse', data: { point: [0, 1.2, 0], impulse: [0, 0, -50] } })).toBe(true);
    for (let f = 0; f < 10; f++) {
      c.update({ dt: DT, time: f * DT, frame: f }, root, { next: () => 0.5 });
      ref.update({ dt: DT, time: f * DT, frame: f }, root, { next: () => 0.5 });
      expect(Buffer.from(c.finalPose.r.buffer).equals(Buffer.from(ref.finalPose.r.buffer))).toBe(true);
    }
    expect(c.status('react')).toBe('idle');
    expect(allFinite(c.finalPose.t, c.finalPose.r)).toBe(true);
  });
});
