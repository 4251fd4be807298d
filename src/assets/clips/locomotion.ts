/**
 * Locomotion cycles (walk, run, strafes, walking backwards): the feet follow the gait's
 * trajectories (gait.ts), the hips bob, sway and turn a little, the legs are solved with
 * two-bone IK each frame, and the upper body counter-rotates and swings its arms. The hips
 * height is fitted to the skeleton: walking rides as high as the planted legs allow (smoothed),
 * running keeps its authored bob; either way the cycle is lowered just enough that every
 * planted leg reaches its foot with the knee a little bent.
 */
import type { ClipDef } from '../../core/clip/index.ts';
import { createFootTarget, hipJoint, solveLeg, type FootTarget } from './leg-ik.ts';
import { createGaitGeom, footAt, footPhase, gaitContacts, type GaitGeom, type GaitSpec } from './gait.ts';
import { DEG } from './keyed.ts';
import { ClipRecorder } from './recorder.ts';
import type { ClipRig } from './rig.ts';
import { qYawPitchRoll } from './rot.ts';
import { neutralUpperPose, writeUpperBody, type UpperPose } from './upper-body.ts';

/** How the body moves over a gait (amplitudes; lengths for the reference humanoid, scaled). */
export interface LocomotionStyle {
  /** Hips bob, metres: positive rises at mid-stance (walking), negative sinks there (running). */
  readonly bob: number;
  /** Sideways sway toward the stance foot, metres. */
  readonly sway: number;
  /** Pelvis turn (the leading leg's hip forward), list (the swing side drops) and forward tilt. */
  readonly pelvisYaw: number;
  readonly pelvisRoll: number;
  readonly pelvisPitch: number;
  /** Forward lean of the spine, and how far the chest turns against the pelvis (x pelvisYaw). */
  readonly lean: number;
  readonly counterTurn: number;
  /** Arm swing (flexion amplitude), elbow bend at rest and its extra bend at the front. */
  readonly armSwing: number;
  readonly elbow: number;
  readonly elbowSwing: number;
  /** Arms held away from the body (abduction). */
  readonly armOut: number;
  /** Largest hip-to-ankle distance for a planted leg, as a fraction of its length. */
  readonly maxReach: number;
  /**
   * When positive, the bob comes from the legs instead of `bob`: the hips ride as high as the
   * planted legs allow (an inverted pendulum), smoothed, at most this range (metres) peak to peak.
   */
  readonly autoBob: number;
}

/** A locomotion clip's recipe. */
export interface LocomotionRecipe {
  readonly gait: GaitSpec;
  readonly style: LocomotionStyle;
  /** Frames per second; default 30 (the run uses 60: its feet move 12 cm a frame at 30). */
  readonly fps?: number;
}

const FPS = 30;

/** The hips at time t before the height fit: writes position (x, bob, z) and rotation. */
function hipsAt(geom: GaitGeom, style: LocomotionStyle, t: number, hipsT: Float64Array, hipsR: Float64Array): void {
  const s = geom.rig.scale;
  const p = t / geom.period;
  const mid = geom.duty / 2;
  const dirZ = geom.spec.dir[1];
  const c1 = Math.cos(2 * Math.PI * (p - mid));
  hipsT[0] = style.sway * s * c1;
  hipsT[1] = geom.rig.hipsHeight + style.bob * s * Math.cos(4 * Math.PI * (p - mid));
  hipsT[2] = 0;
  qYawPitchRoll(hipsR, 0, -style.pelvisYaw * dirZ * Math.cos(2 * Math.PI * p), style.pelvisPitch, style.pelvisRoll * c1);
}

const _t = new Float64Array(3);
const _r = new Float64Array(4);
const _hip = new Float64Array(3);
const _targets: [FootTarget, FootTarget] = [createFootTarget(), createFootTarget()];

/**
 * The highest the hips may be at each frame of the cycle so that every planted leg reaches
 * its foot within maxReach: +Infinity where no foot is planted, -Infinity where a planted
 * foot is out of reach at any height.
 */
function hipsCeiling(geom: GaitGeom, style: LocomotionStyle): Float64Array {
  const ceiling = new Float64Array(geom.nIntervals);
  for (let k = 0; k < geom.nIntervals; k++) {
    const t = k / geom.fps;
    hipsAt(geom, style, t, _t, _r);
    let c = Infinity;
    for (const side of [0, 1] as const) {
      const target = _targets[side];
      if (!footAt(geom, side, footPhase(geom, side, t), target)) continue;
      const leg = geom.rig.legs[side];
      hipJoint(_hip, leg, _t, _r);
      const reach = style.maxReach * (leg.thighLength + leg.shinLength);
      const dx = _hip[0] - target.ankle[0], dz = _hip[2] - target.ankle[2];
      const h2 = reach * reach - dx * dx - dz * dz;
      const y = h2 > 0 ? target.ankle[1] + Math.sqrt(h2) - (_hip[1] - _t[1]) : -Infinity;
      if (y < c) c = y;
    }
    ceiling[k] = c;
  }
  return ceiling;
}

/**
 * Keeps harmonics 0, 2 and 4 of a periodic signal (a gait's two steps per cycle), with the
 * oscillating part scaled down to at most `maxRange` peak to peak.
 */
function smoothTwoStep(values: Float64Array, maxRange: number): Float64Array {
  const n = values.length;
  const out = new Float64Array(n);
  let mean = 0;
  for (let k = 0; k < n; k++) mean += values[k] / n;
  for (const h of [2, 4]) {
    let a = 0, b = 0;
    for (let k = 0; k < n; k++) {
      a += (2 / n) * values[k] * Math.cos((2 * Math.PI * h * k) / n);
      b += (2 / n) * values[k] * Math.sin((2 * Math.PI * h * k) / n);
    }
    for (let k = 0; k < n; k++) out[k] += a * Math.cos((2 * Math.PI * h * k) / n) + b * Math.sin((2 * Math.PI * h * k) / n);
  }
  let lo = Infinity, hi = -Infinity;
  for (let k = 0; k < n; k++) { lo = Math.min(lo, out[k]); hi = Math.max(hi, out[k]); }
  const gain = hi - lo > maxRange ? maxRange / (hi - lo) : 1;
  for (let k = 0; k < n; k++) out[k] = mean + gain * out[k];
  return out;
}

/**
 * The hips height at each frame of the cycle: the style's bob (or, with autoBob, the
 * smoothed ceiling itself: an inverted pendulum), lowered just enough to stay under the
 * ceiling. Null when some planted foot is out of reach.
 */
function hipsCurve(geom: GaitGeom, style: LocomotionStyle): Float64Array | null {
  const ceiling = hipsCeiling(geom, style);
  const n = ceiling.length;
  let base: Float64Array;
  if (style.autoBob > 0) {
    const finite = Float64Array.from(ceiling, (c) => (Number.isFinite(c) ? c : geom.rig.hipsHeight));
    base = smoothTwoStep(finite, style.autoBob * geom.rig.scale);
  } else {
    base = new Float64Array(n);
    for (let k = 0; k < n; k++) {
      hipsAt(geom, style, k / geom.fps, _t, _r);
      base[k] = _t[1];
    }
  }
  let drop = 0;
  for (let k = 0; k < n; k++) {
    if (ceiling[k] === -Infinity) return null;
    drop = Math.max(drop, base[k] - ceiling[k]);
  }
  for (let k = 0; k < n; k++) base[k] -= drop;
  return base;
}

/**
 * Fits the gait: for forward and backward gaits, the contact centre along dir that keeps the
 * hips highest on average (a 1 cm search over +-0.3 m, scaled); sideways gaits keep theirs.
 */
function fitGait(rig: ClipRig, recipe: LocomotionRecipe): { geom: GaitGeom; hipsY: Float64Array } {
  let best: { geom: GaitGeom; hipsY: Float64Array } | null = null;
  let bestMean = -Infinity;
  const range = recipe.gait.sideStep ? 0 : 30;
  for (let i = -range; i <= range; i++) {
    const geom = createGaitGeom(rig, recipe.gait, recipe.fps ?? FPS, 0.01 * i * rig.scale);
    const hipsY = hipsCurve(geom, recipe.style);
    if (!hipsY) continue;
    const mean = hipsY.reduce((a, b) => a + b, 0) / hipsY.length;
    if (mean > bestMean + 1e-9) { best = { geom, hipsY }; bestMean = mean; }
  }
  if (!best) throw new Error(`[clips] gait "${recipe.gait.name}" cannot reach the floor on this skeleton`);
  return best;
}

/** The arms and torso at cycle phase p (0..1). */
function upperAt(geom: GaitGeom, style: LocomotionStyle, p: number, out: UpperPose): void {
  const dirZ = geom.spec.dir[1];
  const swing = Math.cos(2 * Math.PI * p) * dirZ;
  const pelvisYaw = -style.pelvisYaw * dirZ * Math.cos(2 * Math.PI * p);
  out.spinePitch = style.lean;
  out.spineYaw = -(1 + style.counterTurn) * pelvisYaw;
  out.spineRoll = 0;
  // keep the head level and facing the way the body goes
  out.neckYaw = style.counterTurn * pelvisYaw;
  out.neckPitch = -0.7 * (style.lean + style.pelvisPitch);
  out.neckRoll = 0;
  out.headPitch = 0;
  out.headYaw = 0;
  out.headRoll = -style.pelvisRoll * Math.cos(2 * Math.PI * (p - geom.duty / 2));
  // the left arm swings forward as the right leg does (p = 0.5 for a forward walk)
  const left = -swing, right = swing;
  out.lArmFwd = style.armSwing * left + 0.3 * style.armSwing;
  out.rArmFwd = style.armSwing * right + 0.3 * style.armSwing;
  out.lElbow = style.elbow + style.elbowSwing * Math.max(0, left);
  out.rElbow = style.elbow + style.elbowSwing * Math.max(0, right);
  out.lArmOut = style.armOut;
  out.rArmOut = style.armOut;
}

/** Builds one locomotion clip for the rig. Bind-time: allocates. */
export function createLocomotionClip(rig: ClipRig, name: string, recipe: LocomotionRecipe): ClipDef {
  const { geom, hipsY } = fitGait(rig, recipe);
  const rec = new ClipRecorder(rig, name, geom.fps, geom.nIntervals + 1);
  const upper = neutralUpperPose();
  const hipsR = new Float64Array(4), hipsT = new Float64Array(3);
  for (let k = 0; k < rec.nFrames; k++) {
    const t = rec.time(k);
    rec.beginFrame(k);
    hipsAt(geom, recipe.style, t, hipsT, hipsR);
    hipsT[1] = hipsY[k % geom.nIntervals];
    rec.setHips(hipsT, hipsR);
    for (const side of [0, 1] as const) {
      footAt(geom, side, footPhase(geom, side, t), _targets[side]);
      solveLeg(rig.legs[side], hipsT, hipsR, _targets[side], rec.localR);
    }
    upperAt(geom, recipe.style, t / geom.period, upper);
    writeUpperBody(rig, upper, rec.localR);
    rec.endFrame();
  }
  const v = recipe.gait.speed;
  const [dx, dz] = recipe.gait.dir;
  return rec.finish({
    loop: true,
    velocity: [dx * v, 0, dz * v],
    speed: v,
    footContacts: gaitContacts(geom),
    events: [{ name: 'footstepLeft', time: 0 }, { name: 'footstepRight', time: geom.period / 2 }],
  });
}

const WALK_GAIT: GaitSpec = {
  name: 'walk', speed: 1.4, dir: [0, 1], stride: 1.45, duty: 0.6, rollFrac: 0.22, rollAngle: 38 * DEG,
  heelFrac: 0.03, heelAngle: 10 * DEG, lift: 0.09, liftPeak: 0.4, widen: 0, sideStep: false,
};

const WALK_STYLE: LocomotionStyle = {
  bob: 0, sway: 0.018, pelvisYaw: 7 * DEG, pelvisRoll: 3 * DEG, pelvisPitch: 3 * DEG, lean: 2 * DEG,
  counterTurn: 0.6, armSwing: 18 * DEG, elbow: 18 * DEG, elbowSwing: 14 * DEG, armOut: 8 * DEG, maxReach: 0.998,
  autoBob: 0.045,
};

/** The recipes of the locomotion clips, by clip name. */
export const LOCOMOTION_RECIPES: Readonly<Record<string, LocomotionRecipe>> = {
  walk: { gait: WALK_GAIT, style: WALK_STYLE },
  run: {
    gait: {
      name: 'run', speed: 3.5, dir: [0, 1], stride: 2.5, duty: 0.34, rollFrac: 0.14, rollAngle: 30 * DEG,
      heelFrac: 0, heelAngle: 0, lift: 0.3, liftPeak: 0.35, widen: 0, sideStep: false,
    },
    style: {
      bob: -0.03, sway: 0.008, pelvisYaw: 7 * DEG, pelvisRoll: 2 * DEG, pelvisPitch: 8 * DEG, lean: 8 * DEG,
      counterTurn: 0.8, armSwing: 38 * DEG, elbow: 80 * DEG, elbowSwing: 15 * DEG, armOut: 12 * DEG, maxReach: 0.985,
      autoBob: 0,
    },
    fps: 60,
  },
  'walk-backward': {
    gait: { ...WALK_GAIT, name: 'walk-backward', speed: 1.0, dir: [0, -1], stride: 1.1, duty: 0.64, rollFrac: 0, rollAngle: 0, heelFrac: 0, heelAngle: 0, lift: 0.07 },
    style: { ...WALK_STYLE, bob: 0.008, pelvisYaw: 3 * DEG, armSwing: 10 * DEG, lean: -1 * DEG },
  },
  'strafe-left': {
    gait: { ...WALK_GAIT, name: 'strafe-left', speed: 0.7, dir: [1, 0], stride: 0.5, duty: 0.62, rollFrac: 0, rollAngle: 0, heelFrac: 0, heelAngle: 0, lift: 0.06, sideStep: true },
    style: { ...WALK_STYLE, bob: 0.006, sway: 0, pelvisYaw: 0, pelvisRoll: 2 * DEG, armSwing: 0, elbowSwing: 0, armOut: 12 * DEG, maxReach: 0.99 },
  },
  'strafe-right': {
    gait: { ...WALK_GAIT, name: 'strafe-right', speed: 0.7, dir: [-1, 0], stride: 0.5, duty: 0.62, rollFrac: 0, rollAngle: 0, heelFrac: 0, heelAngle: 0, lift: 0.06, sideStep: true },
    style: { ...WALK_STYLE, bob: 0.006, sway: 0, pelvisYaw: 0, pelvisRoll: 2 * DEG, armSwing: 0, elbowSwing: 0, armOut: 12 * DEG, maxReach: 0.99 },
  },
};
