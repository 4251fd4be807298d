/**
 * Foot locking, measured: the root is driven along a straight line (walk and run speeds), a
 * circle and a start-stop; during each contact the toes joint of the planted foot must stay
 * within 2 cm (horizontally) of where it stood at the contact's start.
 */
import { describe, expect, test } from 'vitest';
import { makeRig, SlideMeter } from './rig.ts';
import { circle, drive, speedProfile, straight, type RootPath } from './scenarios.ts';

const MAX_SLIDE = 0.02;

function worstSlide(path: RootPath, seconds: number, params = {}): SlideMeter {
  const rig = makeRig(params);
  const meter = new SlideMeter();
  drive(rig, path, seconds, (r) => meter.measure(r));
  return meter;
}

describe('foot locking keeps planted feet from sliding', () => {
  const cases: [string, RootPath, number][] = [
    ['straight line at 1.4 m/s', straight(1.4), 6],
    ['straight line at 3.5 m/s', straight(3.5), 6],
    ['circle of radius 3 m at 1.2 m/s', circle(3, 1.2), 16],
    ['start-stop 0 -> 2 m/s -> 0', speedProfile([[0, 0], [0.5, 0], [2, 2], [3.5, 2], [5, 0], [7, 0]]), 7],
    // beyond the list: the other clips of the blend space
    ['turning in place at 90 deg/s', (t, o) => { o.speed = 0; o.travel = 0; o.heading = (Math.PI / 2) * t; o.turn = Math.PI / 2; }, 4],
    ['walking backward at 1 m/s', (t, o) => { o.speed = 1; o.travel = Math.PI; o.heading = 0; o.turn = 0; }, 4],
    ['strafing left at 0.7 m/s', (t, o) => { o.speed = 0.7; o.travel = Math.PI / 2; o.heading = 0; o.turn = 0; }, 4],
  ];
  for (const [name, path, seconds] of cases) {
    test(`${name}: every contact slides less than 2 cm`, () => {
      const m = worstSlide(path, seconds);
      console.log(`[locomotion] ${name}: worst slide ${(m.worst * 100).toFixed(2)} cm over ${m.contacts} contacts (contact from t=${m.worstAt.toFixed(2)} s)`);
      expect(m.contacts).toBeGreaterThan(4);
      expect(m.worst).toBeLessThan(MAX_SLIDE);
    });
  }

  test('a root correction (a 5 cm sideways snap mid-stride, as overlap resolution does) is absorbed by the lock', () => {
    for (const footLock of [true, false]) {
      const rig = makeRig({ footLock });
      const meter = new SlideMeter();
      drive(rig, straight(1.4), 5, (r, k) => {
        meter.measure(r);
        if (k % 40 === 20) r.root.position[0] += 0.05; // applied before the next frame
      });
      console.log(`[locomotion] root snaps of 5 cm, foot lock ${footLock ? 'on' : 'off'}: worst slide ${(meter.worst * 100).toFixed(2)} cm`);
      if (footLock) expect(meter.worst).toBeLessThan(MAX_SLIDE);
      else expect(meter.worst).toBeGreaterThan(0.04);
    }
  });

  test('without foot locking the circle slides more (the measurement can fail)', () => {
    const m = worstSlide(circle(3, 1.2), 16, { footLock: false });
    console.log(`[locomotion] circle without locking: worst slide ${(m.worst * 100).toFixed(2)} cm`);
    expect(m.worst).toBeGreaterThan(MAX_SLIDE);
  });
});
