/**
 * The locomotion choreographer's behaviour: the blend space picks the clips the velocity
 * asks for, IsRunning is broadcast once per crossing, footsteps are broadcast as the phase
 * passes them, bad root input never reaches a joint, and missing clips are reported.
 */
import { describe, expect, test } from 'vitest';
import { LOCOMOTION_SLOTS } from '../../../src/choreographers/locomotion/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import { builtin, makeRig } from './rig.ts';
import { drive, speedProfile, type RootPath } from './scenarios.ts';

const slot = (name: (typeof LOCOMOTION_SLOTS)[number]) => LOCOMOTION_SLOTS.indexOf(name);

describe('the blend space', () => {
  const cases: [string, RootPath, string, string][] = [
    ['standing', (t, o) => { o.speed = 0; o.travel = 0; o.heading = 0; o.turn = 0; }, 'idle', 'idle'],
    ['walking forward at 1.4 m/s', (t, o) => { o.speed = 1.4; o.travel = 0.3; o.heading = 0.3; o.turn = 0; }, 'walk', 'walking'],
    ['running at 3.5 m/s', (t, o) => { o.speed = 3.5; o.travel = 0; o.heading = 0; o.turn = 0; }, 'run', 'running'],
    ['backing up at 1 m/s', (t, o) => { o.speed = 1; o.travel = Math.PI + 1; o.heading = 1; o.turn = 0; }, 'walkBackward', 'walking'],
    ['side-stepping left (+X) at 0.7 m/s', (t, o) => { o.speed = 0.7; o.travel = Math.PI / 2; o.heading = 0; o.turn = 0; }, 'strafeLeft', 'walking'],
    ['side-stepping right at 0.7 m/s', (t, o) => { o.speed = 0.7; o.travel = -Math.PI / 2; o.heading = 0; o.turn = 0; }, 'strafeRight', 'walking'],
    ['turning left in place at 90 deg/s', (t, o) => { o.speed = 0; o.travel = 0; o.heading = (Math.PI / 2) * t; o.turn = Math.PI / 2; }, 'turnLeft', 'turning'],
    ['turning right in place at 90 deg/s', (t, o) => { o.speed = 0; o.travel = 0; o.heading = (-Math.PI / 2) * t; o.turn = -Math.PI / 2; }, 'turnRight', 'turning'],
  ];
  for (const [name, path, clip, status] of cases) {
    test(`${name}: the ${clip} clip takes the weight, status "${status}"`, () => {
      const rig = makeRig();
      drive(rig, path, 2);
      expect(rig.state.weights[slot(clip as (typeof LOCOMOTION_SLOTS)[number])]).toBeGreaterThan(0.99);
      expect(rig.chor.status?.()).toBe(status);
    });
  }

  test('halfway between walk and run speeds both clips share the weight, and the cycle advances at the blended rate', () => {
    const rig = makeRig();
    drive(rig, (t, o) => { o.speed = 2.45; o.travel = 0; o.heading = 0; o.turn = 0; }, 2);
    const w = rig.state.weights;
    expect(w[slot('walk')]).toBeGreaterThan(0.4);
    expect(w[slot('run')]).toBeGreaterThan(0.4);
    // one cycle (two footsteps) takes the weighted duration / rate: the blend of 1.0 s and 0.67 s, rate 1
    const before = rig.broadcasts.length;
    drive(rig, (t, o) => { o.speed = 2.45; o.travel = 0; o.heading = 0; o.turn = 0; }, 3);
    const steps = rig.broadcasts.slice(before).filter((m) => m.type === 'clipEvent').length;
    expect(steps).toBeGreaterThanOrEqual(6);
    expect(steps).toBeLessThanOrEqual(8);
  });
});

describe('broadcasts', () => {
  test('IsRunning is broadcast once when the speed crosses the threshold up and once when it falls back below it', () => {
    const rig = makeRig();
    drive(rig, speedProfile([[0, 0], [3, 4], [4, 4], [7, 0], [8, 0]]), 8);
    const running = rig.broadcasts.filter((m) => m.type === 'IsRunning').map((m) => (m.data as { value: boolean }).value);
    expect(running).toEqual([true, false]);
  });

  test('the hysteresis keeps a speed hovering at the threshold from flickering IsRunning', () => {
    const rig = makeRig();
    drive(rig, (t, o) => { o.speed = 2.5 + 0.1 * Math.sin(t * 20); o.travel = 0; o.heading = 0; o.turn = 0; }, 4);
    expect(rig.broadcasts.filter((m) => m.type === 'IsRunning')).toHaveLength(1);
  });

  test('footstep events alternate left and right, two a walk cycle, the same message objects each time', () => {
    const rig = makeRig();
    drive(rig, (t, o) => { o.speed = 1.4; o.travel = 0; o.heading = 0; o.turn = 0; }, 4.02);
    const steps = rig.broadcasts.filter((m) => m.type === 'clipEvent');
    const names = steps.map((m) => (m.data as { event: string }).event);
    expect(names.length).toBeGreaterThanOrEqual(7);
    expect(names.length).toBeLessThanOrEqual(9);
    for (let i = 1; i < names.length; i++) expect(names[i]).not.toBe(names[i - 1]);
    const lefts = steps.filter((m) => (m.data as { event: string }).event === 'footstepLeft');
    expect(new Set(lefts).size).toBe(1);
    expect((lefts[0].data as { choreographer: string }).choreographer).toBe('loco');
  });
});

describe('bad input and missing clips', () => {
  test('a NaN or infinite velocity, heading or angular velocity in the root never reaches a joint', () => {
    const rig = makeRig();
    const bad: RootPath = (t, o) => {
      const k = Math.floor(t * 60) % 4;
      o.speed = k === 0 ? NaN : 1.4; o.travel = k === 1 ? Infinity : 0; o.heading = k === 2 ? NaN : 0; o.turn = k === 3 ? -Infinity : 0;
    };
    let finite = true;
    drive(rig, bad, 3, () => {
      for (const a of [rig.shadow.t, rig.shadow.r]) for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i])) finite = false;
    });
    expect(finite).toBe(true);
    // and the root position itself going NaN for a frame
    rig.root.position[0] = NaN;
    rig.step();
    for (let i = 0; i < rig.shadow.r.length; i++) expect(Number.isFinite(rig.shadow.r[i])).toBe(true);
    for (let i = 0; i < rig.state.lock.length; i++) expect(Number.isFinite(rig.state.lock[i])).toBe(true);
  });

  test('missing clips are reported (choreographer/unknown-clip) and the blend space goes on with the rest', () => {
    const { library } = builtin();
    const only = createClipLibrary(['idle', 'walk'].map((n) => library.get(n)!));
    const rig = makeRig({ runClip: 'my-run' }, undefined, only);
    const codes = rig.diagnostics.map((d) => d.code);
    expect(codes.filter((c) => c === 'choreographer/unknown-clip')).toHaveLength(6);
    expect(rig.diagnostics.some((d) => d.message.includes('my-run'))).toBe(true);
    drive(rig, (t, o) => { o.speed = 3.5; o.travel = Math.PI / 2; o.heading = 0; o.turn = 0.5; }, 2);
    expect(rig.state.weights[slot('walk')]).toBeGreaterThan(0.99);
    for (let i = 0; i < rig.shadow.r.length; i++) expect(Number.isFinite(rig.shadow.r[i])).toBe(true);
  });

  test('imported clip names map onto the slots through the params', () => {
    const { library } = builtin();
    const walk = library.get('walk')!;
    const renamed = createClipLibrary([library.get('idle')!, { ...walk, name: 'Walk_Loop' }]);
    const rig = makeRig({ walkClip: 'Walk_Loop' }, undefined, renamed);
    expect(rig.diagnostics.some((d) => d.message.includes('"Walk_Loop"'))).toBe(false);
    drive(rig, (t, o) => { o.speed = 1.4; o.travel = 0; o.heading = 0; o.turn = 0; }, 1);
    expect(rig.state.weights[slot('walk')]).toBeGreaterThan(0.99);
  });
});
