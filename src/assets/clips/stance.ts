/**
 * Standing on both feet: the feet planted flat at their rest places, the hips wherever the
 * clip puts them, the legs solved by IK. Used by the idle, the flinch, the jump's ground
 * phases and the sit clips.
 */
import { createFootTarget, hipJoint, solveLeg, type FootTarget } from './leg-ik.ts';
import type { ClipRig, Side } from './rig.ts';

const _hip = new Float64Array(3);
const _targets: [FootTarget, FootTarget] = [createFootTarget(), createFootTarget()];

/** Writes a flat foot at its rest place into `target` (character frame). */
export function restFoot(rig: ClipRig, side: Side, target: FootTarget): FootTarget {
  target.ankle.set(rig.legs[side].restAnkle);
  target.yaw = 0; target.pitch = 0; target.toeBend = 0;
  return target;
}

/**
 * The highest the hips may be, at horizontal position (hipsT x, z) and rotation hipsR, with
 * both feet flat at rest (or at `feet`) and each leg at most `reach` of its length.
 * Allocates: no.
 */
export function stanceCeiling(
  rig: ClipRig, hipsT: Float64Array, hipsR: Float64Array, reach: number, feet?: readonly [FootTarget, FootTarget],
): number {
  let c = Infinity;
  for (const side of [0, 1] as const) {
    const leg = rig.legs[side];
    const ankle = feet ? feet[side].ankle : leg.restAnkle;
    hipJoint(_hip, leg, hipsT, hipsR);
    const r = reach * (leg.thighLength + leg.shinLength);
    const dx = _hip[0] - ankle[0], dz = _hip[2] - ankle[2];
    const h2 = r * r - dx * dx - dz * dz;
    const y = h2 > 0 ? ankle[1] + Math.sqrt(h2) - (_hip[1] - hipsT[1]) : -Infinity;
    if (y < c) c = y;
  }
  return c;
}

/** The standing hips height with the hips upright above the feet: each leg at 0.995 of its length. */
export function standingHipsHeight(rig: ClipRig): number {
  const t = Float64Array.of(0, 0, 0), r = Float64Array.of(0, 0, 0, 1);
  return Math.min(rig.hipsHeight, stanceCeiling(rig, t, r, 0.995));
}

/**
 * Solves both legs for feet flat at rest (or at `feet` when given) under hips at
 * hipsT/hipsR; writes the leg rotations into `localR`. Allocates: no.
 */
export function writeStance(
  rig: ClipRig, hipsT: Float64Array, hipsR: Float64Array, localR: Float64Array,
  feet?: readonly [FootTarget, FootTarget],
): void {
  for (const side of [0, 1] as const) {
    const target = feet ? feet[side] : restFoot(rig, side, _targets[side]);
    solveLeg(rig.legs[side], hipsT, hipsR, target, localR);
  }
}

/**
 * The hips height for a clip standing on both feet at rest: the lowest {@link stanceCeiling}
 * (legs at 0.995) over `frames` frames at `fps` of the hips path `hips(t, T, R)`, which writes
 * the hips position (its height ignored) and rotation. Allocates.
 */
export function fitStanceHeight(rig: ClipRig, frames: number, hips: (t: number, T: Float64Array, R: Float64Array) => void, fps: number): number {
  const T = new Float64Array(3), R = new Float64Array(4);
  let h = rig.hipsHeight;
  for (let k = 0; k < frames; k++) {
    hips(k / fps, T, R);
    h = Math.min(h, stanceCeiling(rig, T, R, 0.995));
  }
  return h;
}
