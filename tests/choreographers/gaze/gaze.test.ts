/**
 * The gaze choreographer: reaction time, limits over random targets, the torso range while
 * running, a target crossing directly behind, bad targets, status and snapshot/restore.
 */
import { CoordinatorShared, sharedBindServices } from '../../../src/core/coordinator/index.ts';
import { describe, expect, test } from 'vitest';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import type { BindContext } from '../../../src/core/coordinator/index.ts';
import type { Diagnostic } from '../../../src/core/diagnostics/index.ts';
import { createReferenceHumanoid, computeWorldTransforms } from '../../../src/core/skeleton/index.ts';
import { DEFAULT_GAZE_CHAIN, gazeType, GazeParamsSchema } from '../../../src/choreographers/gaze/index.ts';
import { mulberry32, uniform } from '../../helpers/rng.ts';
import { DT, forwardYawDeg, makeGazeRig, offsetYawPitchDeg, type GazeRig } from './gaze-rig.ts';

const EPS_DEG = 0.01;

/** The head's model position in the rest pose. */
function headPosition(rig: GazeRig): [number, number, number] {
  const s = rig.skeleton, n = s.parents.length;
  const t = new Float64Array(3 * n), r = new Float64Array(4 * n);
  computeWorldTransforms(s, s.restT, s.restR, t, r);
  const h = s.humanoid.head as number;
  return [t[3 * h], t[3 * h + 1], t[3 * h + 2]];
}

/** A world point at yaw `yawDeg` (model frame, root at the origin facing +Z), 2 m from the head, level. */
function targetAtYaw(rig: GazeRig, yawDeg: number, dist = 2): [number, number, number] {
  const h = headPosition(rig), a = yawDeg / 180 * Math.PI;
  return [h[0] + dist * Math.sin(a), h[1], h[2] + dist * Math.cos(a)];
}

function gazeAt(rig: GazeRig, target: readonly number[]): void {
  expect(rig.coordinator.send('gaze', { type: 'gazeAt', data: { target } })).toBe(true);
}

function limitOf(joint: string): { yaw: number; pitch: number } {
  const spec = DEFAULT_GAZE_CHAIN.find((c) => c.joint === joint);
  if (!spec) throw new Error(joint);
  return { yaw: spec.maxYawDeg, pitch: spec.maxPitchDeg };
}

describe('gaze reaction time', () => {
  for (const reactionTime of [0.2, 0.4, 0.6]) {
    test(`the head covers 90% of a new turn in reactionTime = ${reactionTime} s (within one frame)`, () => {
      const rig = makeGazeRig({ reactionTime });
      const head = rig.skeleton.humanoid.head as number;
      gazeAt(rig, targetAtYaw(rig, 40));
      const yaws: number[] = [];
      for (let f = 0; f < 300; f++) {
        rig.run(1);
        yaws.push(forwardYawDeg(rig, head));
      }
      const final = yaws[yaws.length - 1];
      expect(Math.abs(final - 40)).toBeLessThan(0.5);
      const k = yaws.findIndex((y) => y >= 0.9 * final);
      const t90 = (k + 1) * DT; // the frame after k updates ends at (k + 1) dt
      console.log(`reactionTime ${reactionTime}: 90% at ${t90.toFixed(4)} s, final head yaw ${final.toFixed(3)} deg`);
      expect(Math.abs(t90 - reactionTime)).toBeLessThanOrEqual(DT + 1e-9);
    });
  }
});

describe('gaze limits', () => {
  /** Steps random targets (random root too) and checks every chain joint's offset each frame. */
  function checkRandomTargets(rig: GazeRig, scaleTorso: number, seed: number): Map<string, { yaw: number; pitch: number }> {
    const rng = mulberry32(seed);
    const worst = new Map<string, { yaw: number; pitch: number }>();
    const chain = DEFAULT_GAZE_CHAIN.map((c) => c.joint);
    for (let i = 0; i < 300; i++) {
      rig.root.position[0] = uniform(rng, -3, 3);
      rig.root.position[2] = uniform(rng, -3, 3);
      rig.root.heading = uniform(rng, -Math.PI, Math.PI);
      const d = uniform(rng, 0.3, 6), az = uniform(rng, -Math.PI, Math.PI), el = uniform(rng, -1.4, 1.4);
      const h = headPosition(rig);
      // A point around the head in model space, taken to world by the root.
      const mx = h[0] + d * Math.cos(el) * Math.sin(az), my = h[1] + d * Math.sin(el), mz = h[2] + d * Math.cos(el) * Math.cos(az);
      const c = Math.cos(rig.root.heading), s = Math.sin(rig.root.heading);
      gazeAt(rig, [rig.root.position[0] + c * mx + s * mz, my, rig.root.position[2] - s * mx + c * mz]);
      const frames = 1 + Math.floor(rng() * 40);
      for (let f = 0; f < frames; f++) {
        rig.run(1);
        for (const name of chain) {
          const j = rig.skeleton.humanoid[name as 'head'] as number;
          const off = offsetYawPitchDeg(rig, j);
          const lim = limitOf(name), k = ['spine', 'chest', 'upperChest'].includes(name) ? scaleTorso : 1;
          expect(Math.abs(off.yaw), `${name} yaw`).toBeLessThanOrEqual(lim.yaw * k + EPS_DEG);
          expect(off.pitch, `${name} pitch`).toBeLessThanOrEqual(lim.pitch * k + EPS_DEG);
          const w = worst.get(name) ?? { yaw: 0, pitch: 0 };
          worst.set(name, { yaw: Math.max(w.yaw, Math.abs(off.yaw)), pitch: Math.max(w.pitch, off.pitch) });
        }
      }
    }
    return worst;
  }

  test('no joint exceeds its yaw or pitch limit over 300 random targets (and the limits are reached)', () => {
    const rig = makeGazeRig({ reactionTime: 0.2 });
    const worst = checkRandomTargets(rig, 1, 11);
    console.log('largest offsets (deg):', JSON.stringify(Object.fromEntries(worst)));
    // The test exercises the clamps: the head and the eyes reach their limits.
    for (const name of ['spine', 'neck', 'head', 'leftEye']) expect(worst.get(name)!.yaw).toBeGreaterThan(limitOf(name).yaw - 0.5);
    expect(worst.get('head')!.pitch).toBeGreaterThan(limitOf('head').pitch - 0.5);
  });

  test('while IsRunning the torso joints stay within runningTorsoScale of their limits', () => {
    const rig = makeGazeRig({ reactionTime: 0.2, runningTorsoScale: 0.3 });
    rig.coordinator.broadcast({ type: 'IsRunning', data: { value: true } });
    rig.run(60); // the torso's range eases to the reduced one over the reaction time
    const worst = checkRandomTargets(rig, 0.3, 12);
    console.log('largest offsets while running (deg):', JSON.stringify(Object.fromEntries(worst)));
    expect(worst.get('chest')!.yaw).toBeGreaterThan(0.3 * limitOf('chest').yaw - 0.2);
    // Running ends: the full torso range is back.
    rig.coordinator.broadcast({ type: 'IsRunning', data: { value: false } });
    rig.root.heading = 0; rig.root.position.fill(0);
    gazeAt(rig, targetAtYaw(rig, 140));
    rig.run(120);
    expect(offsetYawPitchDeg(rig, rig.skeleton.humanoid.chest as number).yaw).toBeGreaterThan(0.3 * limitOf('chest').yaw + 5);
  });

  test('IsRunning turning on and off moves the torso smoothly while the head keeps its aim', () => {
    const rig = makeGazeRig({ reactionTime: 0.3, runningTorsoScale: 0.3 });
    const chest = rig.skeleton.humanoid.chest as number, head = rig.skeleton.humanoid.head as number;
    gazeAt(rig, targetAtYaw(rig, 90)); // within the body's reach even while running (108.5 degrees)
    rig.run(120);
    let prevChest = offsetYawPitchDeg(rig, chest).yaw, prevHead = forwardYawDeg(rig, head);
    let chestJump = 0, headDrift = 0;
    for (const value of [true, false]) {
      rig.coordinator.broadcast({ type: 'IsRunning', data: { value } });
      for (let f = 0; f < 90; f++) {
        rig.run(1);
        const c = offsetYawPitchDeg(rig, chest).yaw, h = forwardYawDeg(rig, head);
        chestJump = Math.max(chestJump, Math.abs(c - prevChest));
        headDrift = Math.max(headDrift, Math.abs(h - 90));
        prevChest = c; prevHead = h;
      }
      // its share of 90 degrees (9), or its reduced limit while running
      expect(Math.abs(prevChest - Math.min(0.1 * 90, (value ? 0.3 : 1) * limitOf('chest').yaw))).toBeLessThan(0.1);
    }
    console.log(`IsRunning toggles: largest chest change per frame ${chestJump.toFixed(3)} deg, head off its aim by at most ${headDrift.toFixed(3)} deg`);
    expect(chestJump).toBeLessThan(2);
    expect(headDrift).toBeLessThan(0.5);
    expect(prevHead).toBeGreaterThan(89.5);
  });
});

describe('gaze with a target behind', () => {
  /** Settles at `from` degrees, then sweeps to `to` at `step` degrees a frame; returns head yaws per frame. */
  function sweep(from: number, to: number, step: number, params: Record<string, unknown> = {}): number[] {
    const rig = makeGazeRig({ reactionTime: 0.3, ...params });
    const body = ['spine', 'chest', 'upperChest', 'neck', 'head'].map((b) => rig.skeleton.humanoid[b as 'head'] as number);
    // The head's turn, unwrapped: the sum of the yaw offsets of the joints spine to head.
    const headYaw = (): number => body.reduce((sum, j) => sum + offsetYawPitchDeg(rig, j).yaw, 0);
    gazeAt(rig, targetAtYaw(rig, from));
    rig.run(120);
    const yaws: number[] = [headYaw()];
    const n = Math.round(Math.abs(to - from) / step);
    for (let i = 1; i <= n; i++) {
      const a = from + (to - from) * (i / n);
      rig.coordinator.send('gaze', { type: 'gazeAt', data: { target: targetAtYaw(rig, a) } });
      rig.run(1);
      yaws.push(headYaw());
    }
    rig.run(60);
    yaws.push(headYaw());
    return yaws;
  }

  // A wide head (120 degrees) so that the chain can turn past 180 and the head is not simply held at its limit.
  const wide = { chain: [{ joint: 'neck', share: 0.3, maxYawDeg: 60, maxPitchDeg: 25 }, { joint: 'head', share: 0.7, maxYawDeg: 120, maxPitchDeg: 35 }] };
  for (const [from, to, params, label] of [[160, 200, {}, 'default'], [-160, -200, {}, 'default'], [145, 205, wide, 'wide'], [-145, -205, wide, 'wide']] as const) {
    test(`a target sweeping from ${from} to ${to} deg across directly behind keeps the head on its side (${label} chain)`, () => {
      const yaws = sweep(from, to, 0.5, params);
      const sign = Math.sign(yaws[0]);
      let maxJump = 0;
      for (let i = 1; i < yaws.length; i++) maxJump = Math.max(maxJump, Math.abs(yaws[i] - yaws[i - 1]));
      console.log(`sweep ${from} -> ${to}: head yaw ${yaws[0].toFixed(1)} .. ${yaws[yaws.length - 1].toFixed(1)}, largest frame-to-frame change ${maxJump.toFixed(3)} deg`);
      expect(Math.abs(yaws[0])).toBeGreaterThan(100);
      for (const y of yaws) expect(Math.sign(y)).toBe(sign);
      expect(maxJump).toBeLessThan(3);
      // The wide chain turns on past 180 degrees on the side it kept.
      if (label === 'wide') expect(Math.max(...yaws.map(Math.abs))).toBeGreaterThan(175);
    });
  }

  test('once the target comes round to the front on the other side, the gaze does turn to it', () => {
    const yaws = sweep(160, 230, 1); // 230 = -130: in front of the behind zone, on the right
    expect(yaws[yaws.length - 1]).toBeLessThan(-90);
  });
});

describe('gaze messages and status', () => {
  test('a NaN or infinite target sent through the coordinator is refused with a diagnostic', () => {
    const rig = makeGazeRig();
    for (const bad of [[NaN, 1, 1], [0, Infinity, 1], [0, 1, -Infinity]]) {
      rig.coordinator.clearDiagnostics();
      expect(rig.coordinator.send('gaze', { type: 'gazeAt', data: { target: bad } })).toBe(false);
      expect(rig.coordinator.diagnostics().map((d) => d.code)).toEqual(['choreographer/bad-message']);
    }
    rig.run(5);
    expect(rig.coordinator.status('gaze')).toBe('idle');
    expect(Array.from(rig.coordinator.finalPose.r)).toEqual(Array.from(rig.input.r));
  });

  test('a NaN target given directly to receive is ignored with a diagnostic and never reaches a joint', () => {
    const skeleton = createReferenceHumanoid();
    const reported: Diagnostic[] = [];
    const bind: BindContext = {
      skeleton, clips: createClipLibrary([]), mask: gazeType.defaultJoints(skeleton), id: 'gaze',
      paramIndex: () => -1, clip: () => undefined, report: (d) => reported.push(d), morphTargets: [], morphWeights: new Float32Array(0), ...sharedBindServices(new CoordinatorShared(), skeleton, 'test'),
    };
    const gaze = gazeType.create(GazeParamsSchema.parse({}), bind);
    gaze.receive({ type: 'gazeAt', data: { target: [0, 1.6, 2] } });
    gaze.receive({ type: 'gazeAt', data: { target: [NaN, 1.6, 2] } });
    gaze.receive({ type: 'gazeAt', data: { target: [0, Infinity, 2] } });
    expect(reported.map((d) => d.code)).toEqual(['choreographer/bad-message', 'choreographer/bad-message']);
    const pose = { t: skeleton.restT.slice(), r: skeleton.restR.slice(), has: new Uint8Array(skeleton.parents.length).fill(1) };
    const frame = {
      dt: DT, time: 0, frame: 0, root: { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 },
      rng: { next: () => 0.5 }, bus: { broadcast: () => undefined }, ground: { heightAt: () => 0 } as never,
      rootClaim: { active: false, owner: '', position: new Float64Array(3), heading: 0 }, params: new Float64Array(0),
    };
    for (let i = 0; i < 30; i++) {
      pose.r.set(skeleton.restR);
      gaze.update(frame, pose as never);
    }
    for (const x of pose.r) expect(Number.isFinite(x)).toBe(true);
    expect((gaze.state as { target: Float64Array }).target[0]).toBe(0);
  });

  test('status goes idle -> tracking -> onTarget, and stop eases back to zero offsets and idle', () => {
    const rig = makeGazeRig({ reactionTime: 0.4 });
    const head = rig.skeleton.humanoid.head as number;
    rig.run(1);
    expect(rig.coordinator.status('gaze')).toBe('idle');
    gazeAt(rig, targetAtYaw(rig, -60));
    const seen: string[] = [];
    for (let i = 0; i < 90; i++) {
      rig.run(1);
      const s = rig.coordinator.status('gaze')!;
      if (seen[seen.length - 1] !== s) seen.push(s);
    }
    expect(seen).toEqual(['tracking', 'onTarget']);
    const before = forwardYawDeg(rig, head);
    expect(before).toBeLessThan(-55);
    rig.coordinator.send('gaze', { type: 'stop', data: {} });
    rig.run(24); // 0.4 s: 90% of the way back
    expect(Math.abs(forwardYawDeg(rig, head))).toBeLessThan(0.11 * Math.abs(before));
    rig.run(120);
    expect(rig.coordinator.status('gaze')).toBe('idle');
    expect(Math.abs(forwardYawDeg(rig, head))).toBeLessThan(0.5);
  });

  test('restoring a snapshot taken mid-motion reproduces the same poses', () => {
    const rig = makeGazeRig({ reactionTime: 0.5 });
    gazeAt(rig, targetAtYaw(rig, 120));
    rig.coordinator.broadcast({ type: 'IsRunning', data: { value: true } });
    rig.run(10);
    const snap = rig.coordinator.snapshot();
    gazeAt(rig, [3, 0.2, -1]);
    rig.run(20);
    const after = rig.coordinator.finalPose.r.slice();
    const status = rig.coordinator.status('gaze');
    rig.coordinator.restore(snap);
    gazeAt(rig, [3, 0.2, -1]);
    rig.run(20);
    expect(Array.from(rig.coordinator.finalPose.r)).toEqual(Array.from(after));
    expect(rig.coordinator.status('gaze')).toBe(status);
    // and the motion was real: the restored run is not the input pose
    expect(Array.from(after)).not.toEqual(Array.from(rig.input.r));
  });

  test('the built-in skeleton and the reference humanoid both have the default chain with eyes', () => {
    for (const s of [createBuiltinSkeleton(), createReferenceHumanoid()]) {
      const mask = gazeType.defaultJoints(s);
      expect(mask.reduce((a, b) => a + b, 0)).toBe(7);
    }
  });
});
