/**
 * The face choreographer: natural blink intervals over 60 s, expressions fading to their
 * weight on RobotExpressive's morph target names (read from its GLB), speaking moving the
 * jaw or a mouth morph and stopping after the duration, a character with no face rig,
 * allocation and snapshot/restore.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { readMorphTargetNames } from '../../../src/assets/import/morph-targets.ts';
import { faceType, type FaceState } from '../../../src/choreographers/face/index.ts';
import { copyPlainState } from '../../../src/core/coordinator/index.ts';
import { createSkeletonDef, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';
import { DT, expectNoAllocation, makeRig, send, type Rig } from '../gesture/harness.ts';

const ROBOT = '/work/shared/fixtures/characters/RobotExpressive.glb';
const state = (rig: Rig): FaceState => rig.chor.state as FaceState;

/** A head with a jaw and no eyes (the built-in skeleton has eyes and no jaw). */
function jawSkeleton(withJaw = true): SkeletonDef {
  return createSkeletonDef([
    { name: 'hips', parent: null, t: [0, 1, 0], bone: 'hips' },
    { name: 'spine', parent: 'hips', t: [0, 0.2, 0], bone: 'spine' },
    { name: 'neck', parent: 'spine', t: [0, 0.3, 0], bone: 'neck' },
    { name: 'head', parent: 'neck', t: [0, 0.1, 0], bone: 'head' },
    ...(withJaw ? [{ name: 'jaw', parent: 'head', t: [0, -0.02, 0.05] as [number, number, number], bone: 'jaw' as const }] : []),
  ]);
}

/** Rising edges of morph `index` above 0.5: the blink start times (seconds) and peak weights. */
function blinkTimes(rig: Rig, index: number, frames: number): { times: number[]; peaks: number[] } {
  const times: number[] = [], peaks: number[] = [];
  let prev = 0;
  for (let i = 0; i < frames; i++) {
    rig.step();
    const w = rig.bind.morphWeights[index];
    if (w > 0.5 && prev <= 0.5) { times.push(i * DT); peaks.push(w); }
    if (w > 0.5) peaks[peaks.length - 1] = Math.max(peaks[peaks.length - 1], w);
    prev = w;
  }
  return { times, peaks };
}

describe('face', () => {
  test('blinks at natural intervals over 60 s: mean 2-6 s, none under 0.5 s apart but double blinks, eyes fully closed', () => {
    for (const seed of [3, 17, 101]) {
      const rig = makeRig(faceType, {}, { morphTargets: ['EyeBlink_L', 'EyeBlink_R', 'aa', 'Angry'], seed });
      const { times, peaks } = blinkTimes(rig, 0, 60 * 60);
      const gaps = times.slice(1).map((t, i) => t - times[i]);
      const single = gaps.filter((g) => g >= 0.5);
      const doubles = gaps.filter((g) => g < 0.5);
      const mean = single.reduce((a, b) => a + b, 0) / single.length;
      expect(mean).toBeGreaterThanOrEqual(2);
      expect(mean).toBeLessThanOrEqual(6);
      expect(times.length).toBeGreaterThan(8);
      // a short gap is a double blink: a whole blink apart, never twice in a row, a minority
      for (let i = 0; i < gaps.length; i++) {
        if (gaps[i] >= 0.5) continue;
        expect(gaps[i]).toBeGreaterThan(0.15);
        if (i > 0) expect(gaps[i - 1]).toBeGreaterThanOrEqual(0.5);
      }
      expect(doubles.length).toBeLessThan(gaps.length / 2);
      expect(Math.min(...peaks)).toBeGreaterThan(0.9);
      expect(state(rig).blinks).toBe(times.length);
      // both eyes, and the mouth and expression stay shut
      expect(rig.bind.morphWeights[2]).toBe(0);
      expect(rig.bind.morphWeights[3]).toBe(0);
    }
  });

  test("RobotExpressive's Angry, Surprised and Sad (read from its GLB) fade to their weights, one at a time", async () => {
    const names = await readMorphTargetNames(new Uint8Array(readFileSync(ROBOT)));
    expect(names).toEqual(expect.arrayContaining(['Angry', 'Surprised', 'Sad']));
    const rig = makeRig(faceType, {}, { skeleton: jawSkeleton(false), morphTargets: names });
    expect(rig.chor.status!()).toBe('idle');
    const w = (name: string): number => rig.bind.morphWeights[names.indexOf(name)];
    send(faceType, rig, 'expression', { name: 'angry', weight: 0.8, fadeTime: 0.5 });
    rig.step(15);
    expect(Math.abs(w('Angry') - 0.4)).toBeLessThan(0.03);
    rig.step(15);
    expect(w('Angry')).toBeCloseTo(0.8, 5);
    send(faceType, rig, 'expression', { name: 'SURPRISED', fadeTime: 0.3 });
    rig.step(9);
    expect(w('Angry')).toBeGreaterThan(0.2);
    expect(w('Angry')).toBeLessThan(0.6);
    expect(w('Surprised')).toBeGreaterThan(0.3);
    rig.step(12);
    expect(w('Angry')).toBe(0);
    expect(w('Surprised')).toBeCloseTo(1, 5);
    send(faceType, rig, 'expression', { name: 'Sad', weight: 0.5 });
    rig.step(30);
    expect([w('Angry'), w('Surprised'), w('Sad')]).toEqual([0, 0, 0.5]);
    send(faceType, rig, 'expression', { name: 'Happy' });
    expect(rig.reports.map((d) => d.code)).toEqual(['choreographer/bad-message']);
    rig.step(30);
    expect(w('Sad')).toBe(0.5);
  });

  test('speaking opens and closes the jaw at syllable rate and stops after the duration', () => {
    const sk = jawSkeleton();
    const jaw = sk.humanoid.jaw!;
    const rig = makeRig(faceType, { syllableRate: 4 }, { skeleton: sk });
    rig.step(10);
    send(faceType, rig, 'speak', { duration: 1.5 });
    expect(rig.chor.status!()).toBe('speaking');
    const angles: number[] = [];
    let endedAt = NaN;
    for (let i = 0; i < 150; i++) {
      rig.messages.length = 0;
      rig.step();
      angles.push(quatAngleDeg(rig.shadow.r, 4 * jaw, sk.restR, 4 * jaw));
      if (rig.messages.some((m) => m.type === 'speakEnded')) endedAt = (i + 1) * DT;
    }
    expect(Math.abs(endedAt - 1.5)).toBeLessThanOrEqual(DT + 1e-9);
    expect(rig.chor.status!()).toBe('idle');
    const speaking = angles.slice(0, 90);
    expect(Math.max(...speaking)).toBeGreaterThan(7);
    let peaks = 0;
    for (let i = 1; i < speaking.length - 1; i++) if (speaking[i] > 2 && speaking[i] >= speaking[i - 1] && speaking[i] > speaking[i + 1]) peaks++;
    expect(peaks).toBeGreaterThanOrEqual(5);
    expect(peaks).toBeLessThanOrEqual(7);
    for (let i = 1; i < angles.length; i++) expect(Math.abs(angles[i] - angles[i - 1])).toBeLessThan(3);
    expect(angles[angles.length - 1]).toBeLessThan(0.01);
  });

  test('speaking a text opens a mouth morph for about 0.07 s a character; stopSpeaking ends it', () => {
    const rig = makeRig(faceType, {}, { morphTargets: ['Blink', 'A'] });
    const text = 'Hello there, nice to meet you.';
    send(faceType, rig, 'speak', { text });
    let frames = 0, open = 0;
    while (rig.chor.status!() === 'speaking' && frames < 600) { rig.step(); frames++; open = Math.max(open, rig.bind.morphWeights[1]); }
    expect(Math.abs(frames * DT - text.length * 0.07)).toBeLessThanOrEqual(DT + 1e-9);
    expect(open).toBeGreaterThan(0.4);
    rig.step(20);
    expect(rig.bind.morphWeights[1]).toBe(0);
    send(faceType, rig, 'speak', { duration: 10 });
    rig.step(30);
    send(faceType, rig, 'stopSpeaking');
    rig.step(1);
    expect(rig.chor.status!()).toBe('idle');
  });

  test('VRM expression names: presets show expressions, blink names blink, aa / a opens the mouth', () => {
    for (const names of [['happy', 'angry', 'sad', 'relaxed', 'surprised', 'blink', 'blinkLeft', 'aa'], ['joy', 'sorrow', 'fun', 'blink_l', 'blink', 'a']]) {
      const rig = makeRig(faceType, { blinkMin: 0.5, blinkMax: 0.6 }, { morphTargets: names, seed: 4 });
      const mouth = names.indexOf(names.includes('aa') ? 'aa' : 'a'), blink = names.indexOf('blink');
      send(faceType, rig, 'expression', { name: names[0].toUpperCase(), fadeTime: 0.1 });
      send(faceType, rig, 'speak', { duration: 1 });
      let open = 0, closed = 0, other = 0;
      for (let i = 0; i < 60; i++) {
        rig.step();
        open = Math.max(open, rig.bind.morphWeights[mouth]);
        closed = Math.max(closed, rig.bind.morphWeights[blink]);
        other = Math.max(other, rig.bind.morphWeights[1]);
      }
      expect(rig.bind.morphWeights[0]).toBe(1);
      expect(open).toBeGreaterThan(0.4);
      expect(closed).toBeGreaterThan(0.9);
      expect(other).toBe(0);
    }
  });

  test('no face rig: reported once at bind time, status unsupported, nothing written', () => {
    for (const morphTargets of [[], ['BodyFat', 'Muscular']]) {
      const sk = jawSkeleton(false);
      const rig = makeRig(faceType, {}, { skeleton: sk, morphTargets });
      expect(rig.reports.map((d) => d.code)).toEqual(['choreographer/no-face-rig']);
      expect(rig.chor.status!()).toBe('unsupported');
      const before = rig.shadow.r.slice();
      rig.bind.morphWeights.fill(0.25);
      rig.chor.receive({ type: 'speak', data: { duration: 2 } });
      rig.step(120);
      expect(Array.from(rig.shadow.r)).toEqual(Array.from(before));
      expect(Array.from(rig.bind.morphWeights)).toEqual(morphTargets.map(() => 0.25));
      expect(rig.reports.length).toBe(1);
      expect(rig.chor.status!()).toBe('unsupported');
    }
  });

  test('snapshot and restore mid-speech reproduce the same jaw, eyes and morph weights', () => {
    const rig = makeRig(faceType, { blinkMin: 0.5, blinkMax: 1 }, { morphTargets: ['EyeBlink_L', 'aa', 'Sad'] });
    send(faceType, rig, 'speak', { duration: 3 });
    send(faceType, rig, 'expression', { name: 'sad', fadeTime: 1 });
    rig.step(40);
    const snap = structuredClone(rig.chor.state), rngState = rig.rng.state, weights = rig.bind.morphWeights.slice();
    const run = (): number[][] => {
      const out: number[][] = [];
      for (let i = 0; i < 120; i++) { rig.step(); out.push([...rig.shadow.r, ...rig.bind.morphWeights]); }
      return out;
    };
    const first = run();
    copyPlainState(rig.chor.state, structuredClone(snap));
    rig.rng.state = rngState;
    rig.bind.morphWeights.set(weights);
    expect(run()).toEqual(first);
  });

  test('blinking, speaking, saccades and fading expressions allocate nothing per frame', async () => {
    const rig = makeRig(faceType, { blinkMin: 0.5, blinkMax: 1.5 }, { morphTargets: ['EyeBlink_L', 'EyeBlink_R', 'aa', 'Angry', 'Sad'] });
    rig.record = false;
    const speak = { type: 'speak', data: { duration: 6 } };
    const angry = { type: 'expression', data: { name: 'Angry', fadeTime: 2 } };
    const prepare = (): void => { rig.chor.receive(speak); rig.chor.receive(angry); };
    const work = (): void => rig.step(600);
    for (let i = 0; i < 10; i++) { prepare(); work(); }
    await expectNoAllocation(work, 600, prepare);
    expect(state(rig).blinks).toBeGreaterThan(20);
  }, 60_000);
});
