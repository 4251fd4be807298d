/**
 * The three.js CCDIKSolver adapter: idle, it passes its input through bit for bit; asked to
 * reach a point within the arm's reach it brings the hand there (a few cm), keeps the elbow
 * within its limit, lets go again after `stop`, and restores from a snapshot mid-fade.
 */
import { Euler, Quaternion } from 'three';
import { describe, expect, test } from 'vitest';
import { computeWorldTransforms } from '../../../src/core/skeleton/index.ts';
import { chain, makeAdapterWorld, sameBits, Stepper, type AdapterWorld } from './rig.ts';
import type { Coordinator, RootState } from '../../../src/core/coordinator/index.ts';

const POSITION: [number, number, number] = [2, 0, -1];
const HEADING = 0.7;

/** World position of joint j in a coordinator's final pose. */
function worldOf(w: AdapterWorld, c: Coordinator, root: RootState, j: number): [number, number, number] {
  const n = w.skeleton.parents.length;
  const t = new Float64Array(3 * n), r = new Float64Array(4 * n);
  computeWorldTransforms(w.skeleton, c.finalPose.t, c.finalPose.r, t, r);
  const cs = Math.cos(root.heading), sn = Math.sin(root.heading), x = t[3 * j], y = t[3 * j + 1], z = t[3 * j + 2];
  return [root.position[0] + cs * x + sn * z, root.position[1] + y, root.position[2] - sn * x + cs * z];
}

/** The elbow's bend as the solver limits it: the Y angle of the local rotation's XYZ Euler angles, degrees. */
function elbowEulerY(r: Float32Array, j: number): number {
  const e = new Euler().setFromQuaternion(new Quaternion(r[4 * j], r[4 * j + 1], r[4 * j + 2], r[4 * j + 3]), 'XYZ');
  return (e.y * 180) / Math.PI;
}

function setup(params: Record<string, unknown> = {}) {
  const w = makeAdapterWorld();
  const c = w.coordinator(chain(
    { id: 'clip', choreographer: 'clipPlayer', params: { clip: 'idle' } },
    { id: 'ik', choreographer: 'threeCcdIk', params },
  ));
  const ref = w.coordinator(chain({ id: 'clip', choreographer: 'clipPlayer', params: { clip: 'idle' } }));
  const run = new Stepper([c, ref], POSITION, HEADING);
  const h = w.skeleton.humanoid;
  // A point in front of the right shoulder, down a little: 0.45 m away, within the 0.58 m arm.
  const shoulder = worldOf(w, ref, run.root, h.rightUpperArm as number);
  const fwd = [Math.sin(HEADING), 0, Math.cos(HEADING)];
  const target: [number, number, number] = [shoulder[0] + 0.42 * fwd[0], shoulder[1] - 0.15, shoulder[2] + 0.42 * fwd[2]];
  return { w, c, ref, run, target, hand: h.rightHand as number };
}

describe('threeCcdIk', () => {
  test('idle it passes its input through; reaching, the hand gets to the target; after stop it lets go', () => {
    const { w, c, ref, run, target, hand } = setup();
    for (let i = 0; i < 10; i++) {
      run.step();
      expect(sameBits(c.finalPose.r, ref.finalPose.r)).toBe(true);
    }
    expect(c.status('ik')).toBe('idle');
    const dist = (co: Coordinator) => Math.hypot(...worldOf(w, co, run.root, hand).map((v, k) => v - target[k]));
    const before = dist(ref);
    expect(c.send('ik', { type: 'reachFor', data: { target } })).toBe(true);
    let worstAfterFade = 0, elbowMax = -Infinity;
    const elbow = w.skeleton.humanoid.rightLowerArm as number;
    for (let i = 0; i < 40; i++) {
      run.step();
      if (i >= 16) worstAfterFade = Math.max(worstAfterFade, dist(c)); // fadeTime 0.25 s = 15 frames
      const r = c.finalPose.r;
      elbowMax = Math.max(elbowMax, elbowEulerY(r, elbow));
    }
    console.log(`[threeCcdIk] hand to target: ${(before * 100).toFixed(1)} cm without IK, at most ${(worstAfterFade * 100).toFixed(2)} cm once faded in; elbow flexion up to ${elbowMax.toFixed(1)} deg (limit 150)`);
    expect(c.status('ik')).toBe('reaching');
    expect(before).toBeGreaterThan(0.15);
    expect(worstAfterFade).toBeLessThan(0.03);
    expect(elbowMax).toBeLessThan(150.5);
    c.send('ik', { type: 'stop' });
    run.step(16);
    expect(c.status('ik')).toBe('idle');
    run.step();
    expect(sameBits(c.finalPose.r, ref.finalPose.r)).toBe(true);
    expect(c.diagnostics()).toEqual([]);
  });

  test('the elbow limit (the link\'s rotationMax) holds when the target is out of the way', () => {
    const { w, c, run, target } = setup({ elbowMaxDeg: 30 });
    c.send('ik', { type: 'reachFor', data: { target: [target[0], target[1] + 0.1, target[2]] } });
    let elbowMax = -Infinity;
    const elbow = w.skeleton.humanoid.rightLowerArm as number;
    for (let i = 0; i < 30; i++) {
      run.step();
      const r = c.finalPose.r;
      elbowMax = Math.max(elbowMax, elbowEulerY(r, elbow));
    }
    console.log(`[threeCcdIk] elbow flexion with a 30 deg limit: up to ${elbowMax.toFixed(2)} deg`);
    expect(elbowMax).toBeLessThan(30.5);
  });

  test('a snapshot restored mid-fade replays the same bits; a NaN target is refused', () => {
    const { c, run, target } = setup();
    run.step(5);
    c.send('ik', { type: 'reachFor', data: { target } });
    run.step(6);
    const snap = c.snapshot(), frame = run.frame;
    const record = (): Float32Array[] => Array.from({ length: 20 }, () => {
      run.step();
      return new Float32Array(c.finalPose.r);
    });
    const first = record();
    c.restore(snap);
    run.frame = frame;
    const again = record();
    for (let i = 0; i < first.length; i++) expect(sameBits(again[i], first[i])).toBe(true);
    expect(c.send('ik', { type: 'reachFor', data: { target: [0, Number.NaN, 0] } })).toBe(false);
    expect(c.diagnostics().map((d) => d.code)).toEqual(['choreographer/bad-message']);
  });
});
