/**
 * Small rotation helpers for authoring clips, on float64 scratch (clip generation is
 * bind-time work: it runs once per skeleton, so these favour clarity over speed).
 *
 * Conventions (the character faces +Z, +X is its left, +Y up):
 * - pitch is about +X: positive tips +Y toward +Z (bend forward, nod down, toes down);
 * - yaw is about +Y: positive turns +Z toward +X (turn to the character's left);
 * - roll is about +Z: positive tips +Y toward -X (lean to the character's right).
 */
import { qFromAxisAngle, qMultiply, qNormalize } from '../../core/math/index.ts';
import type { Num } from '../../core/math/index.ts';

const _a = new Float64Array(4);
const _b = new Float64Array(4);

/** out = Ry(yaw) * Rx(pitch) * Rz(roll), radians. Returns out. */
export function qYawPitchRoll(out: Num, o: number, yaw: number, pitch: number, roll: number): Num {
  qFromAxisAngle(_a, 0, 0, 1, 0, yaw);
  qFromAxisAngle(_b, 0, 1, 0, 0, pitch);
  qMultiply(_a, 0, _a, 0, _b, 0);
  qFromAxisAngle(_b, 0, 0, 0, 1, roll);
  return qMultiply(out, o, _a, 0, _b, 0);
}

/** out = a rotation about the x, y or z axis (0, 1, 2) by `angle` radians. */
export function qAxis(out: Num, o: number, axis: 0 | 1 | 2, angle: number): Num {
  return qFromAxisAngle(out, o, axis === 0 ? 1 : 0, axis === 1 ? 1 : 0, axis === 2 ? 1 : 0, angle);
}

/** out = a * (rotation about axis by angle): appends a local rotation to `a`. */
export function qAppendAxis(out: Num, o: number, a: Num, ao: number, axis: 0 | 1 | 2, angle: number): Num {
  qAxis(_b, 0, axis, angle);
  return qMultiply(out, o, a, ao, _b, 0);
}

/**
 * out = the mirror image of q across the YZ plane (x -> -x): the right-side twin of a
 * left-side rotation. Mirroring is a homomorphism, so mirrored products are products of
 * mirrored factors.
 */
export function qMirrorX(out: Num, o: number, q: Num, qo: number): Num {
  out[o] = q[qo];
  out[o + 1] = -q[qo + 1];
  out[o + 2] = -q[qo + 2];
  out[o + 3] = q[qo + 3];
  return out;
}

/** out = conj(a) * b: b expressed in a's frame (a local rotation from two world ones). */
export function qLocal(out: Num, o: number, a: Num, ao: number, b: Num, bo: number): Num {
  _a[0] = -a[ao]; _a[1] = -a[ao + 1]; _a[2] = -a[ao + 2]; _a[3] = a[ao + 3];
  return qMultiply(out, o, _a, 0, b, bo);
}

/**
 * out = the rotation taking the orthonormal frame (u0, s0, u0 x s0) to (u1, s1, u1 x s1).
 * `u*` and `s*` are unit vectors at offsets; `s` is orthogonalised against `u` first.
 */
export function qFrameToFrame(
  out: Num, o: number, u0: Num, u0o: number, s0: Num, s0o: number, u1: Num, u1o: number, s1: Num, s1o: number,
): Num {
  // B = [u, s', w] (columns) for both frames; R = B1 * B0^T
  const m0 = frame(u0, u0o, s0, s0o, _m0);
  const m1 = frame(u1, u1o, s1, s1o, _m1);
  const r = _r;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      r[3 * i + j] = m1[i] * m0[j] + m1[3 + i] * m0[3 + j] + m1[6 + i] * m0[6 + j];
    }
  }
  // r is row-major: r[3*i + j] = R_ij
  return quatFromRowMajor(out, o, r);
}

const _m0 = new Float64Array(9);
const _m1 = new Float64Array(9);
const _r = new Float64Array(9);

/** Writes columns u, s', w (each 3, consecutive) into m. */
function frame(u: Num, uo: number, s: Num, so: number, m: Float64Array): Float64Array {
  const ux = u[uo], uy = u[uo + 1], uz = u[uo + 2];
  const d = s[so] * ux + s[so + 1] * uy + s[so + 2] * uz;
  let sx = s[so] - d * ux, sy = s[so + 1] - d * uy, sz = s[so + 2] - d * uz;
  const len = Math.sqrt(sx * sx + sy * sy + sz * sz);
  sx /= len; sy /= len; sz /= len;
  m[0] = ux; m[1] = uy; m[2] = uz;
  m[3] = sx; m[4] = sy; m[5] = sz;
  m[6] = uy * sz - uz * sy; m[7] = uz * sx - ux * sz; m[8] = ux * sy - uy * sx;
  return m;
}

/** Quaternion of a row-major 3x3 rotation matrix (Shepperd's method). */
function quatFromRowMajor(out: Num, o: number, r: Float64Array): Num {
  const m00 = r[0], m01 = r[1], m02 = r[2], m10 = r[3], m11 = r[4], m12 = r[5], m20 = r[6], m21 = r[7], m22 = r[8];
  const trace = m00 + m11 + m22;
  if (trace > 0) {
    const s = 0.5 / Math.sqrt(trace + 1);
    out[o + 3] = 0.25 / s; out[o] = (m21 - m12) * s; out[o + 1] = (m02 - m20) * s; out[o + 2] = (m10 - m01) * s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    out[o + 3] = (m21 - m12) / s; out[o] = 0.25 * s; out[o + 1] = (m01 + m10) / s; out[o + 2] = (m02 + m20) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    out[o + 3] = (m02 - m20) / s; out[o] = (m01 + m10) / s; out[o + 1] = 0.25 * s; out[o + 2] = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    out[o + 3] = (m10 - m01) / s; out[o] = (m02 + m20) / s; out[o + 1] = (m12 + m21) / s; out[o + 2] = 0.25 * s;
  }
  return qNormalize(out, o, out, o);
}

/** Writes R_x(angle) v into out (vec3): the pitch of a foot applied to an offset. */
export function rotateX(out: Num, o: number, v: Num, vo: number, angle: number): Num {
  const c = Math.cos(angle), s = Math.sin(angle);
  const x = v[vo], y = v[vo + 1], z = v[vo + 2];
  out[o] = x; out[o + 1] = y * c - z * s; out[o + 2] = y * s + z * c;
  return out;
}

/** Writes R_y(angle) v into out (vec3). */
export function rotateY(out: Num, o: number, v: Num, vo: number, angle: number): Num {
  const c = Math.cos(angle), s = Math.sin(angle);
  const x = v[vo], y = v[vo + 1], z = v[vo + 2];
  out[o] = x * c + z * s; out[o + 1] = y; out[o + 2] = -x * s + z * c;
  return out;
}
