/**
 * The accurate blend mode: Gauss-Newton steps of the weighted geodesic (Karcher) mean of
 * rotations, started from the normalized linear average already in `out`.
 * Each step: delta = sum_i w_i log(m^-1 q_i) / sum_i w_i, m <- m exp(delta).
 */
import type { BlendLayout, BlendScratch } from './blend.ts';
import type { Pose } from './pose.ts';

/** Refines `out.r` over the layout's union joints in place. Allocates: no. */
export function karcherRefine(
  out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, layout: BlendLayout, scratch: BlendScratch,
): void {
  const union = layout.union, or = out.r, tmp = scratch.tmp;
  for (let k = 0; k < union.length; k++) {
    const j4 = 4 * union[k];
    for (let step = 0; step < layout.accurateSteps; step++) {
      let vx = 0, vy = 0, vz = 0, wsum = 0;
      const mx = -or[j4], my = -or[j4 + 1], mz = -or[j4 + 2], mw = or[j4 + 3]; // m^-1
      for (let i = 0; i < layout.nInputs; i++) {
        const w = weights[i];
        if (layout.additive[i] === 1 || layout.masks[i][union[k]] !== 1 || !(w > 0) || w === Infinity) continue;
        const q = inputs[i].r;
        const bx = q[j4], by = q[j4 + 1], bz = q[j4 + 2], bw = q[j4 + 3];
        // e = m^-1 * q_i
        let ex = mx * bw + mw * bx + my * bz - mz * by;
        let ey = my * bw + mw * by + mz * bx - mx * bz;
        let ez = mz * bw + mw * bz + mx * by - my * bx;
        let ew = mw * bw - mx * bx - my * by - mz * bz;
        if (ew < 0) { ex = -ex; ey = -ey; ez = -ez; ew = -ew; }
        const s = Math.sqrt(ex * ex + ey * ey + ez * ez);
        const f = s > 1e-12 ? (2 * Math.atan2(s, ew)) / s : 2;
        vx += w * ex * f; vy += w * ey * f; vz += w * ez * f;
        wsum += w;
      }
      if (!(wsum > 0)) break;
      vx /= wsum; vy /= wsum; vz /= wsum;
      const angle = Math.sqrt(vx * vx + vy * vy + vz * vz);
      if (angle < 1e-9) break;
      const h = Math.sin(angle / 2) / angle;
      const dx = vx * h, dy = vy * h, dz = vz * h, dw = Math.cos(angle / 2);
      const ox = or[j4], oy = or[j4 + 1], oz = or[j4 + 2], ow = or[j4 + 3];
      tmp[0] = ox * dw + ow * dx + oy * dz - oz * dy;
      tmp[1] = oy * dw + ow * dy + oz * dx - ox * dz;
      tmp[2] = oz * dw + ow * dz + ox * dy - oy * dx;
      tmp[3] = ow * dw - ox * dx - oy * dy - oz * dz;
      const inv = 1 / Math.sqrt(tmp[0] * tmp[0] + tmp[1] * tmp[1] + tmp[2] * tmp[2] + tmp[3] * tmp[3]);
      or[j4] = tmp[0] * inv; or[j4 + 1] = tmp[1] * inv; or[j4 + 2] = tmp[2] * inv; or[j4 + 3] = tmp[3] * inv;
    }
  }
}
