/**
 * Retargeting a clip between two humanoid skeletons with different rest poses and bone
 * lengths, through the shared model frame (README.md in this folder derives the formula).
 * Bake-time code: allocates its result and scratch once, then loops.
 *
 * For each canonical bone b both skeletons have, with world (model-space) rotations
 * S_b (source, animated), S0_b (source rest), T0_b (target rest), and C_b the rest
 * alignment (target rest direction -> source rest direction):
 *
 *   T_b       = S_b * conj(S0_b) * C_b * T0_b       (the source's world delta from rest, applied
 *                                                    to the aligned target rest)
 *   local_t_b = conj(T_parent(b)) * T_b              (T_parent from the target's own FK, so bones
 *                                                    the source lacks ride along at rest)
 *
 * The hips position is moved in model space: horizontal components times the leg ratio
 * r = target leg chain / source leg chain, height h_t + r * (y_s - h_s) (h = rest hips
 * height: standing maps to standing). Then each target ankle is put where the source's is,
 * relative to its rest and times r, by two-bone IK (leg-ik.ts; the hips lowered where the
 * supporting leg cannot reach): a planted source foot stays planted on the target whatever
 * the two legs' shapes.
 */
import { bindClip, type ClipDef } from '../../core/clip/index.ts';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { qConjugate, qCopy, qMultiply, qRotateVec3 } from '../../core/math/index.ts';
import { HUMANOID_BONES, type HumanoidBoneName, type SkeletonDef } from '../../core/skeleton/index.ts';
import { createPoseBuffers64, forwardKinematics64, restWorld64, setRest64, writeClipFrame64 } from './clip-frames.ts';
import { legsShift, planLegs, solveLegs, type LegPlan } from './leg-ik.ts';
import { AIM_CHILDREN, direction, shortestArc } from './rest-alignment.ts';
import { legMetrics } from './skeleton-metrics.ts';

/** Options for {@link retargetClip}; every field is optional. */
export interface RetargetOptions {
  /** The result clip's name. Default: the source clip's name. */
  name?: string;
  /** Replaces the leg-length ratio that scales the hips motion. */
  hipsScale?: number;
  /**
   * 'direction' (default): each bone's rest direction is first turned onto the source's
   * (T-pose vs A-pose); 'none': only the rotation from rest is transferred.
   */
  restAlignment?: 'direction' | 'none';
  /**
   * True (default): two-bone IK puts each target ankle where the source's is relative to its
   * rest, scaled by the leg ratio (leg-ik.ts). False: the legs keep the copied rotations.
   */
  legIk?: boolean;
}

/** What {@link retargetClip} gives. */
export type RetargetResult =
  | { readonly ok: true; readonly clip: ClipDef; readonly legRatio: number; readonly diagnostics: readonly Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/** Rest directions differing by more than this (degrees) are listed in a diagnostic. */
const ALIGN_REPORT_DEG = 15;

interface BonePlan {
  /** Per target joint: its pair's source joint, or -1 when the source lacks the bone. */
  readonly sourceOf: Int32Array;
  /** Per target joint: K = conj(S0) * C * T0 (4 floats), where sourceOf >= 0. */
  readonly offsets: Float64Array;
  /** Per target joint: its channel in the result clip, or -1. */
  readonly channelOf: Int32Array;
  readonly joints: string[];
  readonly aligned: string[];
}

function checkClip(clip: ClipDef): Diagnostic | null {
  const nj = clip.joints.length;
  if (!(clip.nFrames >= 1) || nj === 0 || clip.r.length !== 4 * nj * clip.nFrames || (clip.t !== undefined && clip.t.length !== 3 * nj * clip.nFrames)) {
    return diagnostic('retarget/bad-clip', ['clip', clip.name], `Clip "${clip.name}" has ${clip.nFrames} frames of ${nj} joints, and its arrays do not hold that.`);
  }
  return null;
}

/**
 * Feet are aligned by their heading only. How steeply a foot points down to its ball
 * depends on the ankle's height and the foot's length (CesiumMan's ball joint is 4 cm in
 * front of an ankle 12 cm up: 64 degrees), while both rests stand flat on the floor; so a
 * flat foot stays flat and a foot turned out at rest is turned as the source's.
 */
function isFoot(bone: HumanoidBoneName | undefined): boolean {
  return bone === 'leftFoot' || bone === 'rightFoot';
}

/** Drops the vertical component of a unit vector and renormalizes it; false if it was (nearly) vertical. */
function level(d: Float64Array): boolean {
  const len = Math.hypot(d[0], d[2]);
  if (!(len > 1e-3)) return false;
  d[0] /= len; d[1] = 0; d[2] /= len;
  return true;
}

/** Pairs the bones, computes their offsets and decides which target joints the result animates. */
function planBones(source: SkeletonDef, target: SkeletonDef, sourceMask: Uint8Array, align: boolean): BonePlan {
  const nT = target.parents.length;
  const sourceOf = new Int32Array(nT).fill(-1);
  const boneOf: (HumanoidBoneName | undefined)[] = new Array(nT);
  for (const bone of HUMANOID_BONES) {
    const s = source.humanoid[bone], t = target.humanoid[bone];
    if (s === undefined || t === undefined) continue;
    sourceOf[t] = s;
    boneOf[t] = bone;
  }
  const sRest = restWorld64(source), tRest = restWorld64(target);
  const offsets = new Float64Array(4 * nT);
  const c = new Float64Array(4), dS = new Float64Array(3), dT = new Float64Array(3);
  const aligned: string[] = [];
  for (let t = 0; t < nT; t++) {
    const s = sourceOf[t];
    if (s < 0) continue;
    c[0] = 0; c[1] = 0; c[2] = 0; c[3] = 1;
    const aims = align ? AIM_CHILDREN.get(boneOf[t] as HumanoidBoneName) : undefined;
    for (const aim of aims ?? []) {
      const sa = source.humanoid[aim], ta = target.humanoid[aim];
      if (sa === undefined || ta === undefined) continue;
      if (direction(dS, sRest.worldT, s, sa) && direction(dT, tRest.worldT, t, ta) && (!isFoot(boneOf[t]) || (level(dS) && level(dT)))) {
        shortestArc(c, dT, dS);
        const deg = (2 * Math.acos(Math.min(1, Math.abs(c[3]))) * 180) / Math.PI;
        if (deg > ALIGN_REPORT_DEG) aligned.push(`${boneOf[t]} (${deg.toFixed(0)} deg)`);
      }
      break;
    }
    // K = conj(S0) * C * T0
    const o = 4 * t;
    qMultiply(offsets, o, c, 0, tRest.worldR, o);
    qConjugate(c, 0, sRest.worldR, 4 * s);
    qMultiply(offsets, o, c, 0, offsets, o);
  }
  // A source joint "moves" when the clip animates it or any ancestor. A target bone is in the
  // result when its source bone moves, or when a target ancestor is in the result.
  const moves = new Uint8Array(source.parents.length);
  for (let j = 0; j < moves.length; j++) {
    const p = source.parents[j];
    moves[j] = sourceMask[j] === 1 || (p >= 0 && moves[p] === 1) ? 1 : 0;
  }
  const channelOf = new Int32Array(nT).fill(-1);
  const below = new Uint8Array(nT);
  const joints: string[] = [];
  for (let t = 0; t < nT; t++) {
    const p = target.parents[t];
    const s = sourceOf[t];
    if (s >= 0 && (moves[s] === 1 || (p >= 0 && below[p] === 1))) {
      channelOf[t] = joints.length;
      joints.push(boneOf[t] as string);
    }
    below[t] = channelOf[t] >= 0 || (p >= 0 && below[p] === 1) ? 1 : 0;
  }
  return { sourceOf, offsets, channelOf, joints, aligned };
}

/** The hips mapping: the leg ratio and the rest hips heights it scales about, or why it is unscaled. */
function hipsMapping(source: SkeletonDef, target: SkeletonDef, hipsScale: number | undefined, diagnostics: Diagnostic[]) {
  const ms = legMetrics(source), mt = legMetrics(target);
  if (ms && mt) {
    return { ratio: hipsScale ?? mt.chainLength / ms.chainLength, anchorS: ms.hipsHeight, anchorT: mt.hipsHeight, hasLegs: true };
  }
  if (hipsScale === undefined) {
    diagnostics.push(diagnostic('retarget/no-legs', [], `The ${ms ? 'target' : 'source'} skeleton has no feet below its hips; the hips motion is moved unscaled.`));
  }
  return { ratio: hipsScale ?? 1, anchorS: 0, anchorT: 0, hasLegs: false };
}

/**
 * Adds a model-space vertical shift to the hips translation at t[o3], turned into the hips'
 * parent frame (parent p's world rotation in tW). Allocates: no (inv, v, out are scratch).
 */
function shiftHips(t: Float32Array, o3: number, shift: number, p: number, tW: Float64Array, inv: Float64Array, v: Float64Array, out: Float64Array): void {
  v[0] = 0; v[1] = shift; v[2] = 0;
  if (p >= 0) {
    qConjugate(inv, 0, tW, 4 * p);
    qRotateVec3(out, 0, inv, 0, v, 0);
  } else out.set(v);
  t[o3] += out[0]; t[o3 + 1] += out[1]; t[o3 + 2] += out[2];
}

/** Writes the legs `solveLegs` changed into frame k of `r`, keeping the previous frame's hemisphere. Allocates: no. */
function writeSolvedLegs(legs: LegPlan, r: Float32Array, k: number, nc: number, channelOf: Int32Array): void {
  for (let i = 0; i < legs.nLegs; i++) {
    if (legs.solved[i] === 0) continue;
    for (let b = 0; b < 3; b++) {
      const o4 = (k * nc + channelOf[legs.joints[7 * i + b]]) * 4, q = 12 * i + 4 * b, l = legs.locals;
      const sign = k > 0 && r[o4 - 4 * nc] * l[q] + r[o4 - 4 * nc + 1] * l[q + 1] + r[o4 - 4 * nc + 2] * l[q + 2] + r[o4 - 4 * nc + 3] * l[q + 3] < 0 ? -1 : 1;
      r[o4] = sign * l[q]; r[o4 + 1] = sign * l[q + 1]; r[o4 + 2] = sign * l[q + 2]; r[o4 + 3] = sign * l[q + 3];
    }
  }
}

/**
 * Retargets `clip` (animating `source`) onto `target`. Both skeletons need humanoid maps
 * with hips. The result animates the target's canonical bones (its `joints` are canonical
 * names) that the source has and the clip moves; bones the source lacks keep the target's
 * rest rotation, bones below them follow the source's world orientation. Only the hips get
 * a translation track (the others hold their rest offsets); the legs are fitted to the
 * source's feet unless `options.legIk` is false; locomotion metadata is scaled by the leg
 * ratio. Never throws.
 */
export function retargetClip(clip: ClipDef, source: SkeletonDef, target: SkeletonDef, options: RetargetOptions = {}): RetargetResult {
  const diagnostics: Diagnostic[] = [];
  const hipsS = source.humanoid.hips, hipsT = target.humanoid.hips;
  if (hipsS === undefined || hipsT === undefined) {
    return { ok: false, diagnostics: [diagnostic('retarget/missing-hips', [hipsS === undefined ? 'source' : 'target'], `The ${hipsS === undefined ? 'source' : 'target'} skeleton has no hips bone in its humanoid map.`)] };
  }
  const bad = checkClip(clip);
  if (bad) return { ok: false, diagnostics: [bad] };
  const bound = bindClip(clip, source);
  if (bound.missing.length === clip.joints.length) {
    return { ok: false, diagnostics: [diagnostic('retarget/clip-unbound', ['clip', clip.name], `None of the joints of clip "${clip.name}" is in the source skeleton.`)] };
  }
  if (bound.missing.length > 0) {
    diagnostics.push(diagnostic('retarget/clip-joints-missing', ['clip', clip.name], `Ignored clip joints not in the source skeleton: ${bound.missing.join(', ')}.`));
  }
  const plan = planBones(source, target, bound.mask, (options.restAlignment ?? 'direction') === 'direction');
  const lacking = HUMANOID_BONES.filter((b) => target.humanoid[b] !== undefined && source.humanoid[b] === undefined);
  if (lacking.length > 0) diagnostics.push(diagnostic('retarget/bones-missing', [], `The source lacks these target bones; they keep their rest rotation: ${lacking.join(', ')}.`));
  if (plan.aligned.length > 0) diagnostics.push(diagnostic('retarget/rest-aligned', [], `Rest directions differ and were aligned for: ${plan.aligned.join(', ')}.`));
  const hips = hipsMapping(source, target, options.hipsScale, diagnostics);
  const withT = clip.t !== undefined && plan.channelOf[hipsT] >= 0;
  const legs: LegPlan | null = hips.hasLegs && options.legIk !== false ? planLegs(source, target, hips.ratio, plan.channelOf) : null;

  const nT = target.parents.length, nc = plan.joints.length, nf = clip.nFrames;
  const r = new Float32Array(4 * nc * nf);
  const t = withT ? new Float32Array(3 * nc * nf) : undefined;
  const src = createPoseBuffers64(source);
  const tW = new Float64Array(4 * nT), tP = new Float64Array(3 * nT);
  const local = new Float64Array(4), lt = new Float64Array(3), pos = new Float64Array(3), inv = new Float64Array(4);
  for (let k = 0; k < nf; k++) {
    setRest64(src, source);
    writeClipFrame64(bound, k, src);
    forwardKinematics64(source, src);
    for (let j = 0; j < nT; j++) {
      const p = target.parents[j], s = plan.sourceOf[j];
      const j3 = 3 * j, j4 = 4 * j;
      if (s >= 0) {
        qMultiply(tW, j4, src.worldR, 4 * s, plan.offsets, j4);
        if (p >= 0) { qConjugate(inv, 0, tW, 4 * p); qMultiply(local, 0, inv, 0, tW, j4); } else qCopy(local, 0, tW, j4);
      } else {
        local[0] = target.restR[j4]; local[1] = target.restR[j4 + 1]; local[2] = target.restR[j4 + 2]; local[3] = target.restR[j4 + 3];
        if (p >= 0) qMultiply(tW, j4, tW, 4 * p, local, 0); else tW.set(local, j4);
      }
      lt[0] = target.restT[j3]; lt[1] = target.restT[j3 + 1]; lt[2] = target.restT[j3 + 2];
      if (j === hipsT && withT) {
        const h3 = 3 * (s >= 0 ? s : hipsS);
        pos[0] = hips.ratio * src.worldT[h3];
        pos[1] = hips.anchorT + hips.ratio * (src.worldT[h3 + 1] - hips.anchorS);
        pos[2] = hips.ratio * src.worldT[h3 + 2];
        if (p >= 0) {
          pos[0] -= tP[3 * p]; pos[1] -= tP[3 * p + 1]; pos[2] -= tP[3 * p + 2];
          qConjugate(inv, 0, tW, 4 * p);
          qRotateVec3(lt, 0, inv, 0, pos, 0);
        } else lt.set(pos);
      }
      if (p >= 0) {
        qRotateVec3(tP, j3, tW, 4 * p, lt, 0);
        tP[j3] += tP[3 * p]; tP[j3 + 1] += tP[3 * p + 1]; tP[j3 + 2] += tP[3 * p + 2];
      } else tP.set(lt, j3);
      const c = plan.channelOf[j];
      if (c < 0) continue;
      const o4 = (k * nc + c) * 4;
      // keep the hemisphere of the previous frame, so that sampling's nlerp never takes the long way
      const sign = k > 0 && r[o4 - 4 * nc] * local[0] + r[o4 - 4 * nc + 1] * local[1] + r[o4 - 4 * nc + 2] * local[2] + r[o4 - 4 * nc + 3] * local[3] < 0 ? -1 : 1;
      r[o4] = sign * local[0]; r[o4 + 1] = sign * local[1]; r[o4 + 2] = sign * local[2]; r[o4 + 3] = sign * local[3];
      if (t) { const o3 = (k * nc + c) * 3; t[o3] = lt[0]; t[o3 + 1] = lt[1]; t[o3 + 2] = lt[2]; }
    }
    if (legs) {
      const reach = legsShift(legs, src.worldT, tP);
      // without a hips track the hips cannot be lowered: the legs reach as far as they can
      const shift = t ? reach : 0;
      if (t && shift !== 0) shiftHips(t, (k * nc + plan.channelOf[hipsT]) * 3, shift, target.parents[hipsT], tW, inv, pos, lt);
      solveLegs(legs, tP, tW, shift);
      writeSolvedLegs(legs, r, k, nc, plan.channelOf);
    }
  }
  const result: ClipDef = {
    name: options.name ?? clip.name, fps: clip.fps, nFrames: nf, joints: plan.joints, r, loop: clip.loop,
    ...(t ? { t } : {}),
    ...(clip.events ? { events: clip.events } : {}),
    ...(clip.footContacts ? { footContacts: clip.footContacts } : {}),
    ...(clip.velocity ? { velocity: [clip.velocity[0] * hips.ratio, clip.velocity[1] * hips.ratio, clip.velocity[2] * hips.ratio] as const } : {}),
    ...(clip.speed !== undefined ? { speed: clip.speed * hips.ratio } : {}),
    ...(clip.turnRate !== undefined ? { turnRate: clip.turnRate } : {}),
  };
  return { ok: true, clip: result, legRatio: hips.ratio, diagnostics };
}
