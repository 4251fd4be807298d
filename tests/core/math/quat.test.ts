import { describe, expect, it } from 'vitest';
import {
  m4FromTR, qAngleBetween, qConjugate, qCopy, qDot, qFromAxisAngle, qIdentity, qMultiply,
  qNlerp, qNormalize, qRotateVec3, qSet, qSlerp,
} from '../../../src/core/math/index.ts';
import {
  axisAngleQuat, deg, mulQuat, quatAngleDeg, quatLength, randomUnitQuat, randomUnitVector, rotateBySandwich,
} from '../../helpers/quat.ts';
import { mulberry32 } from '../../helpers/rng.ts';

const TOL = 1e-12;

function maxAbsDiff(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, n: number): number {
  let m = 0;
  for (let k = 0; k < n; k++) m = Math.max(m, Math.abs(a[ao + k] - b[bo + k]));
  return m;
}

describe('qMultiply', () => {
  it('matches the Hamilton product computed independently, at offsets', () => {
    const rng = mulberry32(11);
    for (let trial = 0; trial < 50; trial++) {
      const buf = new Float64Array(14);
      randomUnitQuat(rng, buf, 1);
      randomUnitQuat(rng, buf, 5);
      qMultiply(buf, 10, buf, 1, buf, 5);
      expect(maxAbsDiff(buf, 10, mulQuat(buf, 1, buf, 5), 0, 4)).toBeLessThan(TOL);
    }
  });

  it('applies b first, then a', () => {
    const a = qFromAxisAngle(new Float64Array(4), 0, 0, 0, 1, Math.PI / 2); // +X -> +Y
    const b = qFromAxisAngle(new Float64Array(4), 0, 0, 1, 0, Math.PI / 2); // +Z -> +X
    const ab = qMultiply(new Float64Array(4), 0, a, 0, b, 0);
    const v = qRotateVec3(new Float64Array(3), 0, ab, 0, [0, 0, 1], 0);
    expect(maxAbsDiff(v, 0, [0, 1, 0], 0, 3)).toBeLessThan(TOL);
  });

  it('gives the same result when out aliases either input', () => {
    const rng = mulberry32(12);
    const a = randomUnitQuat(rng), b = randomUnitQuat(rng);
    const expected = mulQuat(a, 0, b, 0);
    const outA = Float64Array.from(a);
    qMultiply(outA, 0, outA, 0, b, 0);
    const outB = Float64Array.from(b);
    qMultiply(outB, 0, a, 0, outB, 0);
    const square = Float64Array.from(a);
    qMultiply(square, 0, square, 0, square, 0);
    expect(maxAbsDiff(outA, 0, expected, 0, 4)).toBeLessThan(TOL);
    expect(maxAbsDiff(outB, 0, expected, 0, 4)).toBeLessThan(TOL);
    expect(maxAbsDiff(square, 0, mulQuat(a, 0, a, 0), 0, 4)).toBeLessThan(TOL);
  });

  it('has the identity as its neutral element', () => {
    const q = randomUnitQuat(mulberry32(13));
    const id = qIdentity(new Float64Array(4), 0);
    expect(maxAbsDiff(qMultiply(new Float64Array(4), 0, q, 0, id, 0), 0, q, 0, 4)).toBeLessThan(TOL);
    expect(maxAbsDiff(qMultiply(new Float64Array(4), 0, id, 0, q, 0), 0, q, 0, 4)).toBeLessThan(TOL);
  });
});

describe('qConjugate and qNormalize', () => {
  it('q times its conjugate is the identity', () => {
    const rng = mulberry32(14);
    for (let trial = 0; trial < 20; trial++) {
      const q = randomUnitQuat(rng);
      const c = qConjugate(new Float64Array(4), 0, q, 0);
      const p = qMultiply(new Float64Array(4), 0, q, 0, c, 0);
      expect(maxAbsDiff(p, 0, [0, 0, 0, 1], 0, 4)).toBeLessThan(TOL);
    }
  });

  it('conjugates in place when out aliases the input', () => {
    const q = qSet(new Float64Array(4), 0, 0.1, -0.2, 0.3, 0.9);
    qConjugate(q, 0, q, 0);
    expect(Array.from(q)).toEqual([-0.1, 0.2, -0.3, 0.9]);
  });

  it('normalizes to unit length keeping the direction, in place too', () => {
    const q = qSet(new Float64Array(4), 0, 1, 2, -2, 4); // length 5
    qNormalize(q, 0, q, 0);
    expect(maxAbsDiff(q, 0, [0.2, 0.4, -0.4, 0.8], 0, 4)).toBeLessThan(TOL);
  });

  it('turns a zero or NaN quaternion into the identity', () => {
    expect(Array.from(qNormalize(new Float64Array(4), 0, [0, 0, 0, 0], 0))).toEqual([0, 0, 0, 1]);
    expect(Array.from(qNormalize(new Float64Array(4), 0, [NaN, 0, 0, 1], 0))).toEqual([0, 0, 0, 1]);
  });

  it('qDot and qCopy work at offsets', () => {
    const buf = new Float64Array(10);
    qSet(buf, 1, 1, 2, 3, 4);
    qCopy(buf, 6, buf, 1);
    expect(Array.from(buf.subarray(6, 10))).toEqual([1, 2, 3, 4]);
    expect(qDot(buf, 1, buf, 6)).toBe(30);
  });
});

describe('qFromAxisAngle and qRotateVec3', () => {
  it('rotates +X by 90 degrees about +Z onto +Y (right-handed)', () => {
    const q = qFromAxisAngle(new Float64Array(4), 0, 0, 0, 1, Math.PI / 2);
    const v = qRotateVec3(new Float64Array(3), 0, q, 0, [1, 0, 0], 0);
    expect(maxAbsDiff(v, 0, [0, 1, 0], 0, 3)).toBeLessThan(TOL);
  });

  it('accepts an axis of any length and gives the identity for a zero axis', () => {
    const a = qFromAxisAngle(new Float64Array(4), 0, 0, 3, 0, 1.2);
    const b = axisAngleQuat(0, 1, 0, 1.2);
    expect(maxAbsDiff(a, 0, b, 0, 4)).toBeLessThan(TOL);
    expect(Array.from(qFromAxisAngle(new Float64Array(4), 0, 0, 0, 0, 1))).toEqual([0, 0, 0, 1]);
  });

  it('produces the given angle about the given axis', () => {
    const rng = mulberry32(15);
    for (let trial = 0; trial < 20; trial++) {
      const axis = randomUnitVector(rng);
      const angle = Math.PI * rng();
      const q = qFromAxisAngle(new Float64Array(4), 0, axis[0], axis[1], axis[2], angle);
      expect(Math.abs(quatAngleDeg(q, 0, [0, 0, 0, 1], 0) - (angle * 180) / Math.PI)).toBeLessThan(1e-9);
      expect(maxAbsDiff(qRotateVec3(new Float64Array(3), 0, q, 0, axis, 0), 0, axis, 0, 3)).toBeLessThan(TOL);
    }
  });

  it('agrees with the quaternion sandwich and with the matrix from m4FromTR', () => {
    const rng = mulberry32(16);
    for (let trial = 0; trial < 50; trial++) {
      const q = randomUnitQuat(rng);
      const v = Float64Array.of(rng() - 0.5, rng() - 0.5, rng() - 0.5);
      const t = Float64Array.of(rng(), rng(), rng());
      const rotated = qRotateVec3(new Float64Array(3), 0, q, 0, v, 0);
      expect(maxAbsDiff(rotated, 0, rotateBySandwich(q, 0, v, 0), 0, 3)).toBeLessThan(TOL);
      const m = m4FromTR(new Float64Array(16), 0, t, 0, q, 0);
      for (let r = 0; r < 3; r++) {
        const mv = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r];
        expect(Math.abs(mv - (rotated[r] + t[r]))).toBeLessThan(TOL);
      }
    }
  });

  it('rotates in place when out aliases the vector', () => {
    const q = qFromAxisAngle(new Float64Array(4), 0, 1, 0, 0, Math.PI / 2);
    const v = Float64Array.of(0, 1, 0);
    qRotateVec3(v, 0, q, 0, v, 0);
    expect(maxAbsDiff(v, 0, [0, 0, 1], 0, 3)).toBeLessThan(TOL);
  });
});

describe('qNlerp and qSlerp', () => {
  const rng = mulberry32(17);
  const pairs = Array.from({ length: 20 }, () => [randomUnitQuat(rng), randomUnitQuat(rng)] as const);

  it('return the endpoints at t = 0 and t = 1', () => {
    for (const [a, b] of pairs) {
      for (const f of [qNlerp, qSlerp]) {
        expect(quatAngleDeg(f(new Float64Array(4), 0, a, 0, b, 0, 0), 0, a, 0)).toBeLessThan(1e-6);
        expect(quatAngleDeg(f(new Float64Array(4), 0, a, 0, b, 0, 1), 0, b, 0)).toBeLessThan(1e-6);
      }
    }
  });

  it('slerp at t is t of the angle from a and 1 - t of it from b', () => {
    for (const [a, b] of pairs) {
      const total = quatAngleDeg(a, 0, b, 0);
      for (const t of [0.25, 0.5, 0.8]) {
        const m = qSlerp(new Float64Array(4), 0, a, 0, b, 0, t);
        expect(Math.abs(quatAngleDeg(a, 0, m, 0) - t * total)).toBeLessThan(1e-6);
        expect(Math.abs(quatAngleDeg(m, 0, b, 0) - (1 - t) * total)).toBeLessThan(1e-6);
      }
    }
  });

  it('nlerp at 0.5 is the geodesic midpoint', () => {
    for (const [a, b] of pairs) {
      const m = qNlerp(new Float64Array(4), 0, a, 0, b, 0, 0.5);
      const half = quatAngleDeg(a, 0, b, 0) / 2;
      expect(Math.abs(quatAngleDeg(a, 0, m, 0) - half)).toBeLessThan(1e-6);
      expect(Math.abs(quatLength(m) - 1)).toBeLessThan(TOL);
    }
  });

  it('take the shorter arc when b is given with the far sign', () => {
    const a = axisAngleQuat(0, 0, 1, deg(10));
    const b = axisAngleQuat(0, 0, 1, deg(50));
    const negB = Float64Array.from(b, (x) => -x);
    for (const f of [qNlerp, qSlerp]) {
      const m = f(new Float64Array(4), 0, a, 0, negB, 0, 0.5);
      expect(quatAngleDeg(m, 0, axisAngleQuat(0, 0, 1, deg(30)), 0)).toBeLessThan(1e-6);
    }
  });

  it('slerp stays accurate for nearly equal quaternions (its linear branch)', () => {
    const a = axisAngleQuat(1, 0, 0, 0);
    const b = axisAngleQuat(1, 0, 0, deg(2));
    const m = qSlerp(new Float64Array(4), 0, a, 0, b, 0, 0.25);
    expect(Math.abs(quatAngleDeg(a, 0, m, 0) - 0.5)).toBeLessThan(1e-3);
  });

  it('give the same result when out aliases a or b', () => {
    const [a, b] = pairs[0];
    for (const f of [qNlerp, qSlerp]) {
      const expected = f(new Float64Array(4), 0, a, 0, b, 0, 0.3);
      const outA = Float64Array.from(a);
      f(outA, 0, outA, 0, b, 0, 0.3);
      const outB = Float64Array.from(b);
      f(outB, 0, a, 0, outB, 0, 0.3);
      expect(maxAbsDiff(outA, 0, expected, 0, 4)).toBeLessThan(TOL);
      expect(maxAbsDiff(outB, 0, expected, 0, 4)).toBeLessThan(TOL);
    }
  });
});

describe('qAngleBetween', () => {
  it('measures the rotation angle between two quaternions, with q and -q equal', () => {
    const a = axisAngleQuat(0, 1, 0, deg(20));
    const b = axisAngleQuat(0, 1, 0, deg(95));
    const negB = Float64Array.from(b, (x) => -x);
    expect(Math.abs(qAngleBetween(a, 0, b, 0) - deg(75))).toBeLessThan(1e-9);
    expect(Math.abs(qAngleBetween(a, 0, negB, 0) - deg(75))).toBeLessThan(1e-9);
    expect(qAngleBetween(b, 0, negB, 0)).toBeLessThan(1e-6);
  });

  it('never exceeds pi, even for a 270-degree rotation', () => {
    const a = axisAngleQuat(0, 0, 1, 0);
    const b = axisAngleQuat(0, 0, 1, deg(270));
    expect(Math.abs(qAngleBetween(a, 0, b, 0) - deg(90))).toBeLessThan(1e-9);
  });

  it('agrees with the atan2-based test helper on random pairs', () => {
    const rng = mulberry32(18);
    for (let trial = 0; trial < 50; trial++) {
      const a = randomUnitQuat(rng), b = randomUnitQuat(rng);
      expect(Math.abs((qAngleBetween(a, 0, b, 0) * 180) / Math.PI - quatAngleDeg(a, 0, b, 0))).toBeLessThan(1e-6);
    }
  });
});
