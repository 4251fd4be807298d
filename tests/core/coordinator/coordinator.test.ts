import { describe, expect, test } from 'vitest';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import { createCoordinator, type Coordinator, type Message, type RootState } from '../../../src/core/coordinator/index.ts';
import { compilePoseGraph, validatePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import { createReferenceHumanoid, namedMask, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { createDoubleLog, figure3Doc, makeFigure3Registry, DOUBLE_ANGLE_DEG, type DoubleLog } from '../../helpers/posegraph-doubles.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';

const E = 0.001;
const DT = 1 / 60;

function makeRoot(): RootState {
  return { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
}

const rng = { next: () => 0.5 };

interface Rig {
  skeleton: SkeletonDef;
  coordinator: Coordinator;
  log: DoubleLog;
  root: RootState;
  frame: number;
  run(n: number): void;
}

/** The Figure 3 graph over test doubles, with params set at once. */
function makeFigure3Rig(params: Record<string, number> = {}, edit?: (doc: PoseGraphDef) => void): Rig {
  const skeleton = createReferenceHumanoid();
  const log = createDoubleLog();
  const registry = makeFigure3Registry(log);
  const doc = figure3Doc() as unknown as PoseGraphDef;
  edit?.(doc);
  const v = validatePoseGraph(doc, registry, skeleton);
  if (!v.ok) throw new Error(JSON.stringify(v.diagnostics));
  const coordinator = createCoordinator(compilePoseGraph(v.graph, registry, skeleton), { registry, skeleton, clips: createClipLibrary([]) });
  for (const [k, value] of Object.entries(params)) coordinator.setParamNow(k, value);
  const rig: Rig = {
    skeleton, coordinator, log, root: makeRoot(), frame: 0,
    run(n) {
      for (let i = 0; i < n; i++) {
        coordinator.update({ dt: DT, time: rig.frame * DT, frame: rig.frame }, rig.root, rng);
        rig.frame++;
      }
    },
  };
  return rig;
}

/** The angle in degrees between the final pose's joint j and the double's pose for `type`. */
function offFromDouble(rig: Rig, j: number, type: keyof typeof DOUBLE_ANGLE_DEG): number {
  const half = (DOUBLE_ANGLE_DEG[type] * Math.PI) / 360;
  const expected = new Float64Array([0, 0, Math.sin(half), Math.cos(half)]); // rest is identity here
  return quatAngleDeg(rig.coordinator.finalPose.r, 4 * j, expected, 0);
}

describe('the coordinator over the Figure 3 graph', () => {
  test('the Figure 3 fixture validates, compiles and runs with the six test doubles', () => {
    const rig = makeFigure3Rig();
    rig.run(3);
    expect(rig.coordinator.choreographerIds()).toEqual(['locomotion', 'sit', 'gesture', 'gaze', 'reach', 'ragdoll']);
    expect(rig.log.choreographers.get('locomotion')?.state.updates).toBe(3);
    for (let i = 0; i < rig.coordinator.finalPose.r.length; i++) expect(Number.isFinite(rig.coordinator.finalPose.r[i])).toBe(true);
  });

  test('with wg = 1-e the upper body follows the gesture while the legs sit at ws = 1-e and walk at ws = e', () => {
    const upper = namedMask(createReferenceHumanoid(), 'upperBody');
    const lower = namedMask(createReferenceHumanoid(), 'lowerBody');
    for (const [ws, legs] of [[1 - E, 'sit'], [E, 'locomotion']] as const) {
      const rig = makeFigure3Rig({ wg: 1 - E, ws, wz: E, wr: E, wp: E });
      rig.run(2);
      for (let j = 0; j < upper.length; j++) {
        if (upper[j] === 1) expect(offFromDouble(rig, j, 'gesture')).toBeLessThan(0.5);
        if (lower[j] === 1) expect(offFromDouble(rig, j, legs)).toBeLessThan(0.5);
      }
    }
  });

  test('level of detail bypasses choreographers below the threshold but locomotion still drives the legs under a gesture', () => {
    const rig = makeFigure3Rig({ wg: 1 - E, ws: E, wz: E, wr: E, wp: E });
    rig.run(5);
    const c = rig.coordinator;
    expect(c.isBypassed('locomotion')).toBe(false);
    expect(c.isBypassed('gesture')).toBe(false);
    for (const id of ['sit', 'gaze', 'reach', 'ragdoll']) expect(c.isBypassed(id)).toBe(true);
    // bypassed choreographers were not updated after the first frame computed the shares
    expect(rig.log.choreographers.get('locomotion')?.state.updates).toBe(5);
    expect(rig.log.choreographers.get('gaze')?.state.updates).toBe(0);
    const leftFoot = rig.skeleton.humanoid.leftFoot as number;
    expect(offFromDouble(rig, leftFoot, 'locomotion')).toBeLessThan(0.5);
    expect(c.shareOf('locomotion')?.[leftFoot]).toBeGreaterThan(0.99);
  });

  test('a choreographer comes back from level of detail when its share rises', () => {
    const rig = makeFigure3Rig({ wg: 1 - E, ws: E, wz: E, wr: E, wp: E });
    rig.run(2);
    expect(rig.coordinator.isBypassed('reach')).toBe(true);
    rig.coordinator.setParam('wr', 1);
    rig.run(30); // rate 2/s: 0.5 s later wr is near 1
    expect(rig.coordinator.isBypassed('reach')).toBe(false);
    expect(rig.log.choreographers.get('reach')?.state.updates).toBeGreaterThan(20);
    const hand = rig.skeleton.humanoid.rightHand as number;
    expect(rig.coordinator.shareOf('reach')?.[hand]).toBeGreaterThan(0.99);
  });

  test('shares report who owns each joint after all blends', () => {
    const rig = makeFigure3Rig({ wg: 0.5, ws: E, wz: E, wr: 1 - E, wp: E });
    rig.run(1);
    const c = rig.coordinator, h = rig.skeleton.humanoid;
    const chest = h.chest as number, hand = h.rightHand as number, knee = h.leftLowerLeg as number;
    expect(Math.abs((c.shareOf('gesture')?.[chest] ?? 0) - 0.5)).toBeLessThan(0.01);
    expect(Math.abs((c.shareOf('locomotion')?.[chest] ?? 0) - 0.5)).toBeLessThan(0.01);
    expect(c.shareOf('reach')?.[hand]).toBeGreaterThan(0.99);
    expect(c.shareOf('gesture')?.[hand]).toBeLessThan(0.01);
    expect(c.shareOf('locomotion')?.[knee]).toBeGreaterThan(0.99);
    // the shares of one joint add up to one
    let sum = 0;
    for (const id of c.choreographerIds()) sum += c.shareOf(id)?.[chest] ?? 0;
    expect(Math.abs(sum - 1)).toBeLessThan(1e-5);
  });
});

describe('coordinator messages, broadcasts and parameters', () => {
  test('a message reaches only the named choreographer, on the next frame', () => {
    const rig = makeFigure3Rig();
    const msg: Message = { type: 'play', data: { clip: 'wave' } };
    expect(rig.coordinator.send('gesture', msg)).toBe(true);
    expect(rig.coordinator.send('nobody', msg)).toBe(false);
    expect(rig.log.choreographers.get('gesture')?.state.received).toEqual([]);
    rig.run(1);
    for (const [id, d] of rig.log.choreographers) expect(d.state.received).toEqual(id === 'gesture' ? [msg] : []);
  });

  test('a broadcast reaches every choreographer and every listener', () => {
    const rig = makeFigure3Rig();
    const heard: Message[] = [];
    const off = rig.coordinator.subscribe((m) => heard.push(m));
    const msg: Message = { type: 'IsRunning', data: { value: true } };
    rig.coordinator.broadcast(msg);
    rig.run(1);
    for (const d of rig.log.choreographers.values()) expect(d.state.broadcasts).toEqual([msg]);
    expect(heard).toEqual([msg]);
    off();
    rig.coordinator.broadcast(msg);
    rig.run(1);
    expect(heard).toHaveLength(1);
  });

  test('a probe broadcast made during a frame is delivered at the start of the next', () => {
    const rig = makeFigure3Rig({}, (doc) => {
      doc.nodes.push({ id: 'probe', type: 'probe', probe: 'distance', params: { message: 'farReach' } });
      doc.edges.push({ from: 'blend4', to: 'probe' });
    });
    const probe = rig.log.probes.get('probe');
    if (!probe) throw new Error('no probe');
    probe.fire = true;
    rig.run(1);
    expect(rig.log.choreographers.get('reach')?.state.broadcasts).toEqual([]);
    probe.fire = false;
    rig.run(1);
    expect(rig.log.choreographers.get('reach')?.state.broadcasts.map((m) => m.type)).toEqual(['farReach']);
  });

  test('a parameter moves toward its target at its rate and stays inside [e, 1-e]', () => {
    const rig = makeFigure3Rig();
    const c = rig.coordinator;
    expect(c.getParam('wg')).toBeCloseTo(E, 12);
    c.setParam('wg', 1);
    expect(c.getParamTarget('wg')).toBeCloseTo(1 - E, 12);
    rig.run(15); // 0.25 s at 2 units/s
    expect(Math.abs(c.getParam('wg') - (E + 0.5))).toBeLessThan(1e-9);
    rig.run(60);
    expect(c.getParam('wg')).toBeCloseTo(1 - E, 12);
    expect(c.setParam('nope', 1)).toBe(false);
    expect(Number.isNaN(c.getParam('nope'))).toBe(true);
  });

  test('restoring a snapshot reproduces the same final poses', () => {
    const rig = makeFigure3Rig({ wg: 0.3, ws: 0.6 });
    rig.coordinator.setParam('wz', 0.9);
    rig.run(10);
    const snap = rig.coordinator.snapshot();
    rig.run(20);
    const after = rig.coordinator.finalPose.r.slice();
    rig.coordinator.restore(snap);
    rig.frame -= 20;
    rig.run(20);
    expect(Array.from(rig.coordinator.finalPose.r)).toEqual(Array.from(after));
  });
});

describe('constant weights', () => {
  test('a graph whose weights are constants, with no parameters at all, blends every input from the first frame', () => {
    const skeleton = createReferenceHumanoid();
    const log = createDoubleLog();
    const registry = makeFigure3Registry(log);
    const doc: PoseGraphDef = {
      kind: 'posegraph', schemaVersion: 1, params: {},
      nodes: [
        { id: 'locomotion', type: 'choreographer', choreographer: 'locomotion' },
        { id: 'sit', type: 'choreographer', choreographer: 'sit' },
        { id: 'mix', type: 'blend' },
        { id: 'output', type: 'output' },
      ],
      edges: [
        { from: 'locomotion', to: 'mix', weight: 0.5 },
        { from: 'sit', to: 'mix', weight: '0.5' },
        { from: 'mix', to: 'output' },
      ],
    };
    const v = validatePoseGraph(doc, registry, skeleton);
    if (!v.ok) throw new Error(JSON.stringify(v.diagnostics));
    const c = createCoordinator(compilePoseGraph(v.graph, registry, skeleton), { registry, skeleton, clips: createClipLibrary([]) });
    c.update({ dt: DT, time: 0, frame: 0 }, makeRoot(), rng);
    // locomotion turns 10 degrees about +Z and sit 20: the even blend turns 15
    const half = (15 * Math.PI) / 360;
    expect(quatAngleDeg(c.finalPose.r, 0, new Float64Array([0, 0, Math.sin(half), Math.cos(half)]), 0)).toBeLessThan(0.01);
    expect(c.shareOf('sit')?.[0]).toBeCloseTo(0.5, 6);
  });
});
