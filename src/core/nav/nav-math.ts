/**
 * Angle helpers for navigation that use only `+ - * /` and comparisons, so headings come out
 * bit for bit the same in every engine (`Math.atan2` is engine-defined; DESIGN.md section 8).
 */

const PI = 3.141592653589793;
const HALF_PI = 1.5707963267948966;
const TWO_PI = 6.283185307179586;

/**
 * atan(x) for |x| <= 1 by a degree-11 odd minimax polynomial (error below 1e-5 rad).
 * Allocates: no.
 */
function atanUnit(x: number): number {
  const x2 = x * x;
  return x * (0.99997726 + x2 * (-0.33262347 + x2 * (0.19354346 + x2 * (-0.11643287 + x2 * (0.05265332 + x2 * -0.0117212)))));
}

/**
 * atan2(y, x) in (-pi, pi], within 1e-5 rad of `Math.atan2`, from arithmetic only;
 * atan2(0, 0) is 0. Allocates: no.
 */
export function atan2Portable(y: number, x: number): number {
  const ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  if (ax === 0 && ay === 0) return 0;
  let a = ay <= ax ? atanUnit(ay / ax) : HALF_PI - atanUnit(ax / ay);
  if (x < 0) a = PI - a;
  return y < 0 ? -a : a;
}

/** Wraps an angle into [-pi, pi). Allocates: no. */
export function wrapAngle(a: number): number {
  let r = a;
  if (r >= PI || r < -PI) r -= TWO_PI * Math.floor((r + PI) / TWO_PI);
  return r;
}

/**
 * The heading (radians about +Y, 0 facing +Z, as RootState) of the direction (dx, dz).
 * Allocates: no.
 */
export function headingOf(dx: number, dz: number): number {
  return atan2Portable(dx, dz);
}

/**
 * The heading of the direction (v[vo], v[vo + 2]) (as {@link headingOf}) written into
 * out[oo]; returns nothing and takes its numbers from arrays, so that in per-frame code no
 * double is boxed across a call V8 declines to inline. 0 for a zero vector. Allocates: no.
 */
export function headingInto(v: Float64Array, vo: number, out: Float64Array, oo: number): void {
  // atan2(dx, dz), with the polynomial of atanUnit written out (no call).
  const y = v[vo], x = v[vo + 2];
  const ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  if (ax === 0 && ay === 0) { out[oo] = 0; return; }
  const t = ay <= ax ? ay / ax : ax / ay;
  const t2 = t * t;
  const p = t * (0.99997726 + t2 * (-0.33262347 + t2 * (0.19354346 + t2 * (-0.11643287 + t2 * (0.05265332 + t2 * -0.0117212)))));
  let a = ay <= ax ? p : HALF_PI - p;
  if (x < 0) a = PI - a;
  out[oo] = y < 0 ? -a : a;
}
