import { describe, expect, it } from 'vitest';
import type { Num } from '../../../src/core/math/index.ts';
import { qExp, qFromBasis, qLog, qLookRotation, qMultiply, qRotateVec3, qSwingTwist } from '../../../src/core/math/index.ts';
import { axisAngleQuat, deg, quatAngleDeg, quatLength, randomUnitQuat, randomUnitVector } from '../../helpers/quat.ts';
import { mulberry32 } from '../../helpers/rng.ts';

const TOL = 1e-9;

function dot3(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function len3(a: ArrayLike<number>): number {
  return Math.sqrt(dot3(a, a));
}

describe('qSwingTwist', () => {
  const rng = mulberry32(21);
  const cases = Array.from({ length: 100 }, () => ({ q: randomUnitQuat(rng), axis: randomUnitVector(rng) }));

  it('recomposes: swing * twist equals q', () => {
    for (const { q, axis } of cases) {
      const swing = new Float64Array(4), twist = new Float64Array(4);
      qSwingTwist(swing, 0, twist, 0, q, 0, axis, 0);
      const back = qMultiply(new Float64Array(4), 0, swing, 0, twist, 0);
      expect(quatAngleDeg(back, 0, q, 0)).toBeLessThan(1e-6);
      expect(Math.abs(quatLength(swing) - 1)).toBeLessThan(TOL);
      expect(Math.abs(quatLength(twist) - 1)).toBeLessThan(TOL);
    }
  });

  it('twists about the given axis and swings about an axis perpendicular to it', () => {
    for (const { q, axis } of cases) {
      const swing = new Float64Array(4), twist = new Float64Array(4);
      qSwingTwist(swing, 0, twist, 0, q, 0, axis, 0);
      const tv = twist.subarray(0, 3), sv = swing.subarray(0, 3);
      // twist's vector part is parallel to the axis: its cross product with it vanishes
      const cx = tv[1] * axis[2] - tv[2] * axis[1];
      const cy = tv[2] * axis[0] - tv[0] * axis[2];
      const cz = tv[0] * axis[1] - tv[1] * axis[0];
      expect(Math.sqrt(cx * cx + cy * cy + cz * cz)).toBeLessThan(TOL);
      expect(Math.abs(dot3(sv, axis))).toBeLessThan(TOL);
      // the swing leaves the axis's direction where q sends it
      const qa = qRotateVec3(new Float64Array(3), 0, q, 0, axis, 0);
      const sa = qRotateVec3(new Float64Array(3), 0, swing, 0, axis, 0);
      expect(len3([qa[0] - sa[0], qa[1] - sa[1], qa[2] - sa[2]])).toBeLessThan(TOL);
    }
  });

  it('puts a pure twist entirely into the twist', () => {
    const q = axisAngleQuat(0, 1, 0, deg(70));
    const swing = new Float64Array(4), twist = new Float64Array(4);
    qSwingTwist(swing, 0, twist, 0, q, 0, [0, 1, 0], 0);
    expect(quatAngleDeg(twist, 0, q, 0)).toBeLessThan(1e-6);
    expect(quatAngleDeg(swing, 0, [0, 0, 0, 1], 0)).toBeLessThan(1e-6);
  });

  it('takes no twist from a 180-degree swing, where the twist is undefined', () => {
    const q = axisAngleQuat(1, 0, 0, Math.PI);
    const swing = new Float64Array(4), twist = new Float64Array(4);
    qSwingTwist(swing, 0, twist, 0, q, 0, [0, 1, 0], 0);
    expect(Array.from(twist)).toEqual([0, 0, 0, 1]);
    expect(quatAngleDeg(swing, 0, q, 0)).toBeLessThan(1e-6);
  });

  it('works when the swing output aliases q', () => {
    const { q, axis } = cases[0];
    const swing = new Float64Array(4), twist = new Float64Array(4);
    qSwingTwist(swing, 0, twist, 0, q, 0, axis, 0);
    const inPlace = Float64Array.from(q), twist2 = new Float64Array(4);
    qSwingTwist(inPlace, 0, twist2, 0, inPlace, 0, axis, 0);
    expect(quatAngleDeg(inPlace, 0, swing, 0)).toBeLessThan(1e-9);
    expect(quatAngleDeg(twist2, 0, twist, 0)).toBeLessThan(1e-9);
  });
});

describe('qLookRotation', () => {
  function columns(q: Num): { x: Num; y: Num; z: Num } {
    return {
      x: qRotateVec3(new Float64Array(3), 0, q, 0, [1, 0, 0], 0),
      y: qRotateVec3(new Float64Array(3), 0, q, 0, [0, 1, 0], 0),
      z: qRotateVec3(new Float64Array(3), 0, q, 0, [0, 0, 1], 0),
    };
  }

  it('maps +Z onto the direction and keeps +Y as close to up as it can', () => {
    const rng = mulberry32(22);
    for (let trial = 0; trial < 50; trial++) {
      const d = randomUnitVector(rng);
      const scale = 0.5 + 3 * rng();
      const q = qLookRotation(new Float64Array(4), 0, d[0] * scale, d[1] * scale, d[2] * scale, 0, 1, 0);
      expect(Math.abs(quatLength(q) - 1)).toBeLessThan(TOL);
      const { x, y, z } = columns(q);
      expect(len3([z[0] - d[0], z[1] - d[1], z[2] - d[2]])).toBeLessThan(1e-6);
      // right is horizontal (perpendicular to up), and the new up leans toward up
      expect(Math.abs(x[1])).toBeLessThan(1e-6);
      expect(y[1]).toBeGreaterThanOrEqual(-1e-12);
      expect(Math.abs(y[1] - Math.sqrt(1 - d[1] * d[1]))).toBeLessThan(1e-6);
    }
  });

  it('is the identity for +Z with +Y up, and turns to face +X with a 90-degree yaw', () => {
    expect(quatAngleDeg(qLookRotation(new Float64Array(4), 0, 0, 0, 1, 0, 1, 0), 0, [0, 0, 0, 1], 0)).toBeLessThan(1e-6);
    const yaw = qLookRotation(new Float64Array(4), 0, 1, 0, 0, 0, 1, 0);
    expect(quatAngleDeg(yaw, 0, axisAngleQuat(0, 1, 0, deg(90)), 0)).toBeLessThan(1e-6);
  });

  it('still maps +Z onto the direction when up is parallel to it', () => {
    for (const d of [[0, 1, 0], [0, -2, 0], [1, 0, 0]]) {
      const q = qLookRotation(new Float64Array(4), 0, d[0], d[1], d[2], d[0], d[1], d[2]);
      expect(Math.abs(quatLength(q) - 1)).toBeLessThan(TOL);
      const { z } = columns(q);
      const l = len3(d);
      expect(len3([z[0] - d[0] / l, z[1] - d[1] / l, z[2] - d[2] / l])).toBeLessThan(1e-6);
    }
  });

  it('gives the identity for a zero direction', () => {
    expect(Array.from(qLookRotation(new Float64Array(4), 0, 0, 0, 0, 0, 1, 0))).toEqual([0, 0, 0, 1]);
  });

  it('qFromBasis recovers a rotation from its matrix columns, in every branch', () => {
    const rng = mulberry32(23);
    // 180-degree turns about X, Y and Z exercise the three non-trace branches
    const qs = [axisAngleQuat(1, 0, 0, Math.PI), axisAngleQuat(0, 1, 0, Math.PI), axisAngleQuat(0, 0, 1, Math.PI)];
    for (let i = 0; i < 30; i++) qs.push(randomUnitQuat(rng));
    for (const q of qs) {
      const { x, y, z } = columns(q);
      const back = qFromBasis(new Float64Array(4), 0, x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
      expect(quatAngleDeg(back, 0, q, 0)).toBeLessThan(1e-6);
    }
  });
});

describe('qLog and qExp', () => {
  it('round-trip: exp(log(q)) is q up to sign, for random and tiny rotations', () => {
    const rng = mulberry32(24);
    const qs = Array.from({ length: 50 }, () => randomUnitQuat(rng));
    qs.push(axisAngleQuat(0, 0, 1, 1e-10), Float64Array.of(0, 0, 0, -1), axisAngleQuat(1, 0, 0, Math.PI));
    for (const q of qs) {
      const v = qLog(new Float64Array(3), 0, q, 0);
      const back = qExp(new Float64Array(4), 0, v, 0);
      expect(quatAngleDeg(back, 0, q, 0)).toBeLessThan(1e-6);
      expect(len3(v)).toBeLessThanOrEqual(Math.PI + 1e-12);
    }
  });

  it('log gives the rotation vector axis * angle along the shorter arc', () => {
    const q = axisAngleQuat(0, 1, 0, deg(40));
    const v = qLog(new Float64Array(3), 0, q, 0);
    expect(len3([v[0], v[1] - deg(40), v[2]])).toBeLessThan(TOL);
    const negQ = Float64Array.from(q, (x) => -x);
    const vNeg = qLog(new Float64Array(3), 0, negQ, 0);
    expect(len3([vNeg[0], vNeg[1] - deg(40), vNeg[2]])).toBeLessThan(TOL);
  });

  it('round-trip: log(exp(v)) is v for rotation vectors shorter than pi', () => {
    const rng = mulberry32(25);
    for (let trial = 0; trial < 50; trial++) {
      const axis = randomUnitVector(rng);
      const angle = (Math.PI - 1e-3) * rng();
      const v = Float64Array.of(axis[0] * angle, axis[1] * angle, axis[2] * angle);
      const q = qExp(new Float64Array(4), 0, v, 0);
      const back = qLog(new Float64Array(3), 0, q, 0);
      expect(len3([back[0] - v[0], back[1] - v[1], back[2] - v[2]])).toBeLessThan(1e-9);
    }
  });

  it('exp and log work in place at an offset', () => {
    const buf = Float64Array.of(9, 0.3, -0.2, 0.1, 9);
    const v = Float64Array.of(0.3, -0.2, 0.1);
    qExp(buf, 1, buf, 1);
    expect(Math.abs(quatLength(buf, 1) - 1)).toBeLessThan(TOL);
    qLog(buf, 1, buf, 1);
    expect(len3([buf[1] - v[0], buf[2] - v[1], buf[3] - v[2]])).toBeLessThan(1e-12);
    expect(buf[0]).toBe(9);
  });
});
