/**
 * Column-major 4x4 matrices (three.js and WebGL layout) on typed arrays with offsets.
 * Allocates: no.
 */
import type { Num } from './vec3.ts';

/** out = the matrix of translation t (at to) and rotation q (at qo), unit scale. */
export function m4FromTR(out: Num, o: number, t: Num, to: number, q: Num, qo: number): Num {
  const x = q[qo], y = q[qo + 1], z = q[qo + 2], w = q[qo + 3];
  const x2 = x + x, y2 = y + y, z2 = z + z;
  const xx = x * x2, xy = x * y2, xz = x * z2;
  const yy = y * y2, yz = y * z2, zz = z * z2;
  const wx = w * x2, wy = w * y2, wz = w * z2;
  out[o] = 1 - (yy + zz); out[o + 1] = xy + wz; out[o + 2] = xz - wy; out[o + 3] = 0;
  out[o + 4] = xy - wz; out[o + 5] = 1 - (xx + zz); out[o + 6] = yz + wx; out[o + 7] = 0;
  out[o + 8] = xz + wy; out[o + 9] = yz - wx; out[o + 10] = 1 - (xx + yy); out[o + 11] = 0;
  out[o + 12] = t[to]; out[o + 13] = t[to + 1]; out[o + 14] = t[to + 2]; out[o + 15] = 1;
  return out;
}

/** out = a * b for general 4x4 matrices (safe when out aliases a or b). */
export function m4Multiply(out: Num, o: number, a: Num, ao: number, b: Num, bo: number): Num {
  const a00 = a[ao], a10 = a[ao + 1], a20 = a[ao + 2], a30 = a[ao + 3];
  const a01 = a[ao + 4], a11 = a[ao + 5], a21 = a[ao + 6], a31 = a[ao + 7];
  const a02 = a[ao + 8], a12 = a[ao + 9], a22 = a[ao + 10], a32 = a[ao + 11];
  const a03 = a[ao + 12], a13 = a[ao + 13], a23 = a[ao + 14], a33 = a[ao + 15];
  for (let c = 0; c < 4; c++) {
    const b0 = b[bo + 4 * c], b1 = b[bo + 4 * c + 1], b2 = b[bo + 4 * c + 2], b3 = b[bo + 4 * c + 3];
    out[o + 4 * c] = a00 * b0 + a01 * b1 + a02 * b2 + a03 * b3;
    out[o + 4 * c + 1] = a10 * b0 + a11 * b1 + a12 * b2 + a13 * b3;
    out[o + 4 * c + 2] = a20 * b0 + a21 * b1 + a22 * b2 + a23 * b3;
    out[o + 4 * c + 3] = a30 * b0 + a31 * b1 + a32 * b2 + a33 * b3;
  }
  return out;
}

/**
 * out = a * b where both are affine (last row 0 0 0 1), which is all that skeletons produce.
 * About 40% fewer multiplies than {@link m4Multiply}.
 */
export function m4MultiplyAffine(out: Num, o: number, a: Num, ao: number, b: Num, bo: number): Num {
  const a00 = a[ao], a10 = a[ao + 1], a20 = a[ao + 2];
  const a01 = a[ao + 4], a11 = a[ao + 5], a21 = a[ao + 6];
  const a02 = a[ao + 8], a12 = a[ao + 9], a22 = a[ao + 10];
  const a03 = a[ao + 12], a13 = a[ao + 13], a23 = a[ao + 14];
  const b00 = b[bo], b10 = b[bo + 1], b20 = b[bo + 2];
  const b01 = b[bo + 4], b11 = b[bo + 5], b21 = b[bo + 6];
  const b02 = b[bo + 8], b12 = b[bo + 9], b22 = b[bo + 10];
  const b03 = b[bo + 12], b13 = b[bo + 13], b23 = b[bo + 14];
  out[o] = a00 * b00 + a01 * b10 + a02 * b20;
  out[o + 1] = a10 * b00 + a11 * b10 + a12 * b20;
  out[o + 2] = a20 * b00 + a21 * b10 + a22 * b20;
  out[o + 3] = 0;
  out[o + 4] = a00 * b01 + a01 * b11 + a02 * b21;
  out[o + 5] = a10 * b01 + a11 * b11 + a12 * b21;
  out[o + 6] = a20 * b01 + a21 * b11 + a22 * b21;
  out[o + 7] = 0;
  out[o + 8] = a00 * b02 + a01 * b12 + a02 * b22;
  out[o + 9] = a10 * b02 + a11 * b12 + a12 * b22;
  out[o + 10] = a20 * b02 + a21 * b12 + a22 * b22;
  out[o + 11] = 0;
  out[o + 12] = a00 * b03 + a01 * b13 + a02 * b23 + a03;
  out[o + 13] = a10 * b03 + a11 * b13 + a12 * b23 + a13;
  out[o + 14] = a20 * b03 + a21 * b13 + a22 * b23 + a23;
  out[o + 15] = 1;
  return out;
}

/** out = inverse of an affine rigid matrix (rotation + translation, unit scale). */
export function m4InvertRigid(out: Num, o: number, a: Num, ao: number): Num {
  const r00 = a[ao], r10 = a[ao + 1], r20 = a[ao + 2];
  const r01 = a[ao + 4], r11 = a[ao + 5], r21 = a[ao + 6];
  const r02 = a[ao + 8], r12 = a[ao + 9], r22 = a[ao + 10];
  const tx = a[ao + 12], ty = a[ao + 13], tz = a[ao + 14];
  out[o] = r00; out[o + 1] = r01; out[o + 2] = r02; out[o + 3] = 0;
  out[o + 4] = r10; out[o + 5] = r11; out[o + 6] = r12; out[o + 7] = 0;
  out[o + 8] = r20; out[o + 9] = r21; out[o + 10] = r22; out[o + 11] = 0;
  out[o + 12] = -(r00 * tx + r10 * ty + r20 * tz);
  out[o + 13] = -(r01 * tx + r11 * ty + r21 * tz);
  out[o + 14] = -(r02 * tx + r12 * ty + r22 * tz);
  out[o + 15] = 1;
  return out;
}
