/**
 * Where a humanoid's up and forward point in its rest pose. Up runs from the feet through
 * the hips to the head; forward comes from the toes (foot to toes), else from the named left
 * and right limbs (forward = left x up, as a character facing +Z with +Y up has its left at
 * +X), else the glTF convention (+Z, or -Y for a Z-up skeleton). Directions within 30
 * degrees of an axis snap to it, so a slight lean in the rest pose does not tilt the import.
 */
import type { HumanoidBoneName } from '../../core/skeleton/index.ts';
import { parseBoneName } from './bone-names.ts';
import type { Rig } from './rig.ts';
import type { AxisName } from './types.ts';

type V3 = [number, number, number];

/** A body frame: unit up and forward (perpendicular), and where the facing came from. */
export interface BodyFrame {
  readonly up: V3;
  readonly forward: V3;
  readonly facingFrom: 'toes' | 'sides' | 'default';
}

/** Joint indices of mapped bones. */
export type BoneIndices = Partial<Record<HumanoidBoneName, number>>;

const SNAP_COS = Math.cos((30 * Math.PI) / 180);

function pos(rig: Rig, j: number): V3 {
  return [rig.w[3 * j], rig.w[3 * j + 1], rig.w[3 * j + 2]];
}
function sub(a: V3, b: V3): V3 { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function dot(a: V3, b: V3): number { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross(a: V3, b: V3): V3 { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function len(a: V3): number { return Math.sqrt(dot(a, a)); }
function unit(a: V3): V3 { const l = len(a); return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0]; }
function flat(a: V3, up: V3): V3 { const d = dot(a, up); return [a[0] - d * up[0], a[1] - d * up[1], a[2] - d * up[2]]; }

/** The axis nearest to unit vector v when within 30 degrees, else v itself. */
export function snapToAxis(v: V3): V3 {
  let k = 0;
  for (let i = 1; i < 3; i++) if (Math.abs(v[i]) > Math.abs(v[k])) k = i;
  if (Math.abs(v[k]) < SNAP_COS) return v;
  const out: V3 = [0, 0, 0];
  out[k] = v[k] > 0 ? 1 : -1;
  return out;
}

/** '+X' ... '-Z' for an axis vector, 'oblique' for anything else. */
export function axisName(v: readonly number[]): AxisName {
  const names = ['X', 'Y', 'Z'];
  for (let i = 0; i < 3; i++) {
    if (Math.abs(Math.abs(v[i]) - 1) < 1e-9) return `${v[i] > 0 ? '+' : '-'}${names[i]}` as AxisName;
  }
  return 'oblique';
}

function meanOf(rig: Rig, joints: readonly (number | undefined)[]): V3 | null {
  const ok = joints.filter((j): j is number => j !== undefined && j >= 0);
  if (ok.length === 0) return null;
  const m: V3 = [0, 0, 0];
  for (const j of ok) { const p = pos(rig, j); m[0] += p[0]; m[1] += p[1]; m[2] += p[2]; }
  return [m[0] / ok.length, m[1] / ok.length, m[2] / ok.length];
}

/** The lowest joint of the leg (foot, else lower leg, else upper leg) of one side. */
function legEnd(b: BoneIndices, side: 'left' | 'right'): number | undefined {
  return side === 'left' ? (b.leftFoot ?? b.leftLowerLeg ?? b.leftUpperLeg) : (b.rightFoot ?? b.rightLowerLeg ?? b.rightUpperLeg);
}

/** The unsnapped up direction: hips-to-head against hips-to-feet; null when unknown. */
export function rawUp(rig: Rig, b: BoneIndices): V3 | null {
  const hips = b.hips;
  if (hips === undefined) return null;
  const top = b.head ?? b.neck ?? b.upperChest ?? b.chest ?? b.spine;
  const feet = meanOf(rig, [legEnd(b, 'left'), legEnd(b, 'right')]);
  const h = pos(rig, hips);
  const toTop = top !== undefined ? unit(sub(pos(rig, top), h)) : ([0, 0, 0] as V3);
  const toFeet = feet ? unit(sub(feet, h)) : ([0, 0, 0] as V3);
  const u = unit(sub(toTop, toFeet));
  return len(u) > 0 ? u : null;
}

/** Up and forward of the rest pose (see the file comment). */
export function estimateBodyFrame(rig: Rig, b: BoneIndices): BodyFrame {
  const raw = rawUp(rig, b);
  const up = raw ? snapToAxis(raw) : ([0, 1, 0] as V3);
  let legLen = 0;
  if (b.hips !== undefined) {
    const end = legEnd(b, 'left') ?? legEnd(b, 'right');
    if (end !== undefined) legLen = len(sub(pos(rig, end), pos(rig, b.hips)));
  }
  const small = 0.02 * (legLen > 0 ? legLen : rig.size);
  // 1. the toes
  const toe: V3 = [0, 0, 0];
  for (const [foot, toes] of [[b.leftFoot, b.leftToes], [b.rightFoot, b.rightToes]] as const) {
    if (foot === undefined || toes === undefined) continue;
    const v = flat(sub(pos(rig, toes), pos(rig, foot)), up);
    toe[0] += v[0]; toe[1] += v[1]; toe[2] += v[2];
  }
  if (len(toe) > small) return { up, forward: snapPerp(unit(toe), up), facingFrom: 'toes' };
  // 2. named left and right limbs
  const pairs: [HumanoidBoneName, HumanoidBoneName][] = [
    ['leftUpperLeg', 'rightUpperLeg'], ['leftUpperArm', 'rightUpperArm'], ['leftShoulder', 'rightShoulder'], ['leftHand', 'rightHand'],
  ];
  const left: V3 = [0, 0, 0];
  let named = false;
  for (const [l, r] of pairs) {
    const lj = b[l], rj = b[r];
    if (lj === undefined || rj === undefined) continue;
    if (parseBoneName(rig.names[lj]).side === 'left' && parseBoneName(rig.names[rj]).side === 'right') named = true;
    const v = sub(pos(rig, lj), pos(rig, rj));
    left[0] += v[0]; left[1] += v[1]; left[2] += v[2];
  }
  const leftFlat = flat(left, up);
  if (named && len(leftFlat) > small) return { up, forward: snapPerp(unit(cross(unit(leftFlat), up)), up), facingFrom: 'sides' };
  // 3. the convention
  return { up, forward: defaultForward(up), facingFrom: 'default' };
}

/** glTF's +Z forward made perpendicular to `up` (-Y when up is +Z, +Y when up is -Z). */
export function defaultForward(up: V3): V3 {
  const f = flat([0, 0, 1], up);
  if (len(f) > 1e-6) return snapPerp(unit(f), up);
  return up[2] > 0 ? [0, -1, 0] : [0, 1, 0];
}

/** Snaps a forward vector (perpendicular to up) to an axis if close, keeping it perpendicular. */
function snapPerp(f: V3, up: V3): V3 {
  const s = snapToAxis(f);
  if (Math.abs(dot(s, up)) < 1e-9) return s;
  return unit(flat(f, up));
}

/** The quaternion (x y z w) turning `up` to +Y and `forward` to +Z. */
export function frameToCanonical(frame: BodyFrame): [number, number, number, number] {
  const u = frame.up, f = unit(flat(frame.forward, frame.up));
  const l = cross(u, f);
  // The rotation's matrix has rows l, u, f; qFromBasis-style extraction from its columns.
  const m00 = l[0], m01 = l[1], m02 = l[2];
  const m10 = u[0], m11 = u[1], m12 = u[2];
  const m20 = f[0], m21 = f[1], m22 = f[2];
  const trace = m00 + m11 + m22;
  let x: number, y: number, z: number, w: number;
  if (trace > 0) {
    const s = 0.5 / Math.sqrt(trace + 1);
    w = 0.25 / s; x = (m21 - m12) * s; y = (m02 - m20) * s; z = (m10 - m01) * s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    w = (m21 - m12) / s; x = 0.25 * s; y = (m01 + m10) / s; z = (m02 + m20) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    w = (m02 - m20) / s; x = (m01 + m10) / s; y = 0.25 * s; z = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = 0.25 * s;
  }
  const n = Math.sqrt(x * x + y * y + z * z + w * w);
  return [x / n, y / n, z / n, w / n];
}
