/**
 * Foot locking and leg IK onto the ground for the locomotion choreographer.
 *
 * Per foot, a world correction is added to where the blended clips put the foot: while the
 * foot is in a contact phase, the horizontal correction holds its ball (the toes joint, or
 * the foot joint without toes) where it stood at contact start, so neither the blend nor a
 * turn nor a root correction slides it; from toe-off the correction fades out over the
 * swing. The vertical correction puts the foot on the ground height field (plus the clip's
 * own foot height above y = 0): exact while planted, followed smoothly while swinging. The
 * hips are lowered to the lower foot's ground, and further when a planted foot would be out
 * of reach. The shared two-bone solver (src/core/ik) then bends each leg, the knee kept in
 * the plane it had in the clips, the foot keeping its orientation.
 */
import type { GroundQuery } from '../../core/coordinator/index.ts';
import { solveTwoBone, TWO_BONE, TWO_BONE_ROT, twoBoneLocalRotations } from '../../core/ik/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import { ancestorClosure, computeWorldTransformsOf, type SkeletonDef } from '../../core/skeleton/index.ts';
import type { LocomotionState } from './params.ts';

/**
 * Layout of {@link Legs.input}, written by the caller each frame: root position (3), sine
 * and cosine of the heading, dt, then the params lockReleaseS, maxLockDistance, groundTimeS
 * and flags footLock, groundIk (1 or 0), then softReach, maxGroundOffset; FOLLOW is scratch (this frame's
 * ground-following share).
 */
export const LEGS_IN = { ROOT: 0, SIN: 3, COS: 4, DT: 5, RELEASE: 6, MAX_LOCK: 7, GROUND_T: 8, LOCK: 9, GROUND: 10, SOFT: 11, MAX_GROUND: 12, FOLLOW: 13, SIZE: 14 } as const;

/** The most (m) the hips drop for a planted foot out of reach. */
const MAX_EXTRA_DROP = 0.3;

/**
 * The hips drop to keep a planted foot within this share of the soft zone (the rest of the
 * zone the foot may fall a few millimetres short): dropping for the whole zone made the hips
 * bob at every contact start of the clips that land on a nearly straight leg.
 */
const PLANTED_SOFT_SHARE = 0.5;
/** How far (m) the smoothed hips drop may lag what the planted feet need before it catches up at once. */
const SUDDEN = 0.02;

/** The legs' joints on a skeleton, or null when it lacks any of them. Bind-time. */
export interface LegJoints {
  /** Per leg (left, right): upper leg, lower leg, foot, ball (toes or foot). */
  readonly joints: Int16Array;
  readonly hips: number;
}

/** Finds the leg joints by canonical bone name. Bind-time. */
export function findLegJoints(skeleton: SkeletonDef): LegJoints | null {
  const h = skeleton.humanoid;
  const hips = h.hips, lu = h.leftUpperLeg, ll = h.leftLowerLeg, lf = h.leftFoot, ru = h.rightUpperLeg, rl = h.rightLowerLeg, rf = h.rightFoot;
  if (hips === undefined || lu === undefined || ll === undefined || lf === undefined || ru === undefined || rl === undefined || rf === undefined) return null;
  if (skeleton.parents[ll] !== lu || skeleton.parents[lf] !== ll || skeleton.parents[rl] !== ru || skeleton.parents[rf] !== rl) return null;
  return { joints: Int16Array.from([lu, ll, lf, h.leftToes ?? lf, ru, rl, rf, h.rightToes ?? rf]), hips };
}

/** Foot locking and ground IK over one skeleton's legs; holds its scratch. */
export class Legs {
  /** Per-frame input (layout {@link LEGS_IN}). */
  readonly input = new Float64Array(LEGS_IN.SIZE);
  /** Per foot: 1 when the blended clips say the foot is planted this frame (caller writes). */
  readonly planted = new Uint8Array(2);
  /** Model-space translations and rotations of the blended pose. */
  private readonly wt: Float64Array;
  private readonly wr: Float64Array;
  /** Ground query io (6 floats), ankle targets (2 x 3), solver io and rotation blocks. */
  private readonly gio = new Float64Array(6);
  private readonly target = new Float64Array(6);
  private readonly io = new Float64Array(TWO_BONE.SIZE);
  private readonly rot = new Float64Array(TWO_BONE_ROT.SIZE);

  /** The leg joints, the hips and their ancestors: the only joints whose transforms it reads. */
  private readonly chain: Int16Array;

  constructor(private readonly skeleton: SkeletonDef, private readonly legs: LegJoints) {
    const n = skeleton.parents.length;
    this.chain = ancestorClosure(skeleton, [...legs.joints, legs.hips]);
    this.wt = new Float64Array(3 * n);
    this.wr = new Float64Array(4 * n);
  }

  /**
   * Updates the locks, ground corrections and hips drop in `state` and bends the legs of
   * `pose` (model-space clip pose in, corrected pose out). Allocates: no.
   */
  apply(pose: Pose, state: LocomotionState, ground: GroundQuery): void {
    const inp = this.input, wt = this.wt, joints = this.legs.joints;
    computeWorldTransformsOf(this.skeleton, this.chain, pose.t, pose.r, wt, this.wr);
    const rx = inp[0], ry = inp[1], rz = inp[2], sin = inp[3], cos = inp[4], dt = inp[5];
    // the release: a critically damped spring from the correction at toe-off back to zero
    const om = 1 / inp[6], ex = Math.exp(-om * dt), follow = 1 - Math.exp(-dt / inp[8]);
    const vel = state.offsetVelocity;
    const maxLock = inp[7], lockOn = inp[9] === 1, groundOn = inp[10] === 1, maxGround = inp[LEGS_IN.MAX_GROUND];
    const off = state.offset, lock = state.lock, gio = this.gio;
    for (let f = 0; f < 2; f++) {
      const b3 = 3 * joints[4 * f + 3], f3 = 3 * f;
      const mx = wt[b3], my = wt[b3 + 1], mz = wt[b3 + 2];
      const px = rx + cos * mx + sin * mz, pz = rz - sin * mx + cos * mz;
      const planted = this.planted[f] === 1;
      if (planted && lockOn) {
        if (state.contact[f] === 0) {
          lock[f3] = px + off[f3]; lock[f3 + 1] = ry + my + off[f3 + 1]; lock[f3 + 2] = pz + off[f3 + 2];
        }
        let ox = lock[f3] - px, oz = lock[f3 + 2] - pz;
        const o2 = ox * ox + oz * oz;
        if (o2 > maxLock * maxLock) {
          // the root ran away from the foot: the lock gives way (slides) rather than snap
          const k = maxLock / Math.sqrt(o2);
          ox *= k; oz *= k;
          lock[f3] = px + ox; lock[f3 + 2] = pz + oz;
        }
        off[f3] = ox; off[f3 + 2] = oz;
        vel[f3] = 0; vel[f3 + 2] = 0;
      } else {
        for (let a = 0; a < 3; a += 2) {
          const x0 = off[f3 + a], v0 = vel[f3 + a], c = v0 + om * x0;
          off[f3 + a] = (x0 + c * dt) * ex;
          vel[f3 + a] = (v0 - om * c * dt) * ex;
        }
      }
      state.contact[f] = planted ? 1 : 0;
      if (groundOn) {
        gio[0] = px + off[f3]; gio[2] = pz + off[f3 + 2];
        ground.sample(gio, 0);
        // a height far from the root's is not this ground (a flat default under a raised
        // navmesh, a roof): ignored, the clip's own height stands
        let dy = gio[1] - ry;
        if (!(Math.abs(dy) <= maxGround)) dy = 0;
        off[f3 + 1] = planted ? dy : off[f3 + 1] + (dy - off[f3 + 1]) * follow;
      } else {
        off[f3 + 1] = 0;
      }
    }
    // ankle targets in model space: the clip's ankle plus the correction turned by -heading
    const tg = this.target;
    for (let f = 0; f < 2; f++) {
      const a3 = 3 * joints[4 * f + 2], f3 = 3 * f, ox = off[f3], oz = off[f3 + 2];
      tg[f3] = wt[a3] + cos * ox - sin * oz;
      tg[f3 + 1] = wt[a3 + 1] + off[f3 + 1];
      tg[f3 + 2] = wt[a3 + 2] + sin * ox + cos * oz;
    }
    this.input[LEGS_IN.FOLLOW] = follow;
    this.lowerHips(pose, state);
    for (let f = 0; f < 2; f++) this.solveLeg(pose, f);
  }

  /** Lowers the hips toward the lower foot's ground and as far as planted feet need. */
  private lowerHips(pose: Pose, state: LocomotionState): void {
    const follow = this.input[LEGS_IN.FOLLOW];
    const wt = this.wt, joints = this.legs.joints, off = state.offset, tg = this.target;
    let want = off[1] < off[4] ? off[1] : off[4];
    if (want > 0) want = 0;
    // and as far as the planted feet need to stay within reach (see PLANTED_SOFT_SHARE)
    const soft = this.input[LEGS_IN.SOFT];
    let extra = 0;
    for (let f = 0; f < 2; f++) {
      if (this.planted[f] !== 1) continue;
      const u3 = 3 * joints[4 * f], l3 = 3 * joints[4 * f + 1], a3 = 3 * joints[4 * f + 2], f3 = 3 * f;
      const x1 = wt[l3] - wt[u3], y1 = wt[l3 + 1] - wt[u3 + 1], z1 = wt[l3 + 2] - wt[u3 + 2];
      const x2 = wt[a3] - wt[l3], y2 = wt[a3 + 1] - wt[l3 + 1], z2 = wt[a3 + 2] - wt[l3 + 2];
      const len = Math.sqrt(x1 * x1 + y1 * y1 + z1 * z1) + Math.sqrt(x2 * x2 + y2 * y2 + z2 * z2);
      const reach = len * (1 - soft * PLANTED_SOFT_SHARE);
      const dx = tg[f3] - wt[u3], dz = tg[f3 + 2] - wt[u3 + 2];
      const v = wt[u3 + 1] + state.hipsDrop - tg[f3 + 1];
      const h2 = dx * dx + dz * dz;
      const need = h2 < reach * reach ? v - Math.sqrt(reach * reach - h2) : v;
      if (need > extra) extra = need;
    }
    if (extra > MAX_EXTRA_DROP) extra = MAX_EXTRA_DROP;
    if (!(extra >= 0)) extra = 0;
    state.hipsDrop += (want - extra - state.hipsDrop) * follow;
    // a sudden need (the root stepped up an edge while a foot stands below it) is met at once
    if (state.hipsDrop > want - extra + SUDDEN) state.hipsDrop = want - extra + SUDDEN;
    if (!(state.hipsDrop === state.hipsDrop)) state.hipsDrop = 0;
    const drop = state.hipsDrop;
    if (drop === 0) return;
    const hips = this.legs.hips, p = this.skeleton.parents[hips], h3 = 3 * hips;
    if (p < 0) {
      pose.t[h3 + 1] += drop;
    } else {
      // (0, drop, 0) in the parent's frame: conj(Wp) applied to it
      const wr = this.wr, p4 = 4 * p;
      const qx = -wr[p4], qy = -wr[p4 + 1], qz = -wr[p4 + 2], qw = wr[p4 + 3];
      const tx = -2 * qz * drop, tz = 2 * qx * drop; // t = 2 q.xyz x (0, drop, 0)
      pose.t[h3] += qw * tx + qy * tz;
      pose.t[h3 + 1] += drop + qz * tx - qx * tz;
      pose.t[h3 + 2] += qw * tz - qy * tx;
    }
    for (let k = 0; k < 8; k++) {
      if ((k & 3) === 3) continue;
      wt[3 * joints[k] + 1] += drop;
    }
  }

  /** Bends leg f onto its target with the two-bone solver. */
  private solveLeg(pose: Pose, f: number): void {
    const wt = this.wt, wr = this.wr, io = this.io, rot = this.rot, tg = this.target, joints = this.legs.joints;
    const u = joints[4 * f], l = joints[4 * f + 1], a = joints[4 * f + 2], ball = joints[4 * f + 3];
    const u3 = 3 * u, l3 = 3 * l, a3 = 3 * a, f3 = 3 * f;
    for (let k = 0; k < 3; k++) {
      io[TWO_BONE.A + k] = wt[u3 + k];
      io[TWO_BONE.B + k] = wt[l3 + k];
      io[TWO_BONE.C + k] = wt[a3 + k];
      io[TWO_BONE.T + k] = tg[f3 + k];
    }
    // fallback pole: the way the foot points (the knee goes forward over it)
    if (ball !== a) {
      io[TWO_BONE.POLE] = wt[3 * ball] - wt[a3]; io[TWO_BONE.POLE + 1] = 0; io[TWO_BONE.POLE + 2] = wt[3 * ball + 2] - wt[a3 + 2];
    } else {
      io[TWO_BONE.POLE] = 0; io[TWO_BONE.POLE + 1] = 0; io[TWO_BONE.POLE + 2] = 1;
    }
    softenReach(io, this.input);
    solveTwoBone(io, 0);
    const p4 = 4 * this.skeleton.parents[u];
    for (let k = 0; k < 4; k++) {
      rot[TWO_BONE_ROT.PARENT + k] = wr[p4 + k];
      rot[TWO_BONE_ROT.WA + k] = wr[4 * u + k];
      rot[TWO_BONE_ROT.WB + k] = wr[4 * l + k];
      rot[TWO_BONE_ROT.WC + k] = wr[4 * a + k];
    }
    twoBoneLocalRotations(io, 0, rot, 0);
    let ok = true;
    for (let k = TWO_BONE_ROT.LA; k < TWO_BONE_ROT.SIZE; k++) if (!(Math.abs(rot[k]) <= 1.000001)) ok = false;
    if (!ok) return;
    const r = pose.r;
    for (let k = 0; k < 4; k++) {
      r[4 * u + k] = rot[TWO_BONE_ROT.LA + k];
      r[4 * l + k] = rot[TWO_BONE_ROT.LB + k];
      r[4 * a + k] = rot[TWO_BONE_ROT.LC + k];
    }
  }
}

/**
 * Soft reach: a target in the last `soft` share of the leg's length is pulled in along an
 * exponential, so the knee straightens smoothly instead of snapping as the target nears
 * full extension (Harris's soft IK). Moves io's target. Allocates: no.
 */
function softenReach(io: Float64Array, input: Float64Array): void {
  const soft = input[LEGS_IN.SOFT];
  const ax = io[TWO_BONE.A], ay = io[TWO_BONE.A + 1], az = io[TWO_BONE.A + 2];
  const bx = io[TWO_BONE.B], by = io[TWO_BONE.B + 1], bz = io[TWO_BONE.B + 2];
  const cx = io[TWO_BONE.C] - bx, cy = io[TWO_BONE.C + 1] - by, cz = io[TWO_BONE.C + 2] - bz;
  const len = Math.sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay) + (bz - az) * (bz - az)) + Math.sqrt(cx * cx + cy * cy + cz * cz);
  const zone = soft * len, start = len - zone, T = TWO_BONE.T;
  const tx = io[T] - ax, ty = io[T + 1] - ay, tz = io[T + 2] - az;
  const d = Math.sqrt(tx * tx + ty * ty + tz * tz);
  if (!(d > start) || !(zone > 0)) return;
  const k = (start + zone * (1 - Math.exp(-(d - start) / zone))) / d;
  io[T] = ax + tx * k; io[T + 1] = ay + ty * k; io[T + 2] = az + tz * k;
}
