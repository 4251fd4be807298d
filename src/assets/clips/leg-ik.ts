/**
 * Two-bone analytic leg IK for authoring: given where the hips are and where the ankle and
 * the foot should be (character frame), writes the upper leg, lower leg, foot and toes local
 * rotations into a recorder's scratch pose. The knee bends in the plane through the hip,
 * the ankle and a pole direction (forward, or between forward and the foot's heading).
 */
import { qCopy } from '../../core/math/index.ts';
import { qAxis, qFrameToFrame, qLocal, qYawPitchRoll } from './rot.ts';
import type { LegRig } from './rig.ts';

/** Where one foot should be, character frame. */
export interface FootTarget {
  /** The foot joint (ankle) position, metres. */
  readonly ankle: Float64Array;
  /** Heading of the foot about +Y and its pitch (positive: toes down), radians. */
  yaw: number;
  pitch: number;
  /** Toes joint bend relative to the foot (positive: toes down), radians. */
  toeBend: number;
}

/** A fresh foot target at the origin, flat. */
export function createFootTarget(): FootTarget {
  return { ankle: new Float64Array(3), yaw: 0, pitch: 0, toeBend: 0 };
}

/** The largest hip-to-ankle distance the solver uses, as a fraction of the leg's length. */
export const MAX_REACH = 0.9995;

const _hip = new Float64Array(3);
const _d = new Float64Array(3);
const _pole = new Float64Array(3);
const _side = new Float64Array(3);
const _thigh = new Float64Array(3);
const _shin = new Float64Array(3);
const _restU = new Float64Array(3);
const _restS = new Float64Array(3);
const _qThigh = new Float64Array(4);
const _qShin = new Float64Array(4);
const _qFoot = new Float64Array(4);
const _q = new Float64Array(4);

/** The hip joint's position for hips at `hipsT` with rotation `hipsR` (writes out). */
export function hipJoint(out: Float64Array, leg: LegRig, hipsT: Float64Array, hipsR: Float64Array): Float64Array {
  const v = leg.hipOffset;
  const qx = hipsR[0], qy = hipsR[1], qz = hipsR[2], qw = hipsR[3];
  const tx = 2 * (qy * v[2] - qz * v[1]), ty = 2 * (qz * v[0] - qx * v[2]), tz = 2 * (qx * v[1] - qy * v[0]);
  out[0] = hipsT[0] + v[0] + qw * tx + qy * tz - qz * ty;
  out[1] = hipsT[1] + v[1] + qw * ty + qz * tx - qx * tz;
  out[2] = hipsT[2] + v[2] + qw * tz + qx * ty - qy * tx;
  return out;
}

function normalize(v: Float64Array): number {
  const l = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  v[0] /= l; v[1] /= l; v[2] /= l;
  return l;
}

/** side = normalize(pole x u), the knee's hinge axis for a limb along u (+X for u = -Y, pole +Z). */
function hinge(out: Float64Array, pole: Float64Array, u: Float64Array): void {
  out[0] = pole[1] * u[2] - pole[2] * u[1];
  out[1] = pole[2] * u[0] - pole[0] * u[2];
  out[2] = pole[0] * u[1] - pole[1] * u[0];
  normalize(out);
}

/**
 * Solves one leg. `hipsR` is the hips' rotation (the root's local = model rotation);
 * `localT`/`localR` are the recorder's scratch pose. The knee points along the pole, which is
 * the foot's heading blended halfway with +Z. An unreachable ankle is approached as far as
 * the leg allows ({@link MAX_REACH}); returns the hip-to-ankle distance over the leg's length.
 */
export function solveLeg(
  leg: LegRig, hipsT: Float64Array, hipsR: Float64Array, target: FootTarget,
  localR: Float64Array,
): number {
  const l1 = leg.thighLength, l2 = leg.shinLength;
  hipJoint(_hip, leg, hipsT, hipsR);
  _d[0] = target.ankle[0] - _hip[0]; _d[1] = target.ankle[1] - _hip[1]; _d[2] = target.ankle[2] - _hip[2];
  const dist = normalize(_d);
  const ratio = dist / (l1 + l2);
  const reach = Math.min(Math.max(dist, Math.abs(l1 - l2) * 1.001 + 1e-6), (l1 + l2) * MAX_REACH);
  // pole: halfway between forward and the foot's heading, made perpendicular to the leg
  _pole[0] = 0.5 * Math.sin(target.yaw); _pole[1] = 0; _pole[2] = 0.5 + 0.5 * Math.cos(target.yaw);
  const pd = _pole[0] * _d[0] + _pole[1] * _d[1] + _pole[2] * _d[2];
  _pole[0] -= pd * _d[0]; _pole[1] -= pd * _d[1]; _pole[2] -= pd * _d[2];
  normalize(_pole);
  const cosA = Math.min(1, Math.max(-1, (l1 * l1 + reach * reach - l2 * l2) / (2 * l1 * reach)));
  const sinA = Math.sqrt(1 - cosA * cosA);
  for (let a = 0; a < 3; a++) _thigh[a] = cosA * _d[a] + sinA * _pole[a];
  // knee = hip + l1 * thigh; ankle (reached) = hip + reach * d
  for (let a = 0; a < 3; a++) _shin[a] = reach * _d[a] - l1 * _thigh[a];
  normalize(_shin);
  hinge(_side, _pole, _d);
  // world rotations taking the rest segments (with +Z as their rest pole) to the solved ones
  restFrame(leg.thigh);
  qFrameToFrame(_qThigh, 0, _restU, 0, _restS, 0, _thigh, 0, _side, 0);
  restFrame(leg.shin);
  qFrameToFrame(_qShin, 0, _restU, 0, _restS, 0, _shin, 0, _side, 0);
  qYawPitchRoll(_qFoot, 0, target.yaw, target.pitch, 0);
  qLocal(_q, 0, hipsR, 0, _qThigh, 0);
  qCopy(localR, 4 * leg.upperLeg, _q, 0);
  qLocal(_q, 0, _qThigh, 0, _qShin, 0);
  qCopy(localR, 4 * leg.lowerLeg, _q, 0);
  qLocal(_q, 0, _qShin, 0, _qFoot, 0);
  qCopy(localR, 4 * leg.foot, _q, 0);
  if (leg.toes >= 0) {
    qAxis(_q, 0, 0, target.toeBend);
    qCopy(localR, 4 * leg.toes, _q, 0);
  }
  return ratio;
}

/** The rest frame of a segment: u along it, s its hinge for a +Z pole. */
function restFrame(seg: Float64Array): void {
  _restU[0] = seg[0]; _restU[1] = seg[1]; _restU[2] = seg[2];
  normalize(_restU);
  _pole[0] = 0; _pole[1] = 0; _pole[2] = 1;
  hinge(_restS, _pole, _restU);
}

