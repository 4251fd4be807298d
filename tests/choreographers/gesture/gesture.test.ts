/**
 * The gesture choreographer: fade weights, the end reported at the clip's duration, queue
 * order, replace, a missing clip, the no-pop bar through crossfades, allocation and
 * snapshot/restore. Built-in skeleton and clips, 60 Hz steps.
 */
import { describe, expect, test } from 'vitest';
import { gestureType, G_PROGRESS, G_TIME, G_WEIGHT, type GestureSource, type GestureState } from '../../../src/choreographers/gesture/index.ts';
import { copyPlainState, type Message } from '../../../src/core/coordinator/index.ts';
import { createPose, type Pose } from '../../../src/core/pose/index.ts';
import { maskJointList } from '../../../src/core/skeleton/index.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';
import { builtin, clonePose, DT, expectNoAllocation, makeRig, send, type Rig } from './harness.ts';

const state = (rig: Rig): GestureState => rig.chor.state as GestureState;
const ended = (msgs: readonly Message[]): string[] =>
  msgs.filter((m) => m.type === 'gestureEnded').map((m) => (m.data as { clip: string }).clip);

/** The pose a source shows at a time (hold: the frozen pose; rest: the rest clip's first frame). */
function sourcePose(rig: Rig, src: GestureSource, time: number, hold: { t: Float32Array; r: Float32Array }): Pose {
  const p = createPose(rig.bind.skeleton);
  if (src.kind === 'hold') { p.t.set(hold.t); p.r.set(hold.r); return p; }
  rig.bind.clip(src.clip)!.sample({ time: src.kind === 'rest' ? 0 : Math.max(0, time) }, p);
  return p;
}

/**
 * Steps `n` frames and checks the no-pop bar on every joint of the mask: the output's change
 * between two frames is at most the larger change of its two sources in that frame plus 3
 * degrees. Returns the worst excess over the sources' change seen (degrees).
 */
function stepCheckingPops(rig: Rig, n: number, prevOut: Pose): number {
  const joints = maskJointList(rig.bind.mask);
  let worst = -Infinity;
  for (let i = 0; i < n; i++) {
    const s = state(rig);
    const a = { ...s.a }, b = { ...s.b }, hold = { t: s.holdT.slice(), r: s.holdR.slice() };
    const ta = s.num[G_TIME], tb = s.num[G_TIME + 1];
    rig.step();
    const blending = state(rig).num[G_PROGRESS] < 1 || state(rig).num[G_WEIGHT] < 1;
    for (const j of joints) {
      const out = quatAngleDeg(rig.shadow.r, 4 * j, prevOut.r, 4 * j);
      const changeOf = (src: GestureSource, time: number): number => src.kind === 'clip'
        ? quatAngleDeg(sourcePose(rig, src, time, hold).r, 4 * j, sourcePose(rig, src, time - DT, hold).r, 4 * j) : 0;
      const src = Math.max(changeOf(b, tb), blending || a.kind === 'clip' ? changeOf(a, ta) : 0);
      worst = Math.max(worst, out - src);
    }
    prevOut.r.set(rig.shadow.r);
  }
  return worst;
}

describe('gesture', () => {
  test('the fade in follows a smooth weight from the rest pose to the clip, on the geodesic between them', () => {
    const rig = makeRig(gestureType, { fadeIn: 0.5 });
    rig.step(2);
    send(gestureType, rig, 'play', { clip: 'wave' });
    const joints = maskJointList(rig.bind.mask);
    const rest = sourcePose(rig, { kind: 'rest', clip: 'idle', ended: false, leaving: false }, 0, { t: new Float32Array(), r: new Float32Array() });
    const weights: number[] = [];
    let worstGeodesic = 0;
    for (let i = 0; i < 60; i++) {
      const tb = state(rig).num[G_TIME + 1];
      rig.step();
      const w = state(rig).num[G_WEIGHT];
      weights.push(w);
      const incoming = createPose(rig.bind.skeleton);
      rig.bind.clip('wave')!.sample({ time: tb }, incoming);
      for (const j of joints) {
        const ab = quatAngleDeg(rest.r, 4 * j, incoming.r, 4 * j);
        if (ab < 5) continue;
        const fromA = quatAngleDeg(rest.r, 4 * j, rig.shadow.r, 4 * j);
        worstGeodesic = Math.max(worstGeodesic, Math.abs(fromA - w * ab));
      }
    }
    for (let i = 1; i < weights.length; i++) expect(weights[i]).toBeGreaterThanOrEqual(weights[i - 1]);
    // never faster than the requested smoothstep over 0.5 s
    for (let i = 0; i < weights.length; i++) {
      const p = Math.min(1, ((i + 1) * DT) / 0.5);
      expect(weights[i]).toBeLessThanOrEqual(p * p * (3 - 2 * p) + 1e-9);
    }
    expect(weights[5]).toBeGreaterThan(0);
    expect(weights[5]).toBeLessThan(0.5);
    expect(weights[59]).toBe(1);
    expect(worstGeodesic).toBeLessThan(0.5);
  });

  test('gestureEnded arrives at the clip duration and status goes playing -> done', () => {
    const rig = makeRig(gestureType);
    expect(rig.chor.status!()).toBe('idle');
    send(gestureType, rig, 'play', { clip: 'nod' });
    const duration = rig.bind.clip('nod')!.bound.duration;
    let frames = 0;
    while (ended(rig.messages).length === 0 && frames < 600) {
      expect(rig.chor.status!()).toBe('playing');
      rig.step();
      frames++;
    }
    expect(Math.abs(frames * DT - duration)).toBeLessThanOrEqual(DT + 1e-9);
    expect(ended(rig.messages)).toEqual(['nod']);
    rig.step(60);
    expect(rig.chor.status!()).toBe('done');
  });

  test('queued plays run in order, each ended once; replace cuts in and drops the queue', () => {
    const rig = makeRig(gestureType, { policy: 'queue' });
    send(gestureType, rig, 'play', { clip: 'wave' });
    send(gestureType, rig, 'play', { clip: 'nod' });
    send(gestureType, rig, 'play', { clip: 'shrug' });
    expect(state(rig).queue.map((q) => q.clip)).toEqual(['nod', 'shrug']);
    rig.step(60 * 10);
    expect(ended(rig.messages)).toEqual(['wave', 'nod', 'shrug']);
    expect(rig.chor.status!()).toBe('done');

    const r2 = makeRig(gestureType, { policy: 'queue' });
    send(gestureType, r2, 'play', { clip: 'wave' });
    send(gestureType, r2, 'play', { clip: 'nod' });
    r2.step(30);
    send(gestureType, r2, 'play', { clip: 'point', policy: 'replace' });
    expect(state(r2).queue.length).toBe(0);
    expect(state(r2).b.clip).toBe('point');
    r2.step(60 * 6);
    expect(ended(r2.messages)).not.toContain('nod');
    expect(ended(r2.messages)).toContain('point');
  });

  test('the clip events are broadcast as the clip plays through them', () => {
    const rig = makeRig(gestureType);
    send(gestureType, rig, 'play', { clip: 'beat-chop' });
    rig.step(60 * 4);
    const want = (rig.bind.clip('beat-chop')!.bound.clip.events ?? []).map((e) => e.name);
    expect(want.length).toBeGreaterThan(0);
    const got = rig.messages.filter((m) => m.type === 'clipEvent').map((m) => (m.data as { event: string }).event);
    expect(got).toEqual(want);
  });

  test('a clip missing from the library: status failed, unknown-clip reported, no freeze, the next play works', () => {
    const rig = makeRig(gestureType);
    send(gestureType, rig, 'play', { clip: 'wave' });
    rig.step(20);
    const before = clonePose(rig.shadow);
    send(gestureType, rig, 'play', { clip: 'juggle', policy: 'replace' });
    expect(rig.chor.status!()).toBe('failed');
    expect(rig.reports.map((d) => d.code)).toEqual(['choreographer/unknown-clip']);
    rig.step(20);
    // the wave goes on: the pose keeps moving
    const joints = maskJointList(rig.bind.mask);
    let moved = 0;
    for (const j of joints) moved = Math.max(moved, quatAngleDeg(before.r, 4 * j, rig.shadow.r, 4 * j));
    expect(moved).toBeGreaterThan(1);
    send(gestureType, rig, 'play', { clip: 'nod', policy: 'replace' });
    expect(rig.chor.status!()).toBe('playing');
    rig.step(60 * 4);
    expect(ended(rig.messages)).toContain('nod');
  });

  test('no pops through crossfades, short fades, an interrupted crossfade and the fade to rest', () => {
    const { skeleton } = builtin();
    const rig = makeRig(gestureType, { fadeIn: 0.05, fadeOut: 0.05 });
    const prev = createPose(skeleton);
    rig.step();
    prev.r.set(rig.shadow.r);
    let worst = -Infinity;
    send(gestureType, rig, 'play', { clip: 'wave' });
    worst = Math.max(worst, stepCheckingPops(rig, 40, prev));
    send(gestureType, rig, 'play', { clip: 'point', policy: 'replace', fadeIn: 0 });
    worst = Math.max(worst, stepCheckingPops(rig, 6, prev));
    send(gestureType, rig, 'play', { clip: 'phone-to-ear', policy: 'replace', fadeIn: 0.02 });
    worst = Math.max(worst, stepCheckingPops(rig, 60 * 5, prev));
    expect(rig.chor.status!()).toBe('done');
    expect(worst).toBeLessThanOrEqual(3);
    // the rate limit is what kept it there: the bar is reached, not far below
    expect(worst).toBeGreaterThan(1);
  });

  test('snapshot and restore mid-crossfade reproduce the same poses and messages, even when the next play interrupts it', () => {
    const rig = makeRig(gestureType);
    send(gestureType, rig, 'play', { clip: 'wave' });
    send(gestureType, rig, 'play', { clip: 'nod' });
    rig.step(30);
    send(gestureType, rig, 'play', { clip: 'point', policy: 'replace' });
    rig.step(5);
    const snap = structuredClone(rig.chor.state);
    const run = (): { poses: Float32Array[]; msgs: string[] } => {
      const poses: Float32Array[] = [];
      rig.messages.length = 0;
      // first thing after the restore: interrupt the crossfade (it freezes the last output)
      send(gestureType, rig, 'play', { clip: 'beckon', policy: 'replace' });
      for (let i = 0; i < 150; i++) { rig.step(); poses.push(rig.shadow.r.slice()); }
      return { poses, msgs: rig.messages.map((m) => JSON.stringify(m)) };
    };
    const first = run();
    (rig.chor.state as GestureState).queue.push({ clip: 'shrug', fadeIn: 0.1, fadeOut: 0.1 });
    rig.step(50);
    copyState(rig, snap);
    const second = run();
    expect(second.msgs).toEqual(first.msgs);
    for (let i = 0; i < first.poses.length; i++) expect(Array.from(second.poses[i])).toEqual(Array.from(first.poses[i]));
  });

  test('playing through a queue of gestures (crossfades, events, ends, the fade to rest) allocates nothing per frame', async () => {
    const rig = makeRig(gestureType, { fadeIn: 0.2, policy: 'queue' });
    rig.record = false;
    const clips = ['wave', 'nod', 'point', 'beat-chop', 'shrug', 'head-shake', 'beckon', 'beat-sweep'];
    const plays = clips.map((clip) => ({ type: 'play', data: { clip } }));
    const prepare = (): void => { for (const m of plays) rig.chor.receive(m); };
    const work = (): void => rig.step(900);
    for (let i = 0; i < 25; i++) { prepare(); work(); } // warm up: the hot paths (and the once-per-clip ones) get optimized
    const before = rig.broadcasts;
    await expectNoAllocation(work, 900, prepare);
    expect(rig.broadcasts - before).toBeGreaterThan(8);
  }, 60_000);
});

/** Restores in place, as the coordinator does. */
function copyState(rig: Rig, snap: unknown): void {
  copyPlainState(rig.chor.state, structuredClone(snap));
}
