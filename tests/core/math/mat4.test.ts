import { describe, expect, it } from 'vitest';
import { m4FromTR, m4InvertRigid, m4Multiply, m4MultiplyAffine, qMultiply, qRotateVec3 } from '../../../src/core/math/index.ts';
import { randomUnitQuat } from '../../helpers/quat.ts';
import { mulberry32, type Rng } from '../../helpers/rng.ts';

const TOL = 1e-12;
const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

function maxAbsDiff(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, n = 16): number {
  let m = 0;
  for (let k = 0; k < n; k++) m = Math.max(m, Math.abs(a[ao + k] - b[bo + k]));
  return m;
}

/** A random rigid transform: its translation, rotation and matrix. */
function randomRigid(rng: Rng): { t: Float64Array; q: Float64Array; m: Float64Array } {
  const t = Float64Array.of(4 * rng() - 2, 4 * rng() - 2, 4 * rng() - 2);
  const q = randomUnitQuat(rng) as Float64Array;
  return { t, q, m: m4FromTR(new Float64Array(16), 0, t, 0, q, 0) as Float64Array };
}

describe('m4FromTR', () => {
  it('is the identity for no translation and the identity rotation', () => {
    expect(Array.from(m4FromTR(new Float64Array(16), 0, [0, 0, 0], 0, [0, 0, 0, 1], 0))).toEqual(IDENTITY);
  });

  it('writes the translation into the last column, column-major, at offsets', () => {
    const out = new Float64Array(20);
    m4FromTR(out, 2, [9, 1, 2, 3], 1, [7, 0, 0, 0, 1], 1);
    expect(Array.from(out.subarray(14, 17))).toEqual([1, 2, 3]);
    expect(out[17]).toBe(1);
    expect(out[0]).toBe(0);
    expect(out[18]).toBe(0);
  });
});

describe('m4Multiply and m4MultiplyAffine', () => {
  it('agree with each other on rigid transforms', () => {
    const rng = mulberry32(31);
    for (let trial = 0; trial < 50; trial++) {
      const a = randomRigid(rng), b = randomRigid(rng);
      const general = m4Multiply(new Float64Array(16), 0, a.m, 0, b.m, 0);
      const affine = m4MultiplyAffine(new Float64Array(16), 0, a.m, 0, b.m, 0);
      expect(maxAbsDiff(general, 0, affine, 0)).toBeLessThan(TOL);
    }
  });

  it('compose like the transforms they hold: A * B applies B first, then A', () => {
    const rng = mulberry32(32);
    for (let trial = 0; trial < 50; trial++) {
      const a = randomRigid(rng), b = randomRigid(rng);
      const q = qMultiply(new Float64Array(4), 0, a.q, 0, b.q, 0);
      const t = qRotateVec3(new Float64Array(3), 0, a.q, 0, b.t, 0);
      t[0] += a.t[0]; t[1] += a.t[1]; t[2] += a.t[2];
      const expected = m4FromTR(new Float64Array(16), 0, t, 0, q, 0);
      expect(maxAbsDiff(m4MultiplyAffine(new Float64Array(16), 0, a.m, 0, b.m, 0), 0, expected, 0)).toBeLessThan(TOL);
    }
  });

  it('m4Multiply handles a general (projective) matrix', () => {
    const a = Float64Array.from({ length: 16 }, (_, k) => k + 1);
    const b = Float64Array.from({ length: 16 }, (_, k) => (k % 5) - 2);
    const out = m4Multiply(new Float64Array(16), 0, a, 0, b, 0);
    for (let r = 0; r < 4; r++) {
      for (let c = 0; c < 4; c++) {
        let s = 0;
        for (let k = 0; k < 4; k++) s += a[4 * k + r] * b[4 * c + k];
        expect(out[4 * c + r]).toBe(s);
      }
    }
  });

  it('give the same product when out aliases a or b', () => {
    const rng = mulberry32(33);
    const a = randomRigid(rng), b = randomRigid(rng);
    for (const f of [m4Multiply, m4MultiplyAffine]) {
      const expected = f(new Float64Array(16), 0, a.m, 0, b.m, 0);
      const outA = Float64Array.from(a.m);
      f(outA, 0, outA, 0, b.m, 0);
      const outB = Float64Array.from(b.m);
      f(outB, 0, a.m, 0, outB, 0);
      expect(maxAbsDiff(outA, 0, expected, 0)).toBeLessThan(TOL);
      expect(maxAbsDiff(outB, 0, expected, 0)).toBeLessThan(TOL);
    }
  });

  it('work at offsets inside one buffer', () => {
    const rng = mulberry32(34);
    const a = randomRigid(rng), b = randomRigid(rng);
    const buf = new Float64Array(50);
    buf.set(a.m, 1);
    buf.set(b.m, 17);
    m4MultiplyAffine(buf, 33, buf, 1, buf, 17);
    const expected = m4MultiplyAffine(new Float64Array(16), 0, a.m, 0, b.m, 0);
    expect(maxAbsDiff(buf, 33, expected, 0)).toBeLessThan(TOL);
    expect(buf[49]).toBe(0);
  });
});

describe('m4InvertRigid', () => {
  it('gives the inverse: M * inv(M) and inv(M) * M are the identity', () => {
    const rng = mulberry32(35);
    for (let trial = 0; trial < 50; trial++) {
      const { m } = randomRigid(rng);
      const inv = m4InvertRigid(new Float64Array(16), 0, m, 0);
      expect(maxAbsDiff(m4Multiply(new Float64Array(16), 0, m, 0, inv, 0), 0, IDENTITY, 0)).toBeLessThan(TOL);
      expect(maxAbsDiff(m4Multiply(new Float64Array(16), 0, inv, 0, m, 0), 0, IDENTITY, 0)).toBeLessThan(TOL);
    }
  });

  it('inverts in place when out aliases the input', () => {
    const { m } = randomRigid(mulberry32(36));
    const expected = m4InvertRigid(new Float64Array(16), 0, m, 0);
    const inPlace = Float64Array.from(m);
    m4InvertRigid(inPlace, 0, inPlace, 0);
    expect(maxAbsDiff(inPlace, 0, expected, 0)).toBeLessThan(TOL);
  });
});
