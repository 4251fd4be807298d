/**
 * The jump choreographer: for 0.5, 1.5 and 2.5 m the root lands within 1 cm of the target at
 * the land event, the toes stand still before take-off and after landing (< 2 cm), the
 * flight is continuous, the hips fly one ballistic arc, one clip for all distances; events
 * and status, a jump too far, allocation and snapshot/restore.
 */
import { describe, expect, test } from 'vitest';
import { J_TIME, J_WARP, jumpType, type JumpState } from '../../../src/choreographers/jump/index.ts';
import { copyPlainState, type Message } from '../../../src/core/coordinator/index.ts';
import { builtin, dist3, DT, expectNoAllocation, makeRig, send, worldJoint, type Rig } from '../gesture/harness.ts';

const state = (rig: Rig): JumpState => rig.chor.state as JumpState;
const eventNames = (msgs: readonly Message[]): string[] =>
  msgs.map((m) => (m.type === 'clipEvent' ? (m.data as { event: string }).event : m.type));

interface JumpRecord {
  landError: number;
  slideBefore: number;
  slideAfter: number;
  worstStepExcess: number;
  flightTime: number;
  arcError: number;
}

/** Jumps `distance` m along `heading` (the root already faces it) and measures the bars. */
function measureJump(distance: number, heading: number, start: [number, number, number]): JumpRecord {
  const { skeleton } = builtin();
  const rig = makeRig(jumpType);
  rig.root.position.set(start);
  rig.root.heading = heading;
  const target = [start[0] + distance * Math.sin(heading), start[1], start[2] + distance * Math.cos(heading)];
  send(jumpType, rig, 'jump', { target });
  const toes = [skeleton.humanoid.leftToes!, skeleton.humanoid.rightToes!];
  const hips = skeleton.humanoid.hips!;
  let phase: 'before' | 'flight' | 'after' = 'before';
  const firstBefore: number[][] = [], firstAfter: number[][] = [];
  let slideBefore = 0, slideAfter = 0, landError = NaN, worstStepExcess = -Infinity, flightFrames = 0, arcError = 0;
  let prevRoot = Array.from(rig.root.position);
  let takeoffHips = NaN;
  for (let i = 0; i < 200 && rig.chor.status!() !== 'done'; i++) {
    rig.messages.length = 0;
    rig.step();
    const names = eventNames(rig.messages);
    if (names.includes('takeoff')) { phase = 'flight'; takeoffHips = worldJoint(skeleton, rig.shadow, hips, rig.root)[1]; }
    if (names.includes('land')) { phase = 'after'; landError = dist3(rig.root.position, target); }
    const speed = distance / (0.4 * state(rig).num[J_WARP]);
    worstStepExcess = Math.max(worstStepExcess, dist3(rig.root.position, prevRoot) - (speed * DT + 0.01));
    prevRoot = Array.from(rig.root.position);
    if (phase === 'flight') {
      flightFrames++;
      // the hips on one parabola of the flight's duration: h = 4 (g T^2 / 8) u (1 - u) above take-off
      const T = 0.4 * state(rig).num[J_WARP], u = (state(rig).num[J_TIME] - 0.6) / 0.4;
      const ideal = takeoffHips + (9.81 * T * T) / 2 * u * (1 - u);
      arcError = Math.max(arcError, Math.abs(worldJoint(skeleton, rig.shadow, hips, rig.root)[1] - ideal));
    }
    for (let k = 0; k < 2; k++) {
      const p = worldJoint(skeleton, rig.shadow, toes[k], rig.root);
      if (phase === 'before' && !names.includes('takeoff')) {
        firstBefore[k] ??= p;
        slideBefore = Math.max(slideBefore, Math.hypot(p[0] - firstBefore[k][0], p[2] - firstBefore[k][2]));
      }
      if (phase === 'after') {
        firstAfter[k] ??= p;
        slideAfter = Math.max(slideAfter, Math.hypot(p[0] - firstAfter[k][0], p[2] - firstAfter[k][2]));
      }
    }
  }
  expect(rig.chor.status!()).toBe('done');
  return { landError, slideBefore, slideAfter, worstStepExcess, flightTime: flightFrames * DT, arcError };
}

describe('jump', () => {
  test('0.5, 1.5 and 2.5 m: lands within 1 cm at the land event, toes still on the ground, a continuous ballistic flight', () => {
    const records = [0.5, 1.5, 2.5].map((d, i) => measureJump(d, [0, 0.7, -2.2][i], [i, 0, -i]));
    for (const r of records) {
      expect(r.landError).toBeLessThan(0.01);
      expect(r.slideBefore).toBeLessThan(0.02);
      expect(r.slideAfter).toBeLessThan(0.02);
      expect(r.worstStepExcess).toBeLessThanOrEqual(0);
      // the hips fly the ballistic arc of that flight time (within 2 cm)
      expect(r.arcError).toBeLessThan(0.02);
    }
    // one clip for all: the short jumps fly the clip's 0.4 s, the long one flies longer
    expect(Math.abs(records[0].flightTime - 0.4)).toBeLessThan(2 * DT);
    expect(Math.abs(records[1].flightTime - 0.4)).toBeLessThan(2 * DT);
    expect(records[2].flightTime).toBeGreaterThan(0.45);
  });

  test('events, status and the root claim: jumpStarted, takeoff, land, footsteps, jumpEnded; claim released after', () => {
    const rig = makeRig(jumpType);
    expect(rig.chor.status!()).toBe('idle');
    send(jumpType, rig, 'jump', { distance: 1, heading: 0.3 });
    expect(rig.chor.status!()).toBe('jumping');
    let claimed = 0;
    for (let i = 0; i < 150; i++) { rig.step(); if (rig.frame.rootClaim.active) claimed++; }
    expect(rig.chor.status!()).toBe('done');
    expect(eventNames(rig.messages)).toEqual(['jumpStarted', 'takeoff', 'land', 'footstepLeft', 'footstepRight', 'jumpEnded']);
    // every frame from the first to the one that reaches the clip's end (1.8 s)
    expect(Math.abs(claimed - 1.8 / DT)).toBeLessThanOrEqual(2);
    expect(rig.frame.rootClaim.active).toBe(false);
    expect(Math.hypot(rig.root.position[0] - Math.sin(0.3), rig.root.position[2] - Math.cos(0.3))).toBeLessThan(0.01);
    expect(Math.abs(rig.root.heading - 0.3)).toBeLessThan(1e-9);
  });

  test('a landing point beyond maxDistance fails with a diagnostic and never moves the root', () => {
    const rig = makeRig(jumpType);
    send(jumpType, rig, 'jump', { target: [0, 0, 3.5] });
    rig.step(30);
    expect(rig.chor.status!()).toBe('failed');
    expect(rig.reports.map((d) => d.code)).toEqual(['choreographer/bad-message']);
    expect(Array.from(rig.root.position)).toEqual([0, 0, 0]);
    expect(() => jumpType.messages!.jump.parse({ target: [0, Number.NaN, 1] })).toThrow();
  });

  test('snapshot and restore mid-flight reproduce the same poses and root path', () => {
    const rig = makeRig(jumpType);
    send(jumpType, rig, 'jump', { target: [0.5, 0, 2.4] });
    rig.step(40);
    const snap = structuredClone(rig.chor.state);
    const root = { p: rig.root.position.slice(), h: rig.root.heading };
    const run = (): number[][] => {
      const out: number[][] = [];
      for (let i = 0; i < 90; i++) { rig.step(); out.push([...rig.shadow.r, ...rig.root.position, rig.root.heading]); }
      return out;
    };
    const first = run();
    copyPlainState(rig.chor.state, structuredClone(snap));
    rig.root.position.set(root.p);
    rig.root.heading = root.h;
    expect(run()).toEqual(first);
  });

  test('jumping allocates nothing per frame', async () => {
    const rig = makeRig(jumpType);
    rig.record = false;
    const jump = { type: 'jump', data: { distance: 2.5, heading: 0.2 } };
    // a request and its first frame (which reads the root and plans the flight, once per
    // jump) run before each window; the window is the jump's frames from then on
    const prepare = (): void => { rig.root.position.fill(0); rig.chor.receive(jump); rig.step(1); };
    const work = (): void => rig.step(300);
    // warm up: the first frame of a jump (once per request, so rarely hot in a test) until
    // the JIT optimizes it, then whole jumps
    for (let i = 0; i < 3000; i++) { prepare(); state(rig).phase = 'done'; }
    for (let i = 0; i < 20; i++) { prepare(); work(); }
    await expectNoAllocation(work, 300, prepare);
    expect(rig.chor.status!()).toBe('done');
  }, 60_000);
});
