/**
 * Analytic two-bone IK (a leg: hip, knee, ankle; an arm: shoulder, elbow, wrist) as pure
 * math on flat arrays. The solver reads the chain's three joint positions and a target and
 * writes two world-space delta rotations: one for the root joint, one for the middle joint.
 * The chain bends toward the input pose's own bend (the knee keeps pointing where it
 * pointed, measured off the input's root-to-end line), with a fallback pole for a straight input. A second function
 * turns those deltas into new local rotations for the three joints, keeping the end joint's
 * world rotation. Allocates: no (both).
 */
import { qIdentity, qMultiply, qNormalize } from '../math/index.ts';

/** Offsets into the solver's io array (relative to the offset passed in). */
export const TWO_BONE = {
  /** In: root joint (hip) position, 3 floats. */
  A: 0,
  /** In: middle joint (knee) position, 3 floats. */
  B: 3,
  /** In: end joint (ankle) position, 3 floats. */
  C: 6,
  /** In: target for the end joint, 3 floats. */
  T: 9,
  /** In: fallback pole direction (where the middle joint goes when the input is straight), 3 floats. */
  POLE: 12,
  /** Out: world delta rotation of the root joint (x y z w). */
  QA: 15,
  /** Out: world delta rotation of the middle joint, applied after QA (x y z w). */
  QB: 19,
  /** Out: distance from root joint to target over the chain's length (> 1: out of reach). */
  REACH: 23,
  /** Floats the io block takes. */
  SIZE: 24,
} as const;

/** Offsets into the rotation block of {@link twoBoneLocalRotations}. */
export const TWO_BONE_ROT = {
  /** In: world rotation of the root joint's parent (identity for a skeleton root). */
  PARENT: 0,
  /** In: world rotations of the root, middle and end joints before the solve. */
  WA: 4,
  WB: 8,
  WC: 12,
  /** Out: new local rotations of the root, middle and end joints. */
  LA: 16,
  LB: 20,
  LC: 24,
  SIZE: 28,
} as const;

/** The share of the upper segment's length under which the input bend counts as straight. */
const STRAIGHT = 0.01;

/**
 * Solves the chain in `io` at `o` (layout {@link TWO_BONE}). Lengths come from the input
 * positions. A reachable target is reached exactly; one out of reach (or closer than the
 * chain can fold) gets the chain straight (or folded) along the line to it. The bend plane
 * holds the line to the target and the input's middle joint; when the input is straight
 * the fallback pole fills in, blended in smoothly as the bend vanishes.
 */
export function solveTwoBone(io: Float64Array, o: number): void {
  const ax = io[o], ay = io[o + 1], az = io[o + 2];
  const bx = io[o + 3] - ax, by = io[o + 4] - ay, bz = io[o + 5] - az; // A->B
  const cx = io[o + 6] - io[o + 3], cy = io[o + 7] - io[o + 4], cz = io[o + 8] - io[o + 5]; // B->C
  let tx = io[o + 9] - ax, ty = io[o + 10] - ay, tz = io[o + 11] - az; // A->T
  const la = Math.sqrt(bx * bx + by * by + bz * bz), lb = Math.sqrt(cx * cx + cy * cy + cz * cz);
  let d = Math.sqrt(tx * tx + ty * ty + tz * tz);
  io[o + 23] = la + lb > 0 ? d / (la + lb) : 0;
  if (!(la > 0) || !(lb > 0)) {
    qIdentity(io, o + 15); qIdentity(io, o + 19);
    return;
  }
  if (d > 1e-12) {
    tx /= d; ty /= d; tz /= d;
  } else {
    // target on the root joint: aim along the input chain
    const ex = bx + cx, ey = by + cy, ez = bz + cz;
    const el = Math.sqrt(ex * ex + ey * ey + ez * ez);
    if (el > 1e-12) { tx = ex / el; ty = ey / el; tz = ez / el; } else { tx = bx / la; ty = by / la; tz = bz / la; }
  }
  const dMin = Math.abs(la - lb), dMax = la + lb;
  if (d > dMax) d = dMax;
  if (d < dMin) d = dMin;
  // pole: the input's bend (A->B off the input's own A->C line), plus a little of the
  // fallback, then made perpendicular to the line to the target
  let px = bx, py = by, pz = bz;
  const ix = bx + cx, iy = by + cy, iz = bz + cz;
  const il2 = ix * ix + iy * iy + iz * iz;
  let k = il2 > 1e-24 ? (px * ix + py * iy + pz * iz) / il2 : 0;
  px -= k * ix; py -= k * iy; pz -= k * iz;
  k = px * tx + py * ty + pz * tz;
  px -= k * tx; py -= k * ty; pz -= k * tz;
  let fx = io[o + 12], fy = io[o + 13], fz = io[o + 14];
  k = fx * tx + fy * ty + fz * tz;
  fx -= k * tx; fy -= k * ty; fz -= k * tz;
  const fl = Math.sqrt(fx * fx + fy * fy + fz * fz);
  if (fl > 1e-12) {
    const s = (STRAIGHT * la) / fl;
    px += fx * s; py += fy * s; pz += fz * s;
  }
  let pl = Math.sqrt(px * px + py * py + pz * pz);
  if (!(pl > 1e-12)) {
    // no bend and no usable fallback: any direction perpendicular to the target line
    px = Math.abs(tx) < 0.9 ? 1 : 0; py = px === 1 ? 0 : 1; pz = 0;
    k = px * tx + py * ty + pz * tz;
    px -= k * tx; py -= k * ty; pz -= k * tz;
    pl = Math.sqrt(px * px + py * py + pz * pz);
  }
  px /= pl; py /= pl; pz /= pl;
  // the new middle joint: law of cosines in the plane (t, p)
  let cosA = (la * la + d * d - lb * lb) / (2 * la * d);
  cosA = cosA > 1 ? 1 : cosA < -1 ? -1 : cosA;
  const sinA = Math.sqrt(1 - cosA * cosA);
  const nbx = la * (cosA * tx + sinA * px), nby = la * (cosA * ty + sinA * py), nbz = la * (cosA * tz + sinA * pz);
  const v = ARC;
  v[0] = bx; v[1] = by; v[2] = bz; v[3] = nbx; v[4] = nby; v[5] = nbz;
  arcBetween(io, o + 15, v);
  // where the middle-to-end segment points once the root turned, and where it must point
  const qx = io[o + 15], qy = io[o + 16], qz = io[o + 17], qw = io[o + 18];
  const ux = 2 * (qy * cz - qz * cy), uy = 2 * (qz * cx - qx * cz), uz = 2 * (qx * cy - qy * cx);
  const rcx = cx + qw * ux + qy * uz - qz * uy, rcy = cy + qw * uy + qz * ux - qx * uz, rcz = cz + qw * uz + qx * uy - qy * ux;
  v[0] = rcx; v[1] = rcy; v[2] = rcz; v[3] = d * tx - nbx; v[4] = d * ty - nby; v[5] = d * tz - nbz;
  arcBetween(io, o + 19, v);
}

/**
 * New local rotations for the chain's three joints after {@link solveTwoBone}: the root and
 * middle joints take the solve's deltas, the end joint keeps its world rotation. `io` at `o`
 * holds the solve (layout {@link TWO_BONE}); `rot` at `ro` the world rotations in and the
 * local rotations out (layout {@link TWO_BONE_ROT}).
 */
export function twoBoneLocalRotations(io: Float64Array, o: number, rot: Float64Array, ro: number): void {
  // WA' = QA * WA; WB' = QB * QA * WB; LA = conj(P) WA'; LB = conj(WA') WB'; LC = conj(WB') WC
  qMultiply(rot, ro + 16, io, o + 15, rot, ro + 4); // temp WA' in LA
  qMultiply(rot, ro + 20, io, o + 15, rot, ro + 8); // QA * WB in LB
  qMultiply(rot, ro + 20, io, o + 19, rot, ro + 20); // WB' in LB
  mulConjA(rot, ro + 24, rot, ro + 20, rot, ro + 12); // LC = conj(WB') WC
  mulConjA(rot, ro + 20, rot, ro + 16, rot, ro + 20); // LB = conj(WA') WB'
  mulConjA(rot, ro + 16, rot, ro + 0, rot, ro + 16); // LA = conj(P) WA'
  qNormalize(rot, ro + 16, rot, ro + 16); qNormalize(rot, ro + 20, rot, ro + 20); qNormalize(rot, ro + 24, rot, ro + 24);
}

/** Scratch for {@link arcBetween}'s two directions (no double crosses a call). */
const ARC = new Float64Array(6);

/** q = the shortest-arc rotation taking direction uv[0..2] to uv[3..5] (neither need be unit). */
function arcBetween(q: Float64Array, o: number, uv: Float64Array): void {
  const ux = uv[0], uy = uv[1], uz = uv[2], vx = uv[3], vy = uv[4], vz = uv[5];
  const lu = Math.sqrt(ux * ux + uy * uy + uz * uz), lv = Math.sqrt(vx * vx + vy * vy + vz * vz);
  if (!(lu > 1e-12) || !(lv > 1e-12)) { qIdentity(q, o); return; }
  const s = 1 / (lu * lv);
  const dot = (ux * vx + uy * vy + uz * vz) * s;
  let x = (uy * vz - uz * vy) * s, y = (uz * vx - ux * vz) * s, z = (ux * vy - uy * vx) * s;
  let w = 1 + dot;
  if (w < 1e-9) {
    // opposite directions: a half turn about any axis perpendicular to u
    x = Math.abs(ux) < 0.9 * lu ? 0 : -uy; y = Math.abs(ux) < 0.9 * lu ? -uz : ux; z = Math.abs(ux) < 0.9 * lu ? uy : 0;
    w = 0;
  }
  const inv = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  q[o] = x * inv; q[o + 1] = y * inv; q[o + 2] = z * inv; q[o + 3] = w * inv;
}

/** out = conj(a) * b (out may alias either). */
function mulConjA(out: Float64Array, o: number, a: Float64Array, ao: number, b: Float64Array, bo: number): void {
  const ax = -a[ao], ay = -a[ao + 1], az = -a[ao + 2], aw = a[ao + 3];
  const bx = b[bo], by = b[bo + 1], bz = b[bo + 2], bw = b[bo + 3];
  out[o] = ax * bw + aw * bx + ay * bz - az * by;
  out[o + 1] = ay * bw + aw * by + az * bx - ax * bz;
  out[o + 2] = az * bw + aw * bz + ax * by - ay * bx;
  out[o + 3] = aw * bw - ax * bx - ay * by - az * bz;
}

