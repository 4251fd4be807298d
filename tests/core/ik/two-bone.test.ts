/**
 * The core two-bone IK solver: reachable targets are reached exactly with the segment
 * lengths kept, unreachable ones get a straight chain pointing at them, the bend keeps the
 * input's pole (or the fallback for a straight input), and the local rotations it derives
 * rebuild the same chain through forward kinematics.
 */
import { describe, expect, test } from 'vitest';
import { solveTwoBone, TWO_BONE, TWO_BONE_ROT, twoBoneLocalRotations } from '../../../src/core/ik/index.ts';
import { qMultiply, qRotateVec3 } from '../../../src/core/math/index.ts';
import { mulberry32 } from '../../helpers/rng.ts';

/** Applies the solve's deltas to the input chain: the new B and C positions. */
function solvedChain(io: Float64Array): { b: number[]; c: number[] } {
  const a = [io[0], io[1], io[2]];
  const ab = new Float64Array([io[3] - a[0], io[4] - a[1], io[5] - a[2]]);
  const bc = new Float64Array([io[6] - io[3], io[7] - io[4], io[8] - io[5]]);
  const nb = new Float64Array(3), nc = new Float64Array(3), q = new Float64Array(4);
  qRotateVec3(nb, 0, io, TWO_BONE.QA, ab, 0);
  qMultiply(q, 0, io, TWO_BONE.QB, io, TWO_BONE.QA);
  qRotateVec3(nc, 0, q, 0, bc, 0);
  const b = [a[0] + nb[0], a[1] + nb[1], a[2] + nb[2]];
  return { b, c: [b[0] + nc[0], b[1] + nc[1], b[2] + nc[2]] };
}

function setChain(io: Float64Array, a: number[], b: number[], c: number[], t: number[], pole = [0, 0, 1]): void {
  io.set(a, TWO_BONE.A); io.set(b, TWO_BONE.B); io.set(c, TWO_BONE.C); io.set(t, TWO_BONE.T); io.set(pole, TWO_BONE.POLE);
}

const len = (v: number[]) => Math.hypot(v[0], v[1], v[2]);
const sub = (x: number[], y: number[]) => [x[0] - y[0], x[1] - y[1], x[2] - y[2]];

describe('solveTwoBone', () => {
  test('reaches random reachable targets exactly and keeps both segment lengths', () => {
    const rng = mulberry32(11);
    const io = new Float64Array(TWO_BONE.SIZE);
    let worst = 0;
    for (let i = 0; i < 500; i++) {
      const a = [0, 1, 0], b = [0.02, 0.55, 0.05 + 0.05 * rng()], c = [0, 0.1, 0];
      const l1 = len(sub(b, a)), l2 = len(sub(c, b));
      // a target at a random direction and a distance inside the reachable shell
      const d = Math.abs(l1 - l2) + 0.01 + (l1 + l2 - Math.abs(l1 - l2) - 0.02) * rng();
      const th = 2 * Math.PI * rng(), ph = Math.acos(2 * rng() - 1);
      const t = [a[0] + d * Math.sin(ph) * Math.cos(th), a[1] + d * Math.cos(ph), a[2] + d * Math.sin(ph) * Math.sin(th)];
      setChain(io, a, b, c, t);
      solveTwoBone(io, 0);
      const s = solvedChain(io);
      worst = Math.max(worst, len(sub(s.c, t)));
      expect(Math.abs(len(sub(s.b, a)) - l1)).toBeLessThan(1e-9);
      expect(Math.abs(len(sub(s.c, s.b)) - l2)).toBeLessThan(1e-9);
      expect(io[TWO_BONE.REACH]).toBeLessThan(1);
    }
    expect(worst).toBeLessThan(1e-9);
  });

  test('an unreachable target gets the chain straight, pointing at it', () => {
    const io = new Float64Array(TWO_BONE.SIZE);
    const a = [0, 1, 0], b = [0, 0.55, 0.08], c = [0, 0.1, 0], t = [0.3, -0.5, 0.4];
    setChain(io, a, b, c, t);
    solveTwoBone(io, 0);
    const s = solvedChain(io);
    const l = len(sub(b, a)) + len(sub(c, b));
    const dir = sub(t, a).map((x) => x / len(sub(t, a)));
    const got = sub(s.c, a);
    expect(Math.abs(len(got) - l)).toBeLessThan(1e-9);
    for (let k = 0; k < 3; k++) expect(Math.abs(got[k] / l - dir[k])).toBeLessThan(1e-9);
    // the knee lies on the line too
    const kb = sub(s.b, a);
    for (let k = 0; k < 3; k++) expect(Math.abs(kb[k] / len(kb) - dir[k])).toBeLessThan(1e-6);
    expect(io[TWO_BONE.REACH]).toBeGreaterThan(1);
  });

  test('the knee keeps bending toward the input pose\'s pole, even when the target moves past it', () => {
    const io = new Float64Array(TWO_BONE.SIZE);
    for (const side of [1, -1]) {
      // knee bent toward +Z or -Z (side); the target moves forward and up
      const a = [0, 1, 0], b = [0, 0.55, 0.05 * side], c = [0, 0.1, 0];
      setChain(io, a, b, c, [0, 0.3, 0.25], [0, 0, -side]);
      solveTwoBone(io, 0);
      const s = solvedChain(io);
      // the knee's offset from the new hip-target line points the input's way
      const t = [0, 0.3, 0.25], at = sub(t, a), ab = sub(s.b, a);
      const k = (ab[0] * at[0] + ab[1] * at[1] + ab[2] * at[2]) / (len(at) ** 2);
      const perp = [ab[0] - k * at[0], ab[1] - k * at[1], ab[2] - k * at[2]];
      expect(Math.sign(perp[2])).toBe(side);
      expect(len(sub(s.c, t))).toBeLessThan(1e-9);
    }
  });

  test('a straight input bends toward the fallback pole', () => {
    const io = new Float64Array(TWO_BONE.SIZE);
    for (const pole of [[0, 0, 1], [1, 0, 0], [0, 0, -1]]) {
      setChain(io, [0, 1, 0], [0, 0.55, 0], [0, 0.1, 0], [0, 0.3, 0], pole);
      solveTwoBone(io, 0);
      const s = solvedChain(io);
      const dir = sub(s.b, [0, 0.65, 0]);
      const n = len(dir);
      expect(n).toBeGreaterThan(0.05);
      for (let k = 0; k < 3; k++) expect(dir[k] / n).toBeCloseTo(pole[k], 6);
    }
  });

  test('twoBoneLocalRotations rebuilds the solved chain through the joints and keeps the end joint\'s world rotation', () => {
    // a chain under a rotated parent: local offsets along -Y, local rotations given
    const rng = mulberry32(5);
    const io = new Float64Array(TWO_BONE.SIZE), rot = new Float64Array(TWO_BONE_ROT.SIZE);
    const rnd = (o: number) => {
      const x = rng() - 0.5, y = rng() - 0.5, z = rng() - 0.5, w = 2;
      const n = Math.hypot(x, y, z, w);
      rot.set([x / n, y / n, z / n, w / n], o);
    };
    rnd(TWO_BONE_ROT.PARENT); rnd(TWO_BONE_ROT.WA);
    const lb = new Float64Array([Math.sin(0.3), 0, 0, Math.cos(0.3)]);
    qMultiply(rot, TWO_BONE_ROT.WB, rot, TWO_BONE_ROT.WA, lb, 0);
    rnd(TWO_BONE_ROT.WC);
    const seg = new Float64Array([0, -0.45, 0]), v = new Float64Array(3);
    const a = [0.1, 1, 0.2];
    qRotateVec3(v, 0, rot, TWO_BONE_ROT.WA, seg, 0);
    const b = [a[0] + v[0], a[1] + v[1], a[2] + v[2]];
    qRotateVec3(v, 0, rot, TWO_BONE_ROT.WB, seg, 0);
    const c = [b[0] + v[0], b[1] + v[1], b[2] + v[2]];
    const t = [c[0] + 0.1, c[1] + 0.15, c[2] - 0.05];
    setChain(io, a, b, c, t);
    solveTwoBone(io, 0);
    twoBoneLocalRotations(io, 0, rot, 0);
    // forward kinematics with the new locals
    const wa = new Float64Array(4), wb = new Float64Array(4), wc = new Float64Array(4);
    qMultiply(wa, 0, rot, TWO_BONE_ROT.PARENT, rot, TWO_BONE_ROT.LA);
    qMultiply(wb, 0, wa, 0, rot, TWO_BONE_ROT.LB);
    qMultiply(wc, 0, wb, 0, rot, TWO_BONE_ROT.LC);
    qRotateVec3(v, 0, wa, 0, seg, 0);
    const nb = [a[0] + v[0], a[1] + v[1], a[2] + v[2]];
    qRotateVec3(v, 0, wb, 0, seg, 0);
    const nc = [nb[0] + v[0], nb[1] + v[1], nb[2] + v[2]];
    expect(len(sub(nc, t))).toBeLessThan(1e-9);
    const W = TWO_BONE_ROT.WC, d = Math.abs(wc[0] * rot[W] + wc[1] * rot[W + 1] + wc[2] * rot[W + 2] + wc[3] * rot[W + 3]);
    expect(d).toBeGreaterThan(1 - 1e-12);
  });

  test('degenerate input (zero-length segments, target on the root) stays finite', () => {
    const io = new Float64Array(TWO_BONE.SIZE);
    setChain(io, [0, 1, 0], [0, 1, 0], [0, 0.1, 0], [0, 0.5, 0]);
    solveTwoBone(io, 0);
    for (let k = TWO_BONE.QA; k < TWO_BONE.SIZE; k++) expect(Number.isFinite(io[k])).toBe(true);
    setChain(io, [0, 1, 0], [0, 0.55, 0.05], [0, 0.1, 0], [0, 1, 0]);
    solveTwoBone(io, 0);
    for (let k = TWO_BONE.QA; k < TWO_BONE.SIZE; k++) expect(Number.isFinite(io[k])).toBe(true);
  });
});
