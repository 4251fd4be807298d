/**
 * Root paths the locomotion tests drive, as navigation would at 60 Hz: a straight line, a
 * circle, a start-stop speed profile, a speed ramp and a change of travel direction.
 */
import type { GroundQuery } from '../../../src/core/coordinator/index.ts';
import { flatGround } from '../../../src/core/ground/index.ts';
import { DT, integrateRoot, setRoot, type LocoRig } from './rig.ts';

/** What the root does at time t (seconds): speed, travel direction and heading (radians), turn rate. */
export type RootPath = (t: number, out: { speed: number; travel: number; heading: number; turn: number }) => void;

/** Straight ahead along +Z at a constant speed. */
export const straight = (speed: number): RootPath => (t, o) => {
  o.speed = speed; o.travel = 0; o.heading = 0; o.turn = 0;
};

/** A circle to the left of the given radius at the given speed, facing along it. */
export const circle = (radius: number, speed: number): RootPath => (t, o) => {
  const w = speed / radius;
  o.speed = speed; o.travel = w * t; o.heading = w * t; o.turn = w;
};

/** Piecewise-linear speed over time, straight ahead: [time, speed] knots. */
export const speedProfile = (knots: readonly (readonly [number, number])[]): RootPath => (t, o) => {
  let v = knots[knots.length - 1][1];
  for (let i = 0; i + 1 < knots.length; i++) {
    const [t0, v0] = knots[i], [t1, v1] = knots[i + 1];
    if (t >= t0 && t <= t1) { v = v0 + ((v1 - v0) * (t - t0)) / (t1 - t0); break; }
  }
  if (t < knots[0][0]) v = knots[0][1];
  o.speed = v; o.travel = 0; o.heading = 0; o.turn = 0;
};

/** Facing +Z at a constant speed while the travel direction turns through the given knots [time, angle]. */
export const directionProfile = (speed: number, knots: readonly (readonly [number, number])[]): RootPath => (t, o) => {
  let a = knots[knots.length - 1][1];
  for (let i = 0; i + 1 < knots.length; i++) {
    const [t0, a0] = knots[i], [t1, a1] = knots[i + 1];
    if (t >= t0 && t <= t1) { a = a0 + ((a1 - a0) * (t - t0)) / (t1 - t0); break; }
  }
  if (t < knots[0][0]) a = knots[0][1];
  o.speed = speed; o.travel = a; o.heading = 0; o.turn = 0;
};

/**
 * Drives `rig` along `path` for `seconds`, calling `after` once per frame after the step (the
 * pose and root are that frame's). The root's heading follows the path; its position
 * integrates the velocity and sits on the ground.
 */
export function drive(rig: LocoRig, path: RootPath, seconds: number, after?: (rig: LocoRig, frame: number) => void, ground: GroundQuery = flatGround): void {
  const o = { speed: 0, travel: 0, heading: 0, turn: 0 };
  const io = new Float64Array(6);
  const n = Math.round(seconds / DT);
  const t0 = rig.frame.time;
  for (let k = 0; k < n; k++) {
    path(rig.frame.time - t0, o);
    setRoot(rig.root, o.speed, o.travel, o.heading, o.turn);
    rig.step();
    after?.(rig, k);
    integrateRoot(rig.root, ground, io);
  }
}
