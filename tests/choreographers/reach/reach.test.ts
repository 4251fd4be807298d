/**
 * The reach choreographer: random reachable targets reached within 2 cm in under a second,
 * limits never violated (reachable and unreachable targets), unreachable targets pointed at,
 * damping, statuses, stop's fade, bad targets and snapshot/restore.
 */
import { CoordinatorShared, sharedBindServices } from '../../../src/core/coordinator/index.ts';
import { describe, expect, test } from 'vitest';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import type { BindContext } from '../../../src/core/coordinator/index.ts';
import type { Diagnostic } from '../../../src/core/diagnostics/index.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { ReachParamsSchema, reachType } from '../../../src/choreographers/reach/index.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';
import { mulberry32, uniform } from '../../helpers/rng.ts';
import {
  armAngles, armAxes, armJoints, DT, handModelPosition, LIMITS, makeReachRig, modelToWorld, randomArm, RAD, restModelPosition, type ReachRig,
} from './reach-rig.ts';

const EPS = 0.01; // degrees

function dist(a: readonly number[], b: readonly number[]): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Expects the final pose's arm inside the default limits. */
function expectInsideLimits(rig: ReachRig): void {
  const a = armAngles(rig.skeleton, rig.coordinator.finalPose.r);
  expect(a.shoulderSwing).toBeLessThanOrEqual(LIMITS.shoulderSwing + EPS);
  expect(Math.abs(a.shoulderTwist)).toBeLessThanOrEqual(LIMITS.shoulderTwist + EPS);
  expect(a.upperSwing).toBeLessThanOrEqual(LIMITS.upperSwing + EPS);
  expect(Math.abs(a.upperTwist)).toBeLessThanOrEqual(LIMITS.upperTwist + EPS);
  expect(a.elbowOffAxis).toBeLessThanOrEqual(EPS);
  expect(a.elbow).toBeGreaterThanOrEqual(LIMITS.elbowMin - EPS);
  expect(a.elbow).toBeLessThanOrEqual(LIMITS.elbowMax + EPS);
}

/** A random root placement. */
function placeRoot(rig: ReachRig, rng: () => number): void {
  rig.root.position[0] = uniform(rng, -5, 5);
  rig.root.position[2] = uniform(rng, -5, 5);
  rig.root.heading = uniform(rng, -Math.PI, Math.PI);
}

describe('reach over random reachable targets', () => {
  for (const [label, makeSkeleton, count] of [['built-in skeleton', createBuiltinSkeleton, 120], ['reference humanoid', createReferenceHumanoid, 40]] as const) {
    test(`the hand reaches each of ${count} random in-limit arm configurations within 2 cm in under 60 frames (${label})`, () => {
      const rng = mulberry32(2024);
      let worstDist = 0, worstFrames = 0;
      for (let k = 0; k < count; k++) {
        const rig = makeReachRig({}, makeSkeleton());
        placeRoot(rig, rng);
        const arm = randomArm(rng, rig.skeleton);
        const target = modelToWorld(rig.root, handModelPosition(rig.skeleton, arm));
        rig.reachFor(target);
        const hand = armJoints(rig.skeleton)[3];
        let reachedAt = -1, d = Infinity;
        for (let f = 0; f < 60; f++) {
          rig.run(1);
          expectInsideLimits(rig);
          d = dist(rig.worldPos(hand), target);
          if (reachedAt < 0 && d <= 0.02) reachedAt = f + 1;
        }
        worstDist = Math.max(worstDist, d);
        worstFrames = Math.max(worstFrames, reachedAt < 0 ? Infinity : reachedAt);
        expect(reachedAt, `target ${k}: ${d.toFixed(4)} m after 60 frames`).toBeGreaterThan(0);
      }
      console.log(`reachable (${label}): worst distance after 60 frames ${(worstDist * 100).toFixed(3)} cm, worst frames to 2 cm ${worstFrames}`);
      expect(worstDist).toBeLessThanOrEqual(0.02);
      expect(worstFrames).toBeLessThan(60);
    });
  }
});

describe('reach limits and damping', () => {
  test('over 150 random targets, reachable or not, every frame stays inside the limits and within the angular speed limit', () => {
    const rng = mulberry32(99);
    const rig = makeReachRig({ maxJointSpeedDeg: 360 });
    const joints = armJoints(rig.skeleton).slice(0, 3);
    const prev = rig.coordinator.finalPose.r.slice();
    let worstStep = 0, frames = 0;
    for (let k = 0; k < 150; k++) {
      placeRoot(rig, rng);
      const m: [number, number, number] = [uniform(rng, -2, 2), uniform(rng, -0.5, 2.5), uniform(rng, -2, 2)];
      rig.reachFor(modelToWorld(rig.root, m));
      const n = 1 + Math.floor(rng() * 40);
      for (let f = 0; f < n; f++) {
        prev.set(rig.coordinator.finalPose.r);
        rig.run(1);
        expectInsideLimits(rig);
        if (frames > 0) for (const j of joints) worstStep = Math.max(worstStep, quatAngleDeg(prev, 4 * j, rig.coordinator.finalPose.r, 4 * j));
        frames++;
      }
    }
    console.log(`limits: ${frames} frames checked; largest per-frame joint turn ${worstStep.toFixed(3)} deg (limit ${(360 * DT).toFixed(3)})`);
    expect(worstStep).toBeLessThanOrEqual(360 * DT + 0.01);
    expect(worstStep).toBeGreaterThan(360 * DT - 0.5); // the damping was active
  });

  test('an unreachable target in reach of the arm\'s cone is pointed at (under 2 degrees) and reported outOfRange', () => {
    const rng = mulberry32(5);
    let worst = 0;
    for (let k = 0; k < 60; k++) {
      const rig = makeReachRig();
      placeRoot(rig, rng);
      const [, upper, , hand] = armJoints(rig.skeleton);
      const b = armAxes(rig.skeleton).bone[1];
      // a direction within 100 degrees of the upper arm's rest direction, 1 to 3 m from the shoulder
      let d: number[];
      do {
        const z = 2 * rng() - 1, ph = 2 * Math.PI * rng(), r = Math.sqrt(1 - z * z);
        d = [r * Math.cos(ph), r * Math.sin(ph), z];
      } while (d[0] * b[0] + d[1] * b[1] + d[2] * b[2] < Math.cos(100 / RAD));
      const L = uniform(rng, 1, 3);
      const shoulderModel = restModelPosition(rig.skeleton, upper);
      const target = modelToWorld(rig.root, [shoulderModel[0] + L * d[0], shoulderModel[1] + L * d[1], shoulderModel[2] + L * d[2]]);
      rig.reachFor(target);
      rig.run(60);
      const u = rig.worldPos(upper), h = rig.worldPos(hand);
      const a = [h[0] - u[0], h[1] - u[1], h[2] - u[2]], t = [target[0] - u[0], target[1] - u[1], target[2] - u[2]];
      const cos = (a[0] * t[0] + a[1] * t[1] + a[2] * t[2]) / (Math.hypot(a[0], a[1], a[2]) * Math.hypot(t[0], t[1], t[2]));
      const angle = Math.acos(Math.min(1, cos)) * RAD;
      worst = Math.max(worst, angle);
      expect(rig.coordinator.status('reach')).toBe('outOfRange');
      expectInsideLimits(rig);
    }
    console.log(`unreachable: worst angle between shoulder->hand and shoulder->target ${worst.toFixed(4)} deg`);
    expect(worst).toBeLessThan(2);
  });
});

describe('reach relaxation', () => {
  test('relaxation draws a held reach toward the comfortable pose (arm down and forward) without losing the target', () => {
    const rng = mulberry32(31);
    let better = 0;
    const n = 20;
    for (let k = 0; k < n; k++) {
      const arm = randomArm(rng, makeReachRig().skeleton);
      const result = [0, 0.05].map((relaxation) => {
        const rig = makeReachRig({ relaxation });
        const [, upper, lower, hand] = armJoints(rig.skeleton);
        const target = modelToWorld(rig.root, handModelPosition(rig.skeleton, arm));
        rig.reachFor(target);
        rig.run(180);
        const u = rig.worldPos(upper), e = rig.worldPos(lower);
        const d = [e[0] - u[0], e[1] - u[1], e[2] - u[2]], comfort = [-0.15, -1, 0.3];
        const cos = (d[0] * comfort[0] + d[1] * comfort[1] + d[2] * comfort[2]) / (Math.hypot(d[0], d[1], d[2]) * Math.hypot(comfort[0], comfort[1], comfort[2]));
        return { off: Math.acos(Math.min(1, cos)) * RAD, error: dist(rig.worldPos(hand), target) };
      });
      expect(result[1].error).toBeLessThanOrEqual(0.01 + 1e-6);
      if (result[1].off < result[0].off - 0.5) better++;
    }
    console.log(`relaxation: the upper arm is nearer its comfortable direction in ${better} of ${n} held reaches`);
    expect(better).toBeGreaterThanOrEqual(n / 2);
  });
});

describe('reach status, stop and messages', () => {
  /** A rig reaching for a reachable target in front of the right shoulder. */
  function reachingRig(params: Record<string, unknown> = {}): { rig: ReachRig; target: [number, number, number] } {
    const rig = makeReachRig(params);
    const u = restModelPosition(rig.skeleton, armJoints(rig.skeleton)[1]);
    const target: [number, number, number] = [u[0] - 0.1, u[1] - 0.2, u[2] + 0.4];
    rig.reachFor(target);
    return { rig, target };
  }

  test('statuses go idle -> reaching -> reached for a reachable target', () => {
    const rig = makeReachRig();
    rig.run(1);
    const seen = [rig.coordinator.status('reach')];
    const u = restModelPosition(rig.skeleton, armJoints(rig.skeleton)[1]);
    rig.reachFor([u[0] - 0.1, u[1] - 0.2, u[2] + 0.4]);
    for (let f = 0; f < 90; f++) {
      rig.run(1);
      const s = rig.coordinator.status('reach');
      if (seen[seen.length - 1] !== s) seen.push(s);
    }
    expect(seen).toEqual(['idle', 'reaching', 'reached']);
  });

  test('stop fades the arm back to its input over fadeTime, then reports idle', () => {
    const fadeTime = 0.5;
    const { rig } = reachingRig({ fadeTime });
    rig.run(60);
    expect(rig.coordinator.status('reach')).toBe('reached');
    const upper = armJoints(rig.skeleton)[1];
    const away = quatAngleDeg(rig.coordinator.finalPose.r, 4 * upper, rig.input.r, 4 * upper);
    expect(away).toBeGreaterThan(30);
    expect(rig.coordinator.send('reach', { type: 'stop', data: {} })).toBe(true);
    const angles: number[] = [];
    let frames = 0;
    for (; frames < 120; frames++) {
      rig.run(1);
      angles.push(quatAngleDeg(rig.coordinator.finalPose.r, 4 * upper, rig.input.r, 4 * upper));
      if (rig.coordinator.status('reach') === 'idle') break;
      expect(rig.coordinator.status('reach')).toBe('releasing');
    }
    console.log(`stop: idle after ${frames + 1} frames (fadeTime ${fadeTime} s = ${fadeTime / DT} frames); angle from input ${away.toFixed(1)} -> ${angles[angles.length - 1].toFixed(4)} deg`);
    expect(Math.abs((frames + 1) - fadeTime / DT)).toBeLessThanOrEqual(1);
    for (let i = 1; i < angles.length; i++) expect(angles[i]).toBeLessThanOrEqual(angles[i - 1] + 1e-6);
    expect(Array.from(rig.coordinator.finalPose.r)).toEqual(Array.from(rig.input.r));
  });

  test('a NaN or infinite target sent through the coordinator is refused with a diagnostic', () => {
    const rig = makeReachRig();
    for (const bad of [[NaN, 1, 1], [0, Infinity, 1], [0, 1, -Infinity]]) {
      rig.coordinator.clearDiagnostics();
      expect(rig.coordinator.send('reach', { type: 'reachFor', data: { target: bad } })).toBe(false);
      expect(rig.coordinator.diagnostics().map((d) => d.code)).toEqual(['choreographer/bad-message']);
    }
    rig.run(5);
    expect(rig.coordinator.status('reach')).toBe('idle');
    expect(Array.from(rig.coordinator.finalPose.r)).toEqual(Array.from(rig.input.r));
  });

  test('a NaN target given directly to receive is ignored with a diagnostic and never reaches a joint', () => {
    const skeleton = createReferenceHumanoid();
    const reported: Diagnostic[] = [];
    const bind: BindContext = {
      skeleton, clips: createClipLibrary([]), mask: reachType.defaultJoints(skeleton), id: 'reach',
      paramIndex: () => -1, clip: () => undefined, report: (d) => reported.push(d), morphTargets: [], morphWeights: new Float32Array(0), ...sharedBindServices(new CoordinatorShared(), skeleton, 'test'),
    };
    const reach = reachType.create(ReachParamsSchema.parse({}), bind);
    reach.receive({ type: 'reachFor', data: { target: [-0.4, 1.2, 0.3] } });
    reach.receive({ type: 'reachFor', data: { target: [NaN, 1.2, 0.3] } });
    reach.receive({ type: 'reachFor', data: { target: [0, -Infinity, 0.3] } });
    expect(reported.map((d) => d.code)).toEqual(['choreographer/bad-message', 'choreographer/bad-message']);
    const pose = { t: skeleton.restT.slice(), r: skeleton.restR.slice(), has: new Uint8Array(skeleton.parents.length).fill(1) };
    const frame = {
      dt: DT, time: 0, frame: 0, root: { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 },
      rng: { next: () => 0.5 }, bus: { broadcast: () => undefined }, ground: { heightAt: () => 0 } as never,
      rootClaim: { active: false, owner: '', position: new Float64Array(3), heading: 0 }, params: new Float64Array(0),
    };
    for (let i = 0; i < 60; i++) {
      pose.r.set(skeleton.restR);
      reach.update(frame, pose as never);
    }
    for (const x of pose.r) expect(Number.isFinite(x)).toBe(true);
    expect(Array.from((reach.state as { target: Float64Array }).target)).toEqual([-0.4, 1.2, 0.3]);
    expect(reach.status?.()).toBe('reached');
  });

  test('restoring a snapshot taken mid-motion reproduces the same poses', () => {
    const { rig } = reachingRig();
    rig.run(8);
    const snap = rig.coordinator.snapshot();
    rig.run(30);
    const after = rig.coordinator.finalPose.r.slice();
    const status = rig.coordinator.status('reach');
    rig.coordinator.restore(snap);
    rig.run(30);
    expect(Array.from(rig.coordinator.finalPose.r)).toEqual(Array.from(after));
    expect(rig.coordinator.status('reach')).toBe(status);
    expect(Array.from(after)).not.toEqual(Array.from(rig.input.r));
  });

  test('a left reach owns the left arm by default and reaches with the left hand; given the right arm only, it reports missing joints', () => {
    const bad = makeReachRig({ side: 'left' }, undefined, ['@rightArm']);
    expect(bad.coordinator.diagnostics().map((d) => d.code)).toContain('choreographer/missing-joints');
    const rig = makeReachRig({ side: 'left' });
    expect(rig.coordinator.diagnostics()).toEqual([]);
    const [, upper, , hand] = armJoints(rig.skeleton, 'left');
    const u = restModelPosition(rig.skeleton, upper);
    const target: [number, number, number] = [u[0] + 0.1, u[1] - 0.2, u[2] + 0.4];
    rig.reachFor(target);
    rig.run(60);
    expect(dist(rig.worldPos(hand), target)).toBeLessThan(0.02);
    expect(rig.coordinator.status('reach')).toBe('reached');
  });
});
