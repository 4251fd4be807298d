/**
 * The sit choreographer: the seated hips within 3 cm of the seat point + hipsAboveSeat for
 * several seats and facings, the no-pop bar across its transitions, done reported, standing
 * up again and the root claim released, a seat too far, allocation and snapshot/restore.
 */
import { describe, expect, test } from 'vitest';
import { sitGeometry } from '../../../src/assets/clips/index.ts';
import { S_TIME, sitType, type SitState } from '../../../src/choreographers/sit/index.ts';
import { copyPlainState } from '../../../src/core/coordinator/index.ts';
import { createPose } from '../../../src/core/pose/index.ts';
import { maskJointList } from '../../../src/core/skeleton/index.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';
import { builtin, dist3, DT, expectNoAllocation, makeRig, send, worldJoint, type Rig } from '../gesture/harness.ts';

const state = (rig: Rig): SitState => rig.chor.state as SitState;

/** The aligned root spot for a seat (independent of the code under test: from sitGeometry). */
function alignedRoot(seat: readonly number[], facing: number): [number, number, number] {
  const g = sitGeometry(builtin().skeleton);
  const back = -g.seatPoint[2];
  return [seat[0] + back * Math.sin(facing), seat[1] - g.seatHeight, seat[2] + back * Math.cos(facing)];
}

/** Steps until status is 'done' (or a limit), returning the frames taken. */
function untilDone(rig: Rig, limit = 600): number {
  let n = 0;
  while (rig.chor.status!() !== 'done' && n < limit) { rig.step(); n++; }
  return n;
}

const SEATS: readonly { seat: [number, number, number]; facing: number }[] = [
  { seat: [0, 0.45, 0], facing: 0 },
  { seat: [2, 0.45, -1], facing: 1.2 },
  { seat: [-1.5, 0.6, 3], facing: -2.5 },
  { seat: [0.3, 0.45, 0.2], facing: Math.PI },
];

describe('sit', () => {
  test('seated, the hips joint is within 3 cm of the seat point + hipsAboveSeat, for several seats and facings', () => {
    const { skeleton } = builtin();
    const g = sitGeometry(skeleton);
    const hips = skeleton.humanoid.hips!;
    const errors: number[] = [];
    for (const { seat, facing } of SEATS) {
      const rig = makeRig(sitType);
      const a = alignedRoot(seat, facing);
      rig.root.position.set([a[0] + 0.25, a[1], a[2] - 0.2]);
      rig.root.heading = facing + 0.4;
      send(sitType, rig, 'sitDown', { seat, facing });
      const frames = untilDone(rig);
      expect(frames).toBeLessThan(600);
      expect(state(rig).phase).toBe('sitting');
      const want = [seat[0], seat[1] + g.hipsAboveSeat, seat[2]];
      for (let k = 0; k < 4; k++) {
        const at = worldJoint(skeleton, rig.shadow, hips, rig.root);
        errors.push(dist3(at, want));
        rig.step(37);
      }
      expect(dist3(rig.root.position, a)).toBeLessThan(0.01);
    }
    expect(Math.max(...errors)).toBeLessThan(0.03);
  });

  test('no joint pops through stepping, sitting down, sitting and standing up; done, standUp, claim released', () => {
    const { skeleton } = builtin();
    const rig = makeRig(sitType);
    const joints = maskJointList(rig.bind.mask);
    const a = alignedRoot([1, 0.45, 1], 0.5);
    rig.root.position.set([a[0] - 0.3, 0, a[2] + 0.2]);
    rig.root.heading = 0.1;
    rig.step();
    const prev = rig.shadow.r.slice();
    const sampleSource = (phase: string, time: number, stoodUp: boolean): Float32Array => {
      const p = createPose(skeleton);
      const name = phase === 'sittingDown' ? 'sit-down' : phase === 'sitting' ? 'sit-idle' : phase === 'standingUp' || stoodUp ? 'stand-up' : 'sit-down';
      const c = rig.bind.clip(name)!;
      const t = phase === 'standing' ? (stoodUp ? c.bound.duration : 0) : phase === 'stepping' ? 0 : time;
      c.sample({ time: Math.max(0, t) }, p);
      return p.r;
    };
    let worst = -Infinity;
    const run = (n: number): void => {
      for (let i = 0; i < n; i++) {
        const s = state(rig), phase = s.phase, time = s.num[S_TIME], stoodUp = s.stoodUp;
        rig.step();
        const now = sampleSource(phase, time, stoodUp), before = sampleSource(phase, time - DT, stoodUp);
        for (const j of joints) {
          const out = quatAngleDeg(rig.shadow.r, 4 * j, prev, 4 * j);
          worst = Math.max(worst, out - quatAngleDeg(now, 4 * j, before, 4 * j));
        }
        prev.set(rig.shadow.r);
      }
    };
    send(sitType, rig, 'sitDown', { seat: [1, 0.45, 1], facing: 0.5 });
    expect(rig.chor.status!()).toBe('sittingDown');
    let frames = 0;
    while (rig.chor.status!() !== 'done' && frames < 400) { run(1); frames++; expect(rig.frame.rootClaim.active).toBe(true); }
    expect(state(rig).phase).toBe('sitting');
    run(100);
    expect(rig.chor.status!()).toBe('done');
    send(sitType, rig, 'standUp');
    expect(rig.chor.status!()).toBe('standingUp');
    frames = 0;
    while (rig.chor.status!() !== 'done' && frames < 400) { run(1); frames++; }
    expect(state(rig).phase).toBe('standing');
    run(30);
    expect(rig.frame.rootClaim.active).toBe(false);
    expect(worst).toBeLessThanOrEqual(3);
    const events = rig.messages.filter((m) => m.type === 'clipEvent').map((m) => (m.data as { event: string }).event);
    expect(events).toEqual(['seated', 'seatLeft']);
  });

  test('standUp while sitting down stands up once seated', () => {
    const rig = makeRig(sitType);
    send(sitType, rig, 'sitDown', { seat: alignedSeat(), facing: 0 });
    rig.step(30);
    send(sitType, rig, 'standUp');
    expect(untilDone(rig, 800)).toBeLessThan(800);
    expect(state(rig).phase).toBe('standing');
  });

  test('a seat farther than maxStep fails with tooFar and claims nothing', () => {
    const rig = makeRig(sitType);
    send(sitType, rig, 'sitDown', { seat: [3, 0.45, 3], facing: 0 });
    rig.step(10);
    expect(rig.chor.status!()).toBe('failed');
    expect(state(rig).reason).toBe('tooFar');
    expect(rig.frame.rootClaim.active).toBe(false);
    expect(Array.from(rig.root.position)).toEqual([0, 0, 0]);
  });

  test('snapshot and restore mid sit-down reproduce the same poses and root', () => {
    const rig = makeRig(sitType);
    send(sitType, rig, 'sitDown', { seat: alignedSeat(), facing: 0.3 });
    rig.step(60);
    const snap = structuredClone(rig.chor.state);
    const root = rig.root.position.slice();
    const run = (): Float32Array[] => {
      const out: Float32Array[] = [];
      for (let i = 0; i < 150; i++) { rig.step(); out.push(Float32Array.from([...rig.shadow.r, ...rig.root.position])); }
      return out;
    };
    const first = run();
    rig.step(40);
    copyPlainState(rig.chor.state, structuredClone(snap));
    rig.root.position.set(root);
    const second = run();
    for (let i = 0; i < first.length; i++) expect(Array.from(second[i])).toEqual(Array.from(first[i]));
  });

  test('sitting down, sitting and standing up allocate nothing per frame', async () => {
    const rig = makeRig(sitType);
    rig.record = false;
    const sitDown = { type: 'sitDown', data: { seat: alignedSeat(), facing: 0 } };
    const standUp = { type: 'standUp', data: {} };
    const prepare = (): void => { rig.root.position.fill(0); rig.chor.receive(sitDown); };
    const work = (): void => {
      for (let i = 0; i < 1200; i++) {
        if (i === 600) rig.chor.receive(standUp);
        rig.step();
      }
    };
    for (let i = 0; i < 20; i++) { prepare(); work(); } // warm up: rare paths (a request's first frame) get optimized too
    await expectNoAllocation(work, 1200, prepare);
    expect(state(rig).phase).toBe('standing');
  }, 60_000);
});

/** A seat such that the root at the origin facing +Z is already aligned. */
function alignedSeat(): [number, number, number] {
  const g = sitGeometry(builtin().skeleton);
  return [0, g.seatHeight, g.seatPoint[2]];
}
