/**
 * Foot trajectories of a gait cycle, authored in the character's in-place frame: the root
 * moves at `speed` along `dir`, so a planted foot moves backward at -speed here and stands
 * still in the world. One cycle, phase psi in [0, 1) per foot (the right foot half a cycle
 * after the left):
 *
 *   [0, duty - roll)        flat: the whole foot down (the foot and toes joints still in the world)
 *   [duty - roll, duty)     roll: the heel rises about the ball of the foot (the toes joint still)
 *   [duty, 1 - heel)        swing: lift, carry forward, toes up toward the heel strike
 *   [1 - heel, 1)           heel rocker: the heel down and still, the foot slapping flat
 *
 * The foot contact (clip metadata) is [0, duty): foot-flat to toe-off, the phase in which the
 * ball of the foot (the toes joint) does not move in the world.
 */
import type { FootContact } from '../../core/clip/index.ts';
import type { FootTarget } from './leg-ik.ts';
import { bump, hermite, smoothstep } from './keyed.ts';
import type { ClipRig, Side } from './rig.ts';
import { rotateX } from './rot.ts';

/** The shape of a gait. Lengths are for the reference humanoid: they scale with the rig. */
export interface GaitSpec {
  readonly name: string;
  /** Ground speed, m/s (not scaled). */
  readonly speed: number;
  /** Travel direction in the character frame, unit (x, z): (0, 1) forward, (1, 0) left. */
  readonly dir: readonly [number, number];
  /** Stride (one full cycle's travel) as a multiple of the hip joint height. */
  readonly stride: number;
  /** Fraction of the cycle a foot is in contact (flat and roll). */
  readonly duty: number;
  /** Fraction of the cycle spent rolling onto the toes, at the end of the contact. */
  readonly rollFrac: number;
  /** Foot pitch at toe-off, radians (toes down). */
  readonly rollAngle: number;
  /** Fraction of the cycle in the heel rocker before foot-flat (0: the foot lands flat). */
  readonly heelFrac: number;
  /** Toes-up angle at heel strike, radians. */
  readonly heelAngle: number;
  /** Ankle lift at the height of the swing, metres (scaled). */
  readonly lift: number;
  /** Where the lift peaks, as a fraction of the swing. */
  readonly liftPeak: number;
  /** Extra outward offset of each foot from its rest line, metres (scaled). */
  readonly widen: number;
  /** Side-stepping: the feet keep a gap along `dir` and never cross (strafes). */
  readonly sideStep: boolean;
}

/** A gait fitted to one skeleton. */
export interface GaitGeom {
  readonly spec: GaitSpec;
  readonly rig: ClipRig;
  readonly fps: number;
  /** Frames per cycle, and the cycle's length in seconds (nIntervals / fps). */
  readonly nIntervals: number;
  readonly period: number;
  /** Travel per cycle, metres: speed * period. */
  readonly travel: number;
  /** The contact fraction actually used: spec.duty rounded to whole frames. */
  readonly duty: number;
  /** Where each foot's ball is at mid-contact (character frame). */
  readonly centers: readonly [Float64Array, Float64Array];
}

/**
 * Fits `spec` to `rig`: the period is the stride over the speed, rounded to whole frames at
 * `fps`, and the contact centres sit `along` metres along dir from the rest feet (sideways
 * gaits place them apart instead). Allocates.
 */
export function createGaitGeom(rig: ClipRig, spec: GaitSpec, fps: number, along: number): GaitGeom {
  const stride = spec.stride * rig.legHeight;
  // an even number of frames per cycle, and whole frames of contact, so that every contact
  // starts and ends on a frame: a player interpolating between frames never mixes a
  // planted frame with a swinging one
  const nIntervals = 2 * Math.max(4, Math.round((stride / spec.speed) * fps / 2));
  const duty = Math.round(spec.duty * nIntervals) / nIntervals;
  const period = nIntervals / fps;
  const travel = spec.speed * period;
  const [dx, dz] = spec.dir;
  const centers: [Float64Array, Float64Array] = [Float64Array.from(rig.legs[0].restBall), Float64Array.from(rig.legs[1].restBall)];
  for (const side of [0, 1] as const) {
    const c = centers[side];
    const out = side === 0 ? 1 : -1;
    c[0] += out * spec.widen * rig.scale;
    c[0] += dx * along; c[2] += dz * along;
  }
  if (spec.sideStep) {
    // the lead foot (on the dir side) and the trail foot: the closest they come is `gap`
    const gap = 0.17 * rig.scale;
    const lead: Side = dx * (centers[0][0] - centers[1][0]) + dz * (centers[0][2] - centers[1][2]) >= 0 ? 0 : 1;
    const mx = 0.5 * (centers[0][0] + centers[1][0]), mz = 0.5 * (centers[0][2] + centers[1][2]);
    const half = 0.5 * (gap + 0.5 * travel);
    for (const side of [0, 1] as const) {
      const sgn = side === lead ? 1 : -1;
      // keep each foot's offset across dir (along (-dz, dx)), set its offset along dir
      const across = (centers[side][0] - mx) * -dz + (centers[side][2] - mz) * dx;
      centers[side][0] = mx + dx * sgn * half - dz * across;
      centers[side][2] = mz + dz * sgn * half + dx * across;
    }
  }
  return { spec, rig, fps, nIntervals, period, travel, duty, centers };
}

/** The phase of one foot at time t (seconds): the left foot lands at t = 0, the right at period / 2. */
export function footPhase(geom: GaitGeom, side: Side, t: number): number {
  const p = t / geom.period + (side === 0 ? 0 : 0.5);
  return p - Math.floor(p);
}

const _ball = new Float64Array(3);
const _v = new Float64Array(3);
const _a0 = new Float64Array(3);
const _a1 = new Float64Array(3);

/** Ball and ankle during the contact, at phase psi in [0, duty]; writes the target, returns pitch. */
function contactAt(geom: GaitGeom, side: Side, psi: number, target: FootTarget): void {
  const { spec } = geom;
  const leg = geom.rig.legs[side];
  const c = geom.centers[side];
  const back = geom.travel * (geom.duty / 2 - psi);
  _ball[0] = c[0] + spec.dir[0] * back; _ball[1] = c[1]; _ball[2] = c[2] + spec.dir[1] * back;
  const rollStart = geom.duty - spec.rollFrac;
  const u = spec.rollFrac > 0 && psi > rollStart ? (psi - rollStart) / spec.rollFrac : 0;
  const pitch = spec.rollAngle * u * u;
  rotateX(_v, 0, leg.toeOffset, 0, pitch);
  target.ankle[0] = _ball[0] - _v[0]; target.ankle[1] = _ball[1] - _v[1]; target.ankle[2] = _ball[2] - _v[2];
  target.yaw = 0; target.pitch = pitch; target.toeBend = -pitch;
}

/** The heel rocker at phase psi in [1 - heel, 1]. */
function heelAt(geom: GaitGeom, side: Side, psi: number, target: FootTarget): void {
  const { spec } = geom;
  const leg = geom.rig.legs[side];
  const c = geom.centers[side];
  const u = spec.heelFrac > 0 ? (psi - (1 - spec.heelFrac)) / spec.heelFrac : 1;
  // the heel point at foot-flat, moved forward by the travel still to come before psi = 1
  const back = geom.travel * (geom.duty / 2 + (1 - psi));
  const pitch = -spec.heelAngle * (1 - u) * (1 - u);
  rotateX(_v, 0, leg.heelOffset, 0, pitch);
  for (let a = 0; a < 3; a++) {
    const heelFlat = c[a] - leg.toeOffset[a] + leg.heelOffset[a];
    const along = a === 0 ? spec.dir[0] : a === 2 ? spec.dir[1] : 0;
    target.ankle[a] = heelFlat + along * back - _v[a];
  }
  target.yaw = 0; target.pitch = pitch; target.toeBend = 0;
}

/**
 * Where the foot is at phase psi (see the module comment); writes `target`. Returns true
 * while the foot bears weight (contact, its last instant included, or heel rocker).
 * Allocates: no.
 */
export function footAt(geom: GaitGeom, side: Side, psi: number, target: FootTarget): boolean {
  const { spec } = geom;
  if (psi <= geom.duty) {
    contactAt(geom, side, psi, target);
    return true;
  }
  const swingEnd = 1 - spec.heelFrac;
  if (psi >= swingEnd) {
    heelAt(geom, side, psi, target);
    return true;
  }
  // swing: from the toe-off state to the heel-strike state
  contactAt(geom, side, geom.duty, target);
  _a0.set(target.ankle);
  const p0 = target.pitch;
  if (spec.heelFrac > 0) heelAt(geom, side, swingEnd, target);
  else contactAt(geom, side, 0, target);
  _a1.set(target.ankle);
  const p1 = target.pitch;
  const span = swingEnd - geom.duty;
  const s = (psi - geom.duty) / span;
  // horizontal: leave and arrive at the planted foot's in-place velocity (no skid at touchdown)
  const m = -geom.travel * span;
  target.ankle[0] = hermite(_a0[0], m * spec.dir[0], _a1[0], m * spec.dir[0], s);
  target.ankle[2] = hermite(_a0[2], m * spec.dir[1], _a1[2], m * spec.dir[1], s);
  target.ankle[1] = _a0[1] + (_a1[1] - _a0[1]) * smoothstep(s) + spec.lift * geom.rig.scale * bump(s, spec.liftPeak);
  target.pitch = p0 + (p1 - p0) * smoothstep(s / 0.7);
  target.toeBend = -p0 * (1 - smoothstep(s / 0.3));
  target.yaw = 0;
  return false;
}

/** The contact phases in seconds (the right foot's wraps past the end when duty > 0.5). */
export function gaitContacts(geom: GaitGeom): FootContact[] {
  const T = geom.period, d = geom.duty;
  const wrap = (x: number): number => x - Math.floor(x / T) * T;
  return [
    { foot: 'left', start: 0, end: d * T },
    { foot: 'right', start: 0.5 * T, end: wrap((0.5 + d) * T) },
  ];
}
