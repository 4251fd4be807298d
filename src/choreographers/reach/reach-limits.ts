/**
 * The reach's arm: the chain (shoulder, upper arm, elbow; the hand is the end effector),
 * each joint's limits and comfortable rotation, and the quaternion steps the solver uses.
 *
 * Parameterization. Every rotating joint's rotation is kept as q, relative to its rest
 * rotation (local = rest * q). A ball joint (shoulder, upper arm) splits q = swing * twist
 * about its bone axis b (the direction to its child in its own frame): the swing angle (the
 * angle the bone turns away from its rest direction) is at most the cone's half-angle, the
 * twist angle about b lies in [-twist, twist]. The elbow is a hinge: q is a pure rotation
 * about the hinge axis h by an angle in [elbowMin, elbowMax]; h is perpendicular to the
 * forearm and to the model's forward (+Z) at rest, signed so that a positive angle bends the
 * forearm forward in T-pose.
 * Allocates: createArmChain only (bind time).
 */
import { qMultiply, qRotateVec3, qSwingTwist } from '../../core/math/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../core/skeleton/index.ts';
import type { ReachLimits } from './reach-params.ts';

const DEG = Math.PI / 180;
/** Joint kinds. */
export const BALL = 0;
export const HINGE = 1;

/** The arm on one skeleton, built at bind time. Angles in radians, lengths in metres. */
export interface ArmChain {
  /** Rotating joints, root first: [shoulder,] upper arm, lower arm. */
  readonly joints: Int16Array;
  /** The hand: the end effector is its joint position (the wrist). */
  readonly effector: number;
  /** Parent of joints[0], or -1. */
  readonly base: number;
  /** Slot of the upper arm in `joints` (the origin of the reach sphere). */
  readonly upper: number;
  readonly kind: Uint8Array;
  /** Local rest rotation per slot (4 each). */
  readonly rest: Float64Array;
  /** Bone axis (ball) or hinge axis (hinge) per slot, in the joint's own frame (3 each). */
  readonly axis: Float64Array;
  /** Twist range (ball) or hinge range (hinge) per slot. */
  readonly lo: Float64Array;
  readonly hi: Float64Array;
  /** Swing cone half-angle per slot (ball). */
  readonly swing: Float64Array;
  /** The comfortable rotation per slot (4 each): arm down and a little forward and out, elbow bent 20 degrees. */
  readonly comfort: Float64Array;
  /** Upper arm to effector, fully stretched, at rest lengths. */
  readonly reach: number;
}

function bone(skeleton: SkeletonDef, name: string): number {
  return (skeleton.humanoid as Record<string, number | undefined>)[name] ?? -1;
}

/** Builds the arm, or returns the names of the bones the skeleton lacks (or that are not a chain). */
export function createArmChain(skeleton: SkeletonDef, side: 'left' | 'right', limits: ReachLimits): ArmChain | string[] {
  const names = [`${side}Shoulder`, `${side}UpperArm`, `${side}LowerArm`, `${side}Hand`];
  const idx = names.map((n) => bone(skeleton, n));
  const missing = names.filter((n, i) => idx[i] < 0 && i > 0);
  if (missing.length > 0) return missing;
  const list = idx[0] >= 0 ? idx : idx.slice(1);
  for (let i = 1; i < list.length; i++) {
    if (skeleton.parents[list[i]] !== list[i - 1]) return [`${names[names.length - list.length + i]} (not a child of the joint before it)`];
  }
  const n = list.length - 1, hasShoulder = idx[0] >= 0;
  const nJ = skeleton.parents.length;
  const wT = new Float64Array(3 * nJ), wR = new Float64Array(4 * nJ);
  computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, wT, wR);
  const kind = new Uint8Array(n), rest = new Float64Array(4 * n), axis = new Float64Array(3 * n);
  const lo = new Float64Array(n), hi = new Float64Array(n), swing = new Float64Array(n), comfort = new Float64Array(4 * n);
  const v = new Float64Array(3), w = new Float64Array(4), m = new Float64Array(4);
  for (let s = 0; s < n; s++) {
    const j = list[s], child = list[s + 1];
    for (let c = 0; c < 4; c++) rest[4 * s + c] = skeleton.restR[4 * j + c];
    comfort[4 * s + 3] = 1;
    const tx = skeleton.restT[3 * child], ty = skeleton.restT[3 * child + 1], tz = skeleton.restT[3 * child + 2];
    const len = Math.hypot(tx, ty, tz) || 1;
    const isElbow = s === n - 1;
    const isShoulder = hasShoulder && s === 0;
    if (!isElbow) {
      kind[s] = BALL;
      axis[3 * s] = tx / len; axis[3 * s + 1] = ty / len; axis[3 * s + 2] = tz / len;
      swing[s] = (isShoulder ? limits.shoulderSwingDeg : limits.upperArmSwingDeg) * DEG;
      hi[s] = (isShoulder ? limits.shoulderTwistDeg : limits.upperArmTwistDeg) * DEG;
      lo[s] = -hi[s];
      if (!isShoulder) {
        // Comfortable: the bone points down, a little forward and out (model space at rest).
        v.set(axis.subarray(3 * s, 3 * s + 3));
        qRotateVec3(v, 0, wR, 4 * j, v, 0); // rest bone direction, model space
        const out = side === 'left' ? 1 : -1;
        const dx = 0.15 * out, dy = -1, dz = 0.3, dl = Math.hypot(dx, dy, dz);
        fromToValues(m, v, [dx / dl, dy / dl, dz / dl]);
        // q = conj(Wrest_j) * M * Wrest_j
        w[0] = -wR[4 * j]; w[1] = -wR[4 * j + 1]; w[2] = -wR[4 * j + 2]; w[3] = wR[4 * j + 3];
        qMultiply(m, 0, w, 0, m, 0);
        qMultiply(comfort, 4 * s, m, 0, wR, 4 * j);
      }
    } else {
      kind[s] = HINGE;
      // h = forearm (model, rest) x forward, taken into the elbow's frame.
      v[0] = tx / len; v[1] = ty / len; v[2] = tz / len;
      qRotateVec3(v, 0, wR, 4 * j, v, 0);
      let hx = v[1] * 1 - v[2] * 0, hy = v[2] * 0 - v[0] * 1, hz = v[0] * 0 - v[1] * 0;
      const hl = Math.hypot(hx, hy, hz) || 1;
      hx /= hl; hy /= hl; hz /= hl;
      w[0] = -wR[4 * j]; w[1] = -wR[4 * j + 1]; w[2] = -wR[4 * j + 2]; w[3] = wR[4 * j + 3];
      v[0] = hx; v[1] = hy; v[2] = hz;
      qRotateVec3(axis, 3 * s, w, 0, v, 0);
      lo[s] = Math.min(limits.elbowMinDeg, limits.elbowMaxDeg) * DEG;
      hi[s] = Math.max(limits.elbowMinDeg, limits.elbowMaxDeg) * DEG;
      const bend = Math.min(hi[s], Math.max(lo[s], 20 * DEG)) / 2;
      for (let c = 0; c < 3; c++) comfort[4 * s + c] = axis[3 * s + c] * Math.sin(bend);
      comfort[4 * s + 3] = Math.cos(bend);
    }
  }
  let reach = 0;
  for (let s = hasShoulder ? 2 : 1; s < list.length; s++) {
    const c = list[s];
    reach += Math.hypot(skeleton.restT[3 * c], skeleton.restT[3 * c + 1], skeleton.restT[3 * c + 2]);
  }
  return {
    joints: Int16Array.from(list.slice(0, n)), effector: list[n], base: skeleton.parents[list[0]], upper: hasShoulder ? 1 : 0,
    kind, rest, axis, lo, hi, swing, comfort, reach,
  };
}

/** out = the shortest rotation taking unit u to unit v (bind-time form). */
function fromToValues(out: Float64Array, u: ArrayLike<number>, v: ArrayLike<number>): void {
  const a = new Float64Array([u[0], u[1], u[2], v[0], v[1], v[2]]);
  fromTo(out, 0, a, 0, a, 3);
}

/**
 * out = the shortest rotation taking direction u to direction v (neither need be unit; a
 * zero one gives the identity; opposite ones turn about an axis perpendicular to u).
 * Allocates: no.
 */
export function fromTo(out: Float64Array, o: number, u: Float64Array, uo: number, v: Float64Array, vo: number): void {
  const ux = u[uo], uy = u[uo + 1], uz = u[uo + 2], vx = v[vo], vy = v[vo + 1], vz = v[vo + 2];
  const lu = Math.sqrt(ux * ux + uy * uy + uz * uz), lv = Math.sqrt(vx * vx + vy * vy + vz * vz);
  if (!(lu > 1e-12) || !(lv > 1e-12)) {
    out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 1;
    return;
  }
  const d = (ux * vx + uy * vy + uz * vz) / (lu * lv);
  let x = (uy * vz - uz * vy) / (lu * lv), y = (uz * vx - ux * vz) / (lu * lv), z = (ux * vy - uy * vx) / (lu * lv), w = 1 + d;
  if (w < 1e-9) {
    // Opposite: half a turn about any axis perpendicular to u.
    if (Math.abs(ux) < 0.9 * lu) { x = 0; y = uz; z = -uy; } else { x = -uz; y = 0; z = ux; }
    w = 0;
  }
  const l = Math.sqrt(x * x + y * y + z * z + w * w);
  out[o] = x / l; out[o + 1] = y / l; out[o + 2] = z / l; out[o + 3] = w / l;
}

/**
 * Clamps slot s's rotation q (at o) to its limits, in place. `scratch` holds 8 floats.
 * Allocates: no.
 */
export function clampJoint(chain: ArmChain, q: Float64Array, o: number, s: number, scratch: Float64Array): void {
  const ax = chain.axis, a3 = 3 * s;
  qSwingTwist(scratch, 0, scratch, 4, q, o, ax, a3);
  const tw = ax[a3] * scratch[4] + ax[a3 + 1] * scratch[5] + ax[a3 + 2] * scratch[6];
  // The twist angle in (-pi, pi], clamped to the nearer end of its range going round the circle.
  // Inline rather than in helpers: a helper returning a double would box it.
  let tau = 2 * Math.atan2(tw, scratch[7]);
  if (tau > Math.PI) tau -= 2 * Math.PI;
  else if (tau <= -Math.PI) tau += 2 * Math.PI;
  const lo = chain.lo[s], hi = chain.hi[s];
  if (tau < lo || tau > hi) {
    let dl = tau - lo, dh = tau - hi;
    if (dl > Math.PI) dl -= 2 * Math.PI;
    else if (dl <= -Math.PI) dl += 2 * Math.PI;
    if (dh > Math.PI) dh -= 2 * Math.PI;
    else if (dh <= -Math.PI) dh += 2 * Math.PI;
    tau = Math.abs(dl) <= Math.abs(dh) ? lo : hi;
  }
  const st = Math.sin(tau / 2), ct = Math.cos(tau / 2);
  scratch[4] = ax[a3] * st; scratch[5] = ax[a3 + 1] * st; scratch[6] = ax[a3 + 2] * st; scratch[7] = ct;
  if (chain.kind[s] === HINGE) {
    q[o] = scratch[4]; q[o + 1] = scratch[5]; q[o + 2] = scratch[6]; q[o + 3] = scratch[7];
    return;
  }
  if (scratch[3] < 0) { scratch[0] = -scratch[0]; scratch[1] = -scratch[1]; scratch[2] = -scratch[2]; scratch[3] = -scratch[3]; }
  const sl = Math.sqrt(scratch[0] * scratch[0] + scratch[1] * scratch[1] + scratch[2] * scratch[2]);
  const sigma = 2 * Math.atan2(sl, scratch[3]), max = chain.swing[s];
  if (sigma > max && sl > 1e-12) {
    const k = Math.sin(max / 2) / sl;
    scratch[0] *= k; scratch[1] *= k; scratch[2] *= k; scratch[3] = Math.cos(max / 2);
  }
  qMultiply(q, o, scratch, 0, scratch, 4);
}

/**
 * out = the rotation t[ti] of the way from a to b along the shorter arc (t is read from an
 * array so that no double crosses the call). Allocates: no.
 */
export function slerpBy(out: Float64Array, o: number, a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, t: Float64Array, ti: number): void {
  const k = t[ti];
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2], aw = a[ao + 3];
  let bx = b[bo], by = b[bo + 1], bz = b[bo + 2], bw = b[bo + 3];
  let cos = ax * bx + ay * by + az * bz + aw * bw;
  if (cos < 0) { cos = -cos; bx = -bx; by = -by; bz = -bz; bw = -bw; }
  let ka = 1 - k, kb = k;
  if (cos < 0.9995) {
    const theta = Math.acos(cos), inv = 1 / Math.sin(theta);
    ka = Math.sin((1 - k) * theta) * inv;
    kb = Math.sin(k * theta) * inv;
  }
  const x = ax * ka + bx * kb, y = ay * ka + by * kb, z = az * ka + bz * kb, w = aw * ka + bw * kb;
  const l = Math.sqrt(x * x + y * y + z * z + w * w);
  out[o] = x / l; out[o + 1] = y / l; out[o + 2] = z / l; out[o + 3] = w / l;
}
