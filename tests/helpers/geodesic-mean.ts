/**
 * The weighted geodesic (Karcher) mean of unit quaternions as rotations, in float64, iterated
 * to convergence: the ground truth the blend's accuracy tests compare against. Written
 * independently of src/core/pose/karcher.ts (its own log, exp and start point) so that a bug
 * there cannot hide in both.
 */

/** Options for {@link geodesicMean}. */
export interface GeodesicMeanOptions {
  /** Stop when the update's rotation angle (radians) falls below this. Default 1e-12. */
  tolerance?: number;
  /** Throw when not converged after this many iterations. Default 10000. */
  maxIterations?: number;
}

/**
 * The rotation m minimizing sum_i w_i angle(m, q_i)^2, where `quats` holds n quaternions
 * (4 numbers each, x y z w; sign does not matter) and `weights` n positive weights.
 * Fixed-point iteration m <- m exp(sum_i w_i log(m^-1 q_i) / sum_i w_i) from the input with
 * the largest weight. Returns a new Float64Array(4) with w >= 0.
 */
export function geodesicMean(
  quats: ArrayLike<number>, weights: ArrayLike<number>, options: GeodesicMeanOptions = {},
): Float64Array {
  const tolerance = options.tolerance ?? 1e-12;
  const maxIterations = options.maxIterations ?? 10000;
  const n = weights.length;
  let start = 0;
  let wsum = 0;
  for (let i = 0; i < n; i++) {
    wsum += weights[i];
    if (weights[i] > weights[start]) start = i;
  }
  const m = Float64Array.of(quats[4 * start], quats[4 * start + 1], quats[4 * start + 2], quats[4 * start + 3]);
  normalize4(m);
  for (let iter = 0; iter < maxIterations; iter++) {
    let vx = 0, vy = 0, vz = 0;
    for (let i = 0; i < n; i++) {
      const o = 4 * i;
      // e = conj(m) * q_i, the rotation from m to q_i in m's frame
      const bx = quats[o], by = quats[o + 1], bz = quats[o + 2], bw = quats[o + 3];
      const len = Math.sqrt(bx * bx + by * by + bz * bz + bw * bw);
      let ex = (m[3] * bx - m[0] * bw - m[1] * bz + m[2] * by) / len;
      let ey = (m[3] * by - m[1] * bw - m[2] * bx + m[0] * bz) / len;
      let ez = (m[3] * bz - m[2] * bw - m[0] * by + m[1] * bx) / len;
      let ew = (m[3] * bw + m[0] * bx + m[1] * by + m[2] * bz) / len;
      if (ew < 0) { ex = -ex; ey = -ey; ez = -ez; ew = -ew; }
      // log: rotation vector = axis * angle, angle = 2 atan2(|e.xyz|, e.w)
      const s = Math.sqrt(ex * ex + ey * ey + ez * ez);
      const k = s > 0 ? (2 * Math.atan2(s, ew)) / s : 2;
      const w = weights[i] / wsum;
      vx += w * ex * k; vy += w * ey * k; vz += w * ez * k;
    }
    const angle = Math.sqrt(vx * vx + vy * vy + vz * vz);
    // m <- m * exp(v)
    const h = angle > 0 ? Math.sin(angle / 2) / angle : 0.5;
    const dx = vx * h, dy = vy * h, dz = vz * h, dw = Math.cos(angle / 2);
    const mx = m[0], my = m[1], mz = m[2], mw = m[3];
    m[0] = mw * dx + mx * dw + my * dz - mz * dy;
    m[1] = mw * dy + my * dw + mz * dx - mx * dz;
    m[2] = mw * dz + mz * dw + mx * dy - my * dx;
    m[3] = mw * dw - mx * dx - my * dy - mz * dz;
    normalize4(m);
    if (angle < tolerance) {
      if (m[3] < 0) { m[0] = -m[0]; m[1] = -m[1]; m[2] = -m[2]; m[3] = -m[3]; }
      return m;
    }
  }
  throw new Error(`[tests] geodesicMean did not converge in ${maxIterations} iterations`);
}

function normalize4(q: Float64Array): void {
  const inv = 1 / Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  q[0] *= inv; q[1] *= inv; q[2] *= inv; q[3] *= inv;
}
