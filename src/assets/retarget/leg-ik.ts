/**
 * Foot placement for retargeting: two-bone IK on the target's legs. Copying bone rotations
 * puts the target's feet where the source's are only when the two legs have the same shape:
 * other thigh : shin proportions, a rest with bent knees (RobotExpressive) aligned onto a
 * straight one, or another pelvis width leave a planted foot floating, sunk or sliding by
 * centimetres. So, per frame, each target ankle is put where the source's ankle is relative
 * to its rest, scaled by the leg ratio:
 *
 *   D_f = A0_t,f + r * (A_s,f - A0_s,f)          (A0: rest ankle positions, model space)
 *
 * A planted source foot gives a planted target foot, and strides scale by r. The knee stays
 * in the plane the copied rotations put it in (the source's knee direction); the foot keeps
 * its copied world rotation. Where the legs cannot reach (the target's rest legs straight,
 * the source's rest knees bent, and the source rising onto them), the hips are lowered just
 * enough for the supporting foot: the lower one counts fully, the other by a soft minimum.
 * Bake-time code: `planLegs` allocates; `legsShift` and `solveLegs` do not.
 */
import { qConjugate, qMultiply, qRotateVec3 } from '../../core/math/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { restWorld64 } from './clip-frames.ts';
import { shortestArcAt } from './rest-alignment.ts';

/** Width of the soft minimum over the feet, metres of desired ankle rise. */
const SUPPORT_WIDTH_M = 0.02;
/** A target ankle closer than this to its goal is left where the copied rotations put it. */
const SOLVED_M = 1e-4;

/** The legs both skeletons have, with their rest geometry and per-frame scratch. */
export interface LegPlan {
  readonly nLegs: number;
  /** Per leg: target upper leg, lower leg, foot, their parents, and the source foot. */
  readonly joints: Int32Array;
  /** Per leg: source and target rest ankle positions (6 floats). */
  readonly restAnkles: Float64Array;
  /** Per leg: target thigh and shin lengths (hip joint to knee, knee to ankle). */
  readonly lengths: Float64Array;
  readonly scale: number;
  readonly hips: number;
  /** Per leg: the goal of this frame (3 floats). */
  readonly goal: Float64Array;
  /** Per leg: the solved local rotations of upper leg, lower leg, foot (12 floats). */
  readonly locals: Float64Array;
  /** Per leg: 1 where this frame's solve changed it. */
  readonly solved: Uint8Array;
  readonly scratch: Float64Array;
}

const J = 7;

function isBelow(parents: Int16Array, j: number, ancestor: number): boolean {
  for (let p = parents[j]; p >= 0; p = parents[p]) if (p === ancestor) return true;
  return false;
}

/**
 * The plan for the legs whose upper leg, lower leg and foot the target has (in that chain,
 * below the hips) and the result animates (`channelOf` >= 0), and whose foot the source
 * has. Null when there is none. Allocates.
 */
export function planLegs(source: SkeletonDef, target: SkeletonDef, scale: number, channelOf: Int32Array): LegPlan | null {
  const sRest = restWorld64(source).worldT, tRest = restWorld64(target).worldT;
  const hips = target.humanoid.hips as number;
  const joints = new Int32Array(2 * J), restAnkles = new Float64Array(12), lengths = new Float64Array(4);
  let n = 0;
  for (const side of ['left', 'right'] as const) {
    const u = target.humanoid[`${side}UpperLeg`], l = target.humanoid[`${side}LowerLeg`], f = target.humanoid[`${side}Foot`];
    const sf = source.humanoid[`${side}Foot`];
    if (u === undefined || l === undefined || f === undefined || sf === undefined) continue;
    if (channelOf[u] < 0 || channelOf[l] < 0 || channelOf[f] < 0) continue;
    if (!isBelow(target.parents, u, hips) || !isBelow(target.parents, l, u) || !isBelow(target.parents, f, l)) continue;
    joints.set([u, l, f, target.parents[u], target.parents[l], target.parents[f], sf], J * n);
    for (let e = 0; e < 3; e++) { restAnkles[6 * n + e] = sRest[3 * sf + e]; restAnkles[6 * n + 3 + e] = tRest[3 * f + e]; }
    lengths[2 * n] = dist(tRest, u, l);
    lengths[2 * n + 1] = dist(tRest, l, f);
    n++;
  }
  if (n === 0) return null;
  return {
    nLegs: n, joints, restAnkles, lengths, scale, hips,
    goal: new Float64Array(6), locals: new Float64Array(24), solved: new Uint8Array(2), scratch: new Float64Array(40),
  };
}

function dist(w: Float64Array, a: number, b: number): number {
  return Math.hypot(w[3 * b] - w[3 * a], w[3 * b + 1] - w[3 * a + 1], w[3 * b + 2] - w[3 * a + 2]);
}

/**
 * Computes this frame's ankle goals from the source's model-space positions and returns
 * the vertical hips shift (metres, <= 0) that lets the supporting leg reach its goal, given
 * the target's model-space positions `tP` before the shift. Allocates: no.
 */
export function legsShift(plan: LegPlan, sourceT: Float64Array, tP: Float64Array): number {
  const g = plan.goal, ra = plan.restAnkles, r = plan.scale;
  let lowest = Infinity;
  for (let i = 0; i < plan.nLegs; i++) {
    const sf = 3 * plan.joints[J * i + 6];
    for (let e = 0; e < 3; e++) g[3 * i + e] = ra[6 * i + 3 + e] + r * (sourceT[sf + e] - ra[6 * i + e]);
    const rise = g[3 * i + 1] - ra[6 * i + 4];
    if (rise < lowest) lowest = rise;
  }
  let drop = 0;
  for (let i = 0; i < plan.nLegs; i++) {
    const hj = 3 * plan.joints[J * i];
    const vx = g[3 * i] - tP[hj], vy = g[3 * i + 1] - tP[hj + 1], vz = g[3 * i + 2] - tP[hj + 2];
    const reach = plan.lengths[2 * i] + plan.lengths[2 * i + 1];
    if (vx * vx + vy * vy + vz * vz <= reach * reach) continue;
    const h2 = vx * vx + vz * vz;
    const need = h2 < reach * reach ? -Math.sqrt(reach * reach - h2) - vy : -vy;
    const w = Math.exp(-(g[3 * i + 1] - ra[6 * i + 4] - lowest) / SUPPORT_WIDTH_M);
    if (w * need > drop) drop = w * need;
  }
  return -drop;
}

/**
 * Solves each leg for the goals of the last {@link legsShift}: the target's positions `tP`
 * and world rotations `tW` are those of the copied rotations, before the hips `shift`.
 * Writes the new local rotations of upper leg, lower leg and foot into `plan.locals` and
 * flags the legs it changed in `plan.solved`. A straight leg bends its knee toward the hips'
 * +Z (forward). Allocates: no.
 */
export function solveLegs(plan: LegPlan, tP: Float64Array, tW: Float64Array, shift: number): void {
  const s = plan.scratch;
  // scratch layout: hj 0, knee 3, ankle 6, goal 9, dir 12, pole 15, knee' 18, v 21, w 24,
  // q2 28 (thigh turn), qs 32 (shin turn), q 36
  for (let i = 0; i < plan.nLegs; i++) {
    plan.solved[i] = 0;
    const b = J * i, u = plan.joints[b], l = plan.joints[b + 1], f = plan.joints[b + 2];
    for (let e = 0; e < 3; e++) {
      s[e] = tP[3 * u + e]; s[3 + e] = tP[3 * l + e]; s[6 + e] = tP[3 * f + e]; s[9 + e] = plan.goal[3 * i + e];
    }
    s[1] += shift; s[4] += shift; s[7] += shift;
    if (Math.hypot(s[6] - s[9], s[7] - s[10], s[8] - s[11]) < SOLVED_M) continue;
    const a = plan.lengths[2 * i], c0 = plan.lengths[2 * i + 1];
    let dx = s[9] - s[0], dy = s[10] - s[1], dz = s[11] - s[2];
    const d = Math.hypot(dx, dy, dz);
    if (!(d > 1e-6)) continue;
    dx /= d; dy /= d; dz /= d;
    const c = Math.min(Math.max(d, Math.abs(a - c0) + 1e-9), a + c0);
    // the pole: the knee's offset from the hip-ankle line, perpendicular to the goal direction
    let px = s[3] - s[0], py = s[4] - s[1], pz = s[5] - s[2];
    let ex = s[6] - s[0], ey = s[7] - s[1], ez = s[8] - s[2];
    const el = Math.hypot(ex, ey, ez) || 1;
    ex /= el; ey /= el; ez /= el;
    let k = px * ex + py * ey + pz * ez;
    px -= k * ex; py -= k * ey; pz -= k * ez;
    if (Math.hypot(px, py, pz) < 1e-4 * a) {
      // a straight leg: bend the knee forward (the hips' +Z)
      s[21] = 0; s[22] = 0; s[23] = 1;
      qRotateVec3(s, 24, tW, 4 * plan.hips, s, 21);
      px = s[24]; py = s[25]; pz = s[26];
    }
    k = px * dx + py * dy + pz * dz;
    px -= k * dx; py -= k * dy; pz -= k * dz;
    const pl = Math.hypot(px, py, pz);
    if (!(pl > 1e-9)) continue;
    px /= pl; py /= pl; pz /= pl;
    const cosA = Math.min(1, Math.max(-1, (a * a + c * c - c0 * c0) / (2 * a * c))), sinA = Math.sqrt(1 - cosA * cosA);
    s[18] = s[0] + a * (cosA * dx + sinA * px); s[19] = s[1] + a * (cosA * dy + sinA * py); s[20] = s[2] + a * (cosA * dz + sinA * pz);
    // q2 turns the thigh onto the new knee; qs turns the (turned) shin onto the goal
    unit(s, 21, s, 3, s, 0); unit(s, 24, s, 18, s, 0);
    shortestArcAt(s, 28, s, 21, s, 24);
    s[12] = s[6] - s[3]; s[13] = s[7] - s[4]; s[14] = s[8] - s[5];
    qRotateVec3(s, 21, s, 28, s, 12);
    normalizeAt(s, 21);
    s[24] = s[0] + c * dx - s[18]; s[25] = s[1] + c * dy - s[19]; s[26] = s[2] + c * dz - s[20];
    normalizeAt(s, 24);
    shortestArcAt(s, 32, s, 21, s, 24);
    writeLocals(plan, i, tW, s);
    plan.solved[i] = 1;
  }
}

/** Upper: conj(W_pu) q2 W_u; lower: conj(q2 W_pl) qs q2 W_l; foot: conj(qs q2 W_pf) W_f. */
function writeLocals(plan: LegPlan, i: number, tW: Float64Array, s: Float64Array): void {
  const b = J * i, u = plan.joints[b], l = plan.joints[b + 1], f = plan.joints[b + 2];
  const pu = plan.joints[b + 3], pl = plan.joints[b + 4], pf = plan.joints[b + 5];
  const out = plan.locals, o = 12 * i;
  // upper
  qMultiply(out, o, s, 28, tW, 4 * u);
  qConjugate(s, 36, tW, 4 * pu);
  qMultiply(out, o, s, 36, out, o);
  // lower: W_l' = qs q2 W_l, parent' = q2 W_pl
  qMultiply(s, 36, s, 28, tW, 4 * pl);
  qConjugate(s, 36, s, 36);
  qMultiply(out, o + 4, s, 28, tW, 4 * l);
  qMultiply(out, o + 4, s, 32, out, o + 4);
  qMultiply(out, o + 4, s, 36, out, o + 4);
  // foot: parent' = qs q2 W_pf
  qMultiply(s, 36, s, 28, tW, 4 * pf);
  qMultiply(s, 36, s, 32, s, 36);
  qConjugate(s, 36, s, 36);
  qMultiply(out, o + 8, s, 36, tW, 4 * f);
}

function unit(out: Float64Array, o: number, a: Float64Array, ao: number, b: Float64Array, bo: number): void {
  out[o] = a[ao] - b[bo]; out[o + 1] = a[ao + 1] - b[bo + 1]; out[o + 2] = a[ao + 2] - b[bo + 2];
  normalizeAt(out, o);
}

function normalizeAt(v: Float64Array, o: number): void {
  const len = Math.hypot(v[o], v[o + 1], v[o + 2]) || 1;
  v[o] /= len; v[o + 1] /= len; v[o + 2] /= len;
}
