/**
 * Clip binding and sampling. Binding resolves joint names to skeleton indices once; sampling
 * then writes the clip's joints into a pose. Allocates: no (sampling).
 */
import type { Pose } from '../pose/index.ts';
import type { SkeletonDef } from '../skeleton/index.ts';
import type { ClipDef } from './clip-def.ts';

/** A clip bound to a skeleton. `targets[c]` is the joint channel c writes, or -1. */
export interface BoundClip {
  readonly clip: ClipDef;
  readonly targets: Int16Array;
  /** The joints the clip animates on this skeleton, as a mask. */
  readonly mask: Uint8Array;
  /** Clip channels whose joint the skeleton lacks. */
  readonly missing: readonly string[];
  readonly duration: number;
}

/** Binds a clip to a skeleton by joint name, then by canonical bone name. Bind-time. */
export function bindClip(clip: ClipDef, skeleton: SkeletonDef): BoundClip {
  const n = clip.joints.length;
  const targets = new Int16Array(n);
  const mask = new Uint8Array(skeleton.parents.length);
  const missing: string[] = [];
  const humanoid = skeleton.humanoid as Record<string, number | undefined>;
  for (let c = 0; c < n; c++) {
    const name = clip.joints[c];
    let j = skeleton.jointNames.indexOf(name);
    if (j < 0) j = humanoid[name] ?? -1;
    targets[c] = j;
    if (j >= 0) mask[j] = 1;
    else missing.push(name);
  }
  return { clip, targets, mask, missing, duration: clip.nFrames > 1 ? (clip.nFrames - 1) / clip.fps : 0 };
}

/** The two samples around a time and their weights: value = key k0 * b + key k1 * a. */
export interface ClipKeys {
  k0: number;
  k1: number;
  a: number;
  b: number;
}

const SCRATCH_KEYS: ClipKeys = { k0: 0, k1: 0, a: 0, b: 1 };

/**
 * Which two samples of a clip to interpolate at `at.time` seconds, and by how much: looping
 * clips wrap over (nFrames - 1) / fps, others clamp to their ends. Writes and returns `out`
 * (a NaN time gives NaN keys). Every sampler (JS and wasm) uses this one rule. The time
 * comes in an object so that no double is boxed across the call. Allocates: no.
 */
export function clipKeysAt(
  clip: { readonly nFrames: number; readonly fps: number; readonly loop: boolean },
  at: { readonly time: number }, out: ClipKeys,
): ClipKeys {
  const nf = clip.nFrames;
  let f = at.time * clip.fps;
  if (clip.loop && nf > 1) {
    const span = nf - 1;
    f = f - Math.floor(f / span) * span;
  } else if (f < 0) f = 0;
  else if (f > nf - 1) f = nf - 1;
  let k0 = Math.floor(f);
  if (k0 >= nf - 1) k0 = nf > 1 ? nf - 2 : 0;
  out.k0 = k0;
  out.k1 = nf > 1 ? k0 + 1 : 0;
  out.a = nf > 1 ? f - k0 : 0;
  out.b = 1 - out.a;
  return out;
}

/**
 * Samples `bound` at `at.time` seconds into `out` (only its joints), interpolating linearly
 * between the two nearest samples (translations lerped, rotations nlerped along the shorter
 * arc). Looping clips wrap; others clamp. The time comes in an object (a player's state, a
 * clock) so that no double is boxed across the call. Allocates: no.
 */
export function sampleClip(bound: BoundClip, at: { readonly time: number }, out: Pose): void {
  const clip = bound.clip;
  const nj = clip.joints.length;
  const targets = bound.targets;
  const keys = clipKeysAt(clip, at, SCRATCH_KEYS);
  const k0 = keys.k0, k1 = keys.k1, a = keys.a, b = keys.b;
  const r = clip.r, or = out.r;
  const base0 = k0 * nj, base1 = k1 * nj;
  for (let c = 0; c < nj; c++) {
    const j = targets[c];
    if (j < 0) continue;
    const i0 = (base0 + c) * 4, i1 = (base1 + c) * 4, j4 = 4 * j;
    const x0 = r[i0], y0 = r[i0 + 1], z0 = r[i0 + 2], w0 = r[i0 + 3];
    const x1 = r[i1], y1 = r[i1 + 1], z1 = r[i1 + 2], w1 = r[i1 + 3];
    // the shorter arc: flip the second key's weight, not its four values
    const a1 = x0 * x1 + y0 * y1 + z0 * z1 + w0 * w1 < 0 ? -a : a;
    const x = x0 * b + x1 * a1, y = y0 * b + y1 * a1, z = z0 * b + z1 * a1, w = w0 * b + w1 * a1;
    const inv = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
    or[j4] = x * inv; or[j4 + 1] = y * inv; or[j4 + 2] = z * inv; or[j4 + 3] = w * inv;
  }
  const t = clip.t;
  if (t === undefined) return;
  const ot = out.t;
  for (let c = 0; c < nj; c++) {
    const j = targets[c];
    if (j < 0) continue;
    const p0 = (base0 + c) * 3, p1 = (base1 + c) * 3, j3 = 3 * j;
    ot[j3] = t[p0] * b + t[p1] * a;
    ot[j3 + 1] = t[p0 + 1] * b + t[p1 + 1] * a;
    ot[j3 + 2] = t[p0 + 2] * b + t[p1 + 2] * a;
  }
}

/**
 * A clip ready to sample for one skeleton with one kernel: what choreographers hold. The JS
 * one calls {@link sampleClip}; the coordinator hands out a WebAssembly one when its poses
 * live in a wasm arena. Both write the same values bit for bit.
 */
export interface SampledClip {
  readonly bound: BoundClip;
  /** Samples at `at.time` seconds into `out`. Allocates: no. */
  sample(at: { readonly time: number }, out: Pose): void;
}

/** The JS {@link SampledClip}. */
export class JsSampledClip implements SampledClip {
  constructor(readonly bound: BoundClip) {}

  sample(at: { readonly time: number }, out: Pose): void {
    sampleClip(this.bound, at, out);
  }
}
