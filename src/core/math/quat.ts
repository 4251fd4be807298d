/**
 * Flat quaternion functions over typed arrays with offsets, layout x y z w. Every function
 * writes into `out` at `o`; `out` may alias any input. Unit quaternions unless said.
 * Allocates: no (all of them).
 */
import type { Num } from './vec3.ts';

/** out = identity. */
export function qIdentity(out: Num, o: number): Num {
  out[o] = 0;
  out[o + 1] = 0;
  out[o + 2] = 0;
  out[o + 3] = 1;
  return out;
}

/** out = (x, y, z, w). */
export function qSet(out: Num, o: number, x: number, y: number, z: number, w: number): Num {
  out[o] = x;
  out[o + 1] = y;
  out[o + 2] = z;
  out[o + 3] = w;
  return out;
}

/** out = a. */
export function qCopy(out: Num, o: number, a: Num, ao: number): Num {
  out[o] = a[ao];
  out[o + 1] = a[ao + 1];
  out[o + 2] = a[ao + 2];
  out[o + 3] = a[ao + 3];
  return out;
}

/** out = a * b (apply b first, then a). */
export function qMultiply(out: Num, o: number, a: Num, ao: number, b: Num, bo: number): Num {
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2], aw = a[ao + 3];
  const bx = b[bo], by = b[bo + 1], bz = b[bo + 2], bw = b[bo + 3];
  out[o] = ax * bw + aw * bx + ay * bz - az * by;
  out[o + 1] = ay * bw + aw * by + az * bx - ax * bz;
  out[o + 2] = az * bw + aw * bz + ax * by - ay * bx;
  out[o + 3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/** out = conjugate of a (the inverse of a unit quaternion). */
export function qConjugate(out: Num, o: number, a: Num, ao: number): Num {
  out[o] = -a[ao];
  out[o + 1] = -a[ao + 1];
  out[o + 2] = -a[ao + 2];
  out[o + 3] = a[ao + 3];
  return out;
}

/** 4-D dot product. */
export function qDot(a: Num, ao: number, b: Num, bo: number): number {
  return a[ao] * b[bo] + a[ao + 1] * b[bo + 1] + a[ao + 2] * b[bo + 2] + a[ao + 3] * b[bo + 3];
}

/** out = a / |a|; a zero quaternion becomes the identity. */
export function qNormalize(out: Num, o: number, a: Num, ao: number): Num {
  const x = a[ao], y = a[ao + 1], z = a[ao + 2], w = a[ao + 3];
  const len2 = x * x + y * y + z * z + w * w;
  if (!(len2 > 0)) return qIdentity(out, o);
  const inv = 1 / Math.sqrt(len2);
  out[o] = x * inv;
  out[o + 1] = y * inv;
  out[o + 2] = z * inv;
  out[o + 3] = w * inv;
  return out;
}

/** Normalized linear interpolation from a to b by t, along the shorter arc. */
export function qNlerp(out: Num, o: number, a: Num, ao: number, b: Num, bo: number, t: number): Num {
  const s = qDot(a, ao, b, bo) < 0 ? -t : t;
  const u = 1 - t;
  out[o] = a[ao] * u + b[bo] * s;
  out[o + 1] = a[ao + 1] * u + b[bo + 1] * s;
  out[o + 2] = a[ao + 2] * u + b[bo + 2] * s;
  out[o + 3] = a[ao + 3] * u + b[bo + 3] * s;
  return qNormalize(out, o, out, o);
}

/** Scratch for {@link qSlerp}'s t. */
const SLERP_T = new Float64Array(1);

/** Spherical linear interpolation from a to b by t, along the shorter arc. */
export function qSlerp(out: Num, o: number, a: Num, ao: number, b: Num, bo: number, t: number): Num {
  SLERP_T[0] = t;
  qSlerpAt(out, o, a, ao, b, bo, SLERP_T, 0);
  return out;
}

/**
 * {@link qSlerp} with t read from `t[ti]`, for per-frame code: no double crosses the call.
 * Normalizes in double precision before it stores (out may be a Float32Array, and may alias
 * a or b). Allocates: no.
 */
export function qSlerpAt(out: Num, o: number, a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, t: ArrayLike<number>, ti: number): void {
  const k = t[ti];
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2], aw = a[ao + 3];
  let bx = b[bo], by = b[bo + 1], bz = b[bo + 2], bw = b[bo + 3];
  let cos = ax * bx + ay * by + az * bz + aw * bw;
  if (cos < 0) {
    cos = -cos;
    bx = -bx; by = -by; bz = -bz; bw = -bw;
  }
  let ka = 1 - k, kb = k;
  if (cos < 0.9995) {
    const theta = Math.acos(cos);
    const inv = 1 / Math.sin(theta);
    ka = Math.sin((1 - k) * theta) * inv;
    kb = Math.sin(k * theta) * inv;
  }
  const x = ax * ka + bx * kb, y = ay * ka + by * kb, z = az * ka + bz * kb, w = aw * ka + bw * kb;
  const len2 = x * x + y * y + z * z + w * w;
  if (!(len2 > 0)) {
    out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 1;
    return;
  }
  const inv = 1 / Math.sqrt(len2);
  out[o] = x * inv; out[o + 1] = y * inv; out[o + 2] = z * inv; out[o + 3] = w * inv;
}

/** out = rotation by `angle` radians about the axis (ax, ay, az), which need not be unit length. */
export function qFromAxisAngle(out: Num, o: number, ax: number, ay: number, az: number, angle: number): Num {
  const len = Math.sqrt(ax * ax + ay * ay + az * az);
  if (!(len > 0)) return qIdentity(out, o);
  const s = Math.sin(angle / 2) / len;
  out[o] = ax * s;
  out[o + 1] = ay * s;
  out[o + 2] = az * s;
  out[o + 3] = Math.cos(angle / 2);
  return out;
}

/** out(vec3) = q rotating v. */
export function qRotateVec3(out: Num, o: number, q: Num, qo: number, v: Num, vo: number): Num {
  const qx = q[qo], qy = q[qo + 1], qz = q[qo + 2], qw = q[qo + 3];
  const vx = v[vo], vy = v[vo + 1], vz = v[vo + 2];
  // t = 2 * cross(q.xyz, v); v' = v + w * t + cross(q.xyz, t)
  const tx = 2 * (qy * vz - qz * vy);
  const ty = 2 * (qz * vx - qx * vz);
  const tz = 2 * (qx * vy - qy * vx);
  out[o] = vx + qw * tx + qy * tz - qz * ty;
  out[o + 1] = vy + qw * ty + qz * tx - qx * tz;
  out[o + 2] = vz + qw * tz + qx * ty - qy * tx;
  return out;
}

/** The angle in radians (0..pi) of the rotation that takes a to b; q and -q count as equal. */
export function qAngleBetween(a: Num, ao: number, b: Num, bo: number): number {
  const d = Math.abs(qDot(a, ao, b, bo));
  return 2 * Math.acos(d > 1 ? 1 : d);
}

/**
 * Swing-twist split of q about the unit axis at `axis[ao..ao+2]`: q = swing * twist, where
 * twist rotates about the axis and swing about an axis perpendicular to it. Writes both.
 * (The axis comes in an array so that no double is boxed across the call.)
 */
export function qSwingTwist(
  swingOut: Num, so: number, twistOut: Num, to: number,
  q: Num, qo: number, axis: Num, ao: number,
): void {
  const ax = axis[ao], ay = axis[ao + 1], az = axis[ao + 2];
  const qx = q[qo], qy = q[qo + 1], qz = q[qo + 2], qw = q[qo + 3];
  const p = qx * ax + qy * ay + qz * az;
  const tx = ax * p, ty = ay * p, tz = az * p;
  const len2 = tx * tx + ty * ty + tz * tz + qw * qw;
  if (len2 < 1e-12) {
    // A 180-degree swing: the twist is undefined; take none.
    qIdentity(twistOut, to);
  } else {
    const inv = 1 / Math.sqrt(len2);
    twistOut[to] = tx * inv;
    twistOut[to + 1] = ty * inv;
    twistOut[to + 2] = tz * inv;
    twistOut[to + 3] = qw * inv;
  }
  // swing = q * conj(twist)
  const wx = -twistOut[to], wy = -twistOut[to + 1], wz = -twistOut[to + 2], ww = twistOut[to + 3];
  swingOut[so] = qx * ww + qw * wx + qy * wz - qz * wy;
  swingOut[so + 1] = qy * ww + qw * wy + qz * wx - qx * wz;
  swingOut[so + 2] = qz * ww + qw * wz + qx * wy - qy * wx;
  swingOut[so + 3] = qw * ww - qx * wx - qy * wy - qz * wz;
}

/**
 * out = the rotation that turns +Z toward the direction (dx, dy, dz) with +Y kept as close to
 * the up vector (ux, uy, uz) as it can be (a camera-free "look rotation"). A zero direction
 * gives the identity; an up vector parallel to the direction falls back to +X as right.
 */
export function qLookRotation(
  out: Num, o: number, dx: number, dy: number, dz: number, ux: number, uy: number, uz: number,
): Num {
  let fl = Math.sqrt(dx * dx + dy * dy + dz * dz);
  if (!(fl > 0)) return qIdentity(out, o);
  const fx = dx / fl, fy = dy / fl, fz = dz / fl;
  // right = up x forward
  let rx = uy * fz - uz * fy, ry = uz * fx - ux * fz, rz = ux * fy - uy * fx;
  fl = Math.sqrt(rx * rx + ry * ry + rz * rz);
  if (fl < 1e-9) {
    rx = 1; ry = 0; rz = 0;
    // make right orthogonal to forward
    const d = rx * fx;
    rx -= d * fx; ry -= d * fy; rz -= d * fz;
    fl = Math.sqrt(rx * rx + ry * ry + rz * rz);
    if (fl < 1e-9) { rx = 0; ry = 0; rz = -1; fl = 1; }
  }
  rx /= fl; ry /= fl; rz /= fl;
  // up' = forward x right
  const vx = fy * rz - fz * ry, vy = fz * rx - fx * rz, vz = fx * ry - fy * rx;
  return qFromBasis(out, o, rx, ry, rz, vx, vy, vz, fx, fy, fz);
}

/** out = the rotation whose matrix has columns X = (m00, m10, m20), Y, Z (orthonormal). */
export function qFromBasis(
  out: Num, o: number,
  m00: number, m10: number, m20: number, m01: number, m11: number, m21: number,
  m02: number, m12: number, m22: number,
): Num {
  const trace = m00 + m11 + m22;
  if (trace > 0) {
    const s = 0.5 / Math.sqrt(trace + 1);
    out[o + 3] = 0.25 / s;
    out[o] = (m21 - m12) * s;
    out[o + 1] = (m02 - m20) * s;
    out[o + 2] = (m10 - m01) * s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    out[o + 3] = (m21 - m12) / s;
    out[o] = 0.25 * s;
    out[o + 1] = (m01 + m10) / s;
    out[o + 2] = (m02 + m20) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    out[o + 3] = (m02 - m20) / s;
    out[o] = (m01 + m10) / s;
    out[o + 1] = 0.25 * s;
    out[o + 2] = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    out[o + 3] = (m10 - m01) / s;
    out[o] = (m02 + m20) / s;
    out[o + 1] = (m12 + m21) / s;
    out[o + 2] = 0.25 * s;
  }
  return qNormalize(out, o, out, o);
}

/** out(vec3) = log of unit q as a rotation vector (axis * angle, radians), for the shorter arc. */
export function qLog(out: Num, o: number, q: Num, qo: number): Num {
  let x = q[qo], y = q[qo + 1], z = q[qo + 2], w = q[qo + 3];
  if (w < 0) { x = -x; y = -y; z = -z; w = -w; }
  const s = Math.sqrt(x * x + y * y + z * z);
  // angle = 2 atan2(s, w); for small s, 2 atan2(s, w) / s -> 2 / w
  const k = s > 1e-8 ? (2 * Math.atan2(s, w)) / s : 2 / (w > 0 ? w : 1);
  out[o] = x * k;
  out[o + 1] = y * k;
  out[o + 2] = z * k;
  return out;
}

/** out(quat) = exp of the rotation vector v (axis * angle, radians). */
export function qExp(out: Num, o: number, v: Num, vo: number): Num {
  const x = v[vo], y = v[vo + 1], z = v[vo + 2];
  const angle = Math.sqrt(x * x + y * y + z * z);
  const half = angle / 2;
  const k = angle > 1e-8 ? Math.sin(half) / angle : 0.5;
  out[o] = x * k;
  out[o + 1] = y * k;
  out[o + 2] = z * k;
  out[o + 3] = Math.cos(half);
  return out;
}
