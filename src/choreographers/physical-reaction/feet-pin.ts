/**
 * Keeping the feet where the input has them while a full-body ragdoll is blended in: a
 * two-bone IK per leg (knee first, to the hip-to-ankle distance, then the thigh turned onto
 * the target) and the foot given the input's model-space rotation. The blend of the
 * ragdoll's hips position with its leg rotations does not keep the feet planted by itself
 * (forward kinematics is not linear in the weights); this does. Allocates: no.
 */
import { qConjugate, qMultiply, qNormalize, qRotateVec3 } from '../../core/math/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../core/skeleton/index.ts';

/** The legs of a skeleton, and scratch for pinning its feet. */
export class FeetPin {
  /** Per leg: upper leg, lower leg, foot joints (-1 where the skeleton lacks the leg). */
  private readonly legs: Int16Array;
  private readonly outT: Float64Array;
  private readonly outR: Float64Array;
  private readonly inT: Float64Array;
  private readonly inR: Float64Array;
  private readonly q = new Float64Array(16);
  private readonly v = new Float64Array(15);

  constructor(private readonly skeleton: SkeletonDef) {
    const h = skeleton.humanoid, n = skeleton.parents.length;
    this.legs = new Int16Array([
      h.leftUpperLeg ?? -1, h.leftLowerLeg ?? -1, h.leftFoot ?? -1,
      h.rightUpperLeg ?? -1, h.rightLowerLeg ?? -1, h.rightFoot ?? -1,
    ]);
    this.outT = new Float64Array(3 * n); this.outR = new Float64Array(4 * n);
    this.inT = new Float64Array(3 * n); this.inR = new Float64Array(4 * n);
  }

  /** Moves `pose`'s legs so that each ankle and foot match the input pose's (local poses). */
  apply(pose: Pose, inputT: Float32Array, inputR: Float32Array): void {
    const sk = this.skeleton;
    computeWorldTransforms(sk, pose.t, pose.r, this.outT, this.outR);
    computeWorldTransforms(sk, inputT, inputR, this.inT, this.inR);
    for (let leg = 0; leg < 2; leg++) {
      const a = this.legs[3 * leg], b = this.legs[3 * leg + 1], c = this.legs[3 * leg + 2];
      if (a < 0 || b < 0 || c < 0 || sk.parents[b] !== a || sk.parents[c] !== b) continue;
      this.solve(pose, a, b, c);
    }
  }

  private solve(pose: Pose, a: number, b: number, c: number): void {
    const T = this.outT, R = this.outR, q = this.q, v = this.v, r = pose.r;
    const a3 = 3 * a, b3 = 3 * b, c3 = 3 * c;
    // v0 = a - b, v3 = c - b, v6 = target - a.
    v[0] = T[a3] - T[b3]; v[1] = T[a3 + 1] - T[b3 + 1]; v[2] = T[a3 + 2] - T[b3 + 2];
    v[3] = T[c3] - T[b3]; v[4] = T[c3 + 1] - T[b3 + 1]; v[5] = T[c3 + 2] - T[b3 + 2];
    v[6] = this.inT[c3] - T[a3]; v[7] = this.inT[c3 + 1] - T[a3 + 1]; v[8] = this.inT[c3 + 2] - T[a3 + 2];
    const l1 = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), l2 = Math.sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
    if (!(l1 > 1e-6 && l2 > 1e-6)) return;
    let d = Math.sqrt(v[6] * v[6] + v[7] * v[7] + v[8] * v[8]);
    const dMax = (l1 + l2) * 0.9999, dMin = Math.abs(l1 - l2) + 1e-4;
    d = d > dMax ? dMax : d < dMin ? dMin : d;
    const cosNow = clamp1((v[0] * v[3] + v[1] * v[4] + v[2] * v[5]) / (l1 * l2));
    const cosWant = clamp1((l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2));
    const delta = Math.acos(cosWant) - Math.acos(cosNow);
    // Knee: turn the shin about the bend normal (the knee's own X when the leg is straight).
    let nx = v[1] * v[5] - v[2] * v[4], ny = v[2] * v[3] - v[0] * v[5], nz = v[0] * v[4] - v[1] * v[3];
    let sign = 1;
    if (Math.sqrt(nx * nx + ny * ny + nz * nz) < 1e-6 * l1 * l2) {
      v[9] = 1; v[10] = 0; v[11] = 0;
      qRotateVec3(v, 12, R, 4 * b, v, 9);
      nx = v[12]; ny = v[13]; nz = v[14];
      sign = -1; // flexing about the hinge closes the interior angle
    }
    // q = rotation by sign * delta about n (written here: passing doubles to a helper boxes them).
    const nl = Math.sqrt(nx * nx + ny * ny + nz * nz), half = 0.5 * sign * delta;
    const k = nl > 0 ? Math.sin(half) / nl : 0;
    q[0] = nx * k; q[1] = ny * k; q[2] = nz * k; q[3] = nl > 0 ? Math.cos(half) : 1;
    qMultiply(q, 4, q, 0, R, 4 * b); // new shin rotation (model)
    // New ankle: b + shin * local offset of the foot.
    qRotateVec3(v, 9, q, 4, pose.t, c3);
    v[9] += T[b3] - T[a3]; v[10] += T[b3 + 1] - T[a3 + 1]; v[11] += T[b3 + 2] - T[a3 + 2]; // ankle - a
    // Thigh: the shortest turn from (ankle - a) onto (target - a), applied to thigh and shin.
    arc(q, 8, v, 9, v, 6);
    qMultiply(q, 12, q, 8, R, 4 * a); // thigh (model)
    qMultiply(q, 4, q, 8, q, 4); // shin (model)
    const p = this.skeleton.parents[a];
    if (p >= 0) {
      qConjugate(q, 0, R, 4 * p);
      qMultiply(r, 4 * a, q, 0, q, 12);
    } else {
      r[4 * a] = q[12]; r[4 * a + 1] = q[13]; r[4 * a + 2] = q[14]; r[4 * a + 3] = q[15];
    }
    qConjugate(q, 0, q, 12);
    qMultiply(r, 4 * b, q, 0, q, 4);
    // Foot: the input's model rotation.
    qConjugate(q, 0, q, 4);
    qMultiply(r, 4 * c, q, 0, this.inR, 4 * c);
    qNormalize(r, 4 * a, r, 4 * a); qNormalize(r, 4 * b, r, 4 * b); qNormalize(r, 4 * c, r, 4 * c);
  }
}

function clamp1(x: number): number {
  return x > 1 ? 1 : x < -1 ? -1 : x;
}

/** out = the shortest rotation taking the direction u (at uo) to w (at wo); neither need be unit. */
function arc(out: Float64Array, o: number, u: Float64Array, uo: number, w: Float64Array, wo: number): void {
  const ux = u[uo], uy = u[uo + 1], uz = u[uo + 2], wx = w[wo], wy = w[wo + 1], wz = w[wo + 2];
  const lu = Math.sqrt(ux * ux + uy * uy + uz * uz), lw = Math.sqrt(wx * wx + wy * wy + wz * wz);
  if (!(lu > 1e-9 && lw > 1e-9)) {
    out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 1;
    return;
  }
  const dot = (ux * wx + uy * wy + uz * wz) / (lu * lw);
  out[o] = (uy * wz - uz * wy) / (lu * lw);
  out[o + 1] = (uz * wx - ux * wz) / (lu * lw);
  out[o + 2] = (ux * wy - uy * wx) / (lu * lw);
  out[o + 3] = 1 + dot;
  if (out[o + 3] < 1e-9) {
    // Opposite directions (a leg cannot get there): leave the thigh as it is.
    out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 1;
    return;
  }
  qNormalize(out, o, out, o);
}
