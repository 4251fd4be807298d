/**
 * Flat vec3 functions over typed arrays with offsets. Every function writes into `out` at
 * `o` and reads its inputs at their own offsets; `out` may alias an input.
 * Allocates: no (all of them).
 */

/** Any array of numbers a pose or scratch buffer can be. */
export type Num = Float32Array | Float64Array | number[];

/** out = (x, y, z). */
export function v3Set(out: Num, o: number, x: number, y: number, z: number): Num {
  out[o] = x;
  out[o + 1] = y;
  out[o + 2] = z;
  return out;
}

/** out = a. */
export function v3Copy(out: Num, o: number, a: Num, ao: number): Num {
  out[o] = a[ao];
  out[o + 1] = a[ao + 1];
  out[o + 2] = a[ao + 2];
  return out;
}

/** out = a + b. */
export function v3Add(out: Num, o: number, a: Num, ao: number, b: Num, bo: number): Num {
  out[o] = a[ao] + b[bo];
  out[o + 1] = a[ao + 1] + b[bo + 1];
  out[o + 2] = a[ao + 2] + b[bo + 2];
  return out;
}

/** out = a - b. */
export function v3Sub(out: Num, o: number, a: Num, ao: number, b: Num, bo: number): Num {
  out[o] = a[ao] - b[bo];
  out[o + 1] = a[ao + 1] - b[bo + 1];
  out[o + 2] = a[ao + 2] - b[bo + 2];
  return out;
}

/** out = a * s. */
export function v3Scale(out: Num, o: number, a: Num, ao: number, s: number): Num {
  out[o] = a[ao] * s;
  out[o + 1] = a[ao + 1] * s;
  out[o + 2] = a[ao + 2] * s;
  return out;
}

/** Dot product a . b. */
export function v3Dot(a: Num, ao: number, b: Num, bo: number): number {
  return a[ao] * b[bo] + a[ao + 1] * b[bo + 1] + a[ao + 2] * b[bo + 2];
}

/** out = a x b (safe when out aliases a or b). */
export function v3Cross(out: Num, o: number, a: Num, ao: number, b: Num, bo: number): Num {
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2];
  const bx = b[bo], by = b[bo + 1], bz = b[bo + 2];
  out[o] = ay * bz - az * by;
  out[o + 1] = az * bx - ax * bz;
  out[o + 2] = ax * by - ay * bx;
  return out;
}

/** Euclidean length of a (uses Math.sqrt, not Math.hypot, which is slow in V8). */
export function v3Length(a: Num, ao: number): number {
  return Math.sqrt(a[ao] * a[ao] + a[ao + 1] * a[ao + 1] + a[ao + 2] * a[ao + 2]);
}

/** Distance between a and b. */
export function v3Distance(a: Num, ao: number, b: Num, bo: number): number {
  const dx = a[ao] - b[bo], dy = a[ao + 1] - b[bo + 1], dz = a[ao + 2] - b[bo + 2];
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
}

/** out = a / |a|; a zero vector stays zero. */
export function v3Normalize(out: Num, o: number, a: Num, ao: number): Num {
  const x = a[ao], y = a[ao + 1], z = a[ao + 2];
  const len2 = x * x + y * y + z * z;
  const inv = len2 > 0 ? 1 / Math.sqrt(len2) : 0;
  out[o] = x * inv;
  out[o + 1] = y * inv;
  out[o + 2] = z * inv;
  return out;
}

/** out = a + (b - a) * t. */
export function v3Lerp(out: Num, o: number, a: Num, ao: number, b: Num, bo: number, t: number): Num {
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2];
  out[o] = ax + (b[bo] - ax) * t;
  out[o + 1] = ay + (b[bo + 1] - ay) * t;
  out[o + 2] = az + (b[bo + 2] - az) * t;
  return out;
}
