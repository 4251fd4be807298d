import { describe, expect, it } from 'vitest';
import {
  v3Add, v3Copy, v3Cross, v3Distance, v3Dot, v3Length, v3Lerp, v3Normalize, v3Scale, v3Set, v3Sub,
} from '../../../src/core/math/index.ts';

const TOL = 1e-12;

function near(a: ArrayLike<number>, b: readonly number[], ao = 0): boolean {
  for (let k = 0; k < b.length; k++) if (!(Math.abs(a[ao + k] - b[k]) < TOL)) return false;
  return true;
}

describe('vec3', () => {
  it('sets, copies, adds, subtracts and scales at offsets', () => {
    const buf = new Float64Array(12);
    v3Set(buf, 1, 1, 2, 3);
    v3Set(buf, 4, 10, 20, 30);
    v3Copy(buf, 7, buf, 1);
    expect(near(buf, [1, 2, 3], 7)).toBe(true);
    expect(near(v3Add(new Float64Array(3), 0, buf, 1, buf, 4), [11, 22, 33])).toBe(true);
    expect(near(v3Sub(new Float64Array(3), 0, buf, 4, buf, 1), [9, 18, 27])).toBe(true);
    expect(near(v3Scale(new Float64Array(3), 0, buf, 1, -2), [-2, -4, -6])).toBe(true);
    expect(buf[0]).toBe(0);
    expect(buf[10]).toBe(0);
  });

  it('adds, subtracts and scales in place when out aliases an input', () => {
    const a = [1, 2, 3], b = [4, 5, 6];
    v3Add(a, 0, a, 0, b, 0);
    expect(a).toEqual([5, 7, 9]);
    v3Sub(b, 0, a, 0, b, 0);
    expect(b).toEqual([1, 2, 3]);
    v3Scale(b, 0, b, 0, 3);
    expect(b).toEqual([3, 6, 9]);
  });

  it('dot and cross follow the right-hand rule, also in place', () => {
    const x = [1, 0, 0], y = [0, 1, 0];
    expect(v3Dot([1, 2, 3], 0, [4, -5, 6], 0)).toBe(12);
    expect(near(v3Cross(new Float64Array(3), 0, x, 0, y, 0), [0, 0, 1])).toBe(true);
    const a = [1, 2, 3], b = [-2, 0.5, 4];
    const expected = [2 * 4 - 3 * 0.5, 3 * -2 - 1 * 4, 1 * 0.5 - 2 * -2];
    v3Cross(a, 0, a, 0, b, 0);
    expect(near(a, expected)).toBe(true);
    const c = [1, 2, 3];
    v3Cross(b, 0, c, 0, b, 0);
    expect(near(b, expected)).toBe(true);
  });

  it('length, distance and normalize', () => {
    expect(v3Length([3, 4, 12], 0)).toBe(13);
    expect(v3Distance([1, 1, 1], 0, [4, 5, 13], 0)).toBe(13);
    const v = [3, 4, 12];
    v3Normalize(v, 0, v, 0);
    expect(near(v, [3 / 13, 4 / 13, 12 / 13])).toBe(true);
    expect(Math.abs(v3Length(v, 0) - 1)).toBeLessThan(TOL);
  });

  it('normalize leaves a zero vector at zero rather than NaN', () => {
    expect(Array.from(v3Normalize(new Float64Array(3), 0, [0, 0, 0], 0))).toEqual([0, 0, 0]);
  });

  it('lerps from a (t = 0) to b (t = 1), in place on either end', () => {
    const a = [0, 10, -2], b = [4, 20, 2];
    expect(near(v3Lerp(new Float64Array(3), 0, a, 0, b, 0, 0), a)).toBe(true);
    expect(near(v3Lerp(new Float64Array(3), 0, a, 0, b, 0, 1), b)).toBe(true);
    expect(near(v3Lerp(new Float64Array(3), 0, a, 0, b, 0, 0.25), [1, 12.5, -1])).toBe(true);
    const inA = a.slice();
    v3Lerp(inA, 0, inA, 0, b, 0, 0.5);
    expect(near(inA, [2, 15, 0])).toBe(true);
    const inB = b.slice();
    v3Lerp(inB, 0, a, 0, inB, 0, 0.5);
    expect(near(inB, [2, 15, 0])).toBe(true);
  });
});
