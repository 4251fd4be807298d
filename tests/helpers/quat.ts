/**
 * Quaternion helpers for tests, written independently of src/core/math so that they can
 * check it: angles between rotations (q and -q equal), random rotations, float64 log/exp.
 * Layout x y z w, like the code under test.
 */
import type { Num } from '../../src/core/math/vec3.ts';
import type { Rng } from './rng.ts';

const RAD_TO_DEG = 180 / Math.PI;

/**
 * The angle in degrees of the rotation between a (at ao) and b (at bo), with q ~ -q. Neither
 * needs unit length. Uses atan2 of the relative rotation, which stays accurate near zero
 * (acos of a dot product loses half the digits there).
 */
export function quatAngleDeg(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number): number {
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2], aw = a[ao + 3];
  const bx = b[bo], by = b[bo + 1], bz = b[bo + 2], bw = b[bo + 3];
  // r = conj(a) * b
  const rx = aw * bx - ax * bw - ay * bz + az * by;
  const ry = aw * by - ay * bw - az * bx + ax * bz;
  const rz = aw * bz - az * bw - ax * by + ay * bx;
  const rw = aw * bw + ax * bx + ay * by + az * bz;
  const s = Math.sqrt(rx * rx + ry * ry + rz * rz);
  return 2 * Math.atan2(s, Math.abs(rw)) * RAD_TO_DEG;
}

/** Euclidean length of the 4 numbers at o. */
export function quatLength(q: ArrayLike<number>, o = 0): number {
  return Math.sqrt(q[o] * q[o] + q[o + 1] * q[o + 1] + q[o + 2] * q[o + 2] + q[o + 3] * q[o + 3]);
}

/** A uniformly random unit vector, written into out at o. */
export function randomUnitVector<T extends Num = Float64Array>(rng: Rng, out: T = new Float64Array(3) as T, o = 0): T {
  const z = 2 * rng() - 1;
  const phi = 2 * Math.PI * rng();
  const r = Math.sqrt(1 - z * z);
  out[o] = r * Math.cos(phi);
  out[o + 1] = r * Math.sin(phi);
  out[o + 2] = z;
  return out;
}

/** A uniformly random rotation (Shoemake's method), written into out at o. */
export function randomUnitQuat<T extends Num = Float64Array>(rng: Rng, out: T = new Float64Array(4) as T, o = 0): T {
  const u1 = rng(), u2 = 2 * Math.PI * rng(), u3 = 2 * Math.PI * rng();
  const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
  out[o] = a * Math.sin(u2);
  out[o + 1] = a * Math.cos(u2);
  out[o + 2] = b * Math.sin(u3);
  out[o + 3] = b * Math.cos(u3);
  return out;
}

/** The rotation by angleRad about the unit axis (x, y, z), written into out at o. */
export function axisAngleQuat<T extends Num = Float64Array>(
  x: number, y: number, z: number, angleRad: number, out: T = new Float64Array(4) as T, o = 0,
): T {
  const s = Math.sin(angleRad / 2);
  out[o] = x * s;
  out[o + 1] = y * s;
  out[o + 2] = z * s;
  out[o + 3] = Math.cos(angleRad / 2);
  return out;
}

/**
 * A rotation by an angle uniform in [0, maxAngleRad] about a uniformly random axis, written
 * into out at o.
 */
export function randomRotationUpTo<T extends Num = Float64Array>(rng: Rng, maxAngleRad: number, out: T = new Float64Array(4) as T, o = 0): T {
  const axis = randomUnitVector(rng);
  return axisAngleQuat(axis[0], axis[1], axis[2], maxAngleRad * rng(), out, o);
}

/** out = a * b in float64 (apply b first). out may alias neither input. */
export function mulQuat<T extends Num = Float64Array>(
  a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, out: T = new Float64Array(4) as T, o = 0,
): T {
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2], aw = a[ao + 3];
  const bx = b[bo], by = b[bo + 1], bz = b[bo + 2], bw = b[bo + 3];
  out[o] = aw * bx + ax * bw + ay * bz - az * by;
  out[o + 1] = aw * by + ay * bw + az * bx - ax * bz;
  out[o + 2] = aw * bz + az * bw + ax * by - ay * bx;
  out[o + 3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/** Rotates the vector v by the unit quaternion q through the matrix-free sandwich q v q*. */
export function rotateBySandwich(q: ArrayLike<number>, qo: number, v: ArrayLike<number>, vo: number): Float64Array {
  const p = [v[vo], v[vo + 1], v[vo + 2], 0];
  const conj = [-q[qo], -q[qo + 1], -q[qo + 2], q[qo + 3]];
  const r = mulQuat(mulQuat(q, qo, p, 0), 0, conj, 0);
  return Float64Array.of(r[0], r[1], r[2]);
}

/** Degrees to radians. */
export function deg(d: number): number {
  return (d * Math.PI) / 180;
}
