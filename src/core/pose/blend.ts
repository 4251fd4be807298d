/**
 * The n-way pose blend (DESIGN.md section 3), the coordinator's one operation.
 *
 * Per joint j, over the non-additive inputs that own j (their contribution lists hold j):
 * translations are the weighted mean; rotations are the weighted sum of quaternions, each
 * negated first when it lies in the far hemisphere of the reference (the previous output of
 * this blend, else the first owning input), then normalized. Weights are divided by their
 * sum over the owners of that joint, so a joint one input owns comes whole from it. A joint
 * whose owners' weights sum to zero (or are not finite) takes its first owner. Additive
 * inputs then add their difference from the rest pose, scaled by their weight, on top.
 * A joint nobody owns keeps the rest pose.
 */
import { qNormalize } from '../math/quat.ts';
import type { SkeletonDef } from '../skeleton/index.ts';
import { karcherRefine } from './karcher.ts';
import type { Pose } from './pose.ts';

/** What one blend node's inputs contribute, fixed at bind time. */
export interface BlendLayout {
  readonly nJoints: number;
  readonly nInputs: number;
  /** Per input: the joints it contributes, ascending. */
  readonly lists: readonly Int16Array[];
  /** Per input: its contribution as a mask (1 = contributes). */
  readonly masks: readonly Uint8Array[];
  /** Per input: 1 when additive. */
  readonly additive: Uint8Array;
  /** Per joint: the first non-additive input that owns it, or -1. */
  readonly firstOwner: Int16Array;
  /** Joints owned by at least one non-additive input, ascending. */
  readonly union: Int16Array;
  /** Gauss-Newton steps of the weighted geodesic mean after the linear average (0 = off). */
  readonly accurateSteps: number;
}

/** Scratch accumulators for one blend; one per worker is enough (blends run one at a time). */
export interface BlendScratch {
  readonly accT: Float64Array;
  readonly accR: Float64Array;
  readonly wsum: Float64Array;
  /** 3 floats for the Karcher step's rotation vector and 8 for two quaternions. */
  readonly tmp: Float64Array;
}

/**
 * Builds a blend layout from each input's contribution mask. Bind-time: allocates.
 * `accurateSteps` > 0 selects the accurate mode (3 is plenty up to 90 degrees of spread).
 */
export function createBlendLayout(
  masks: readonly Uint8Array[], additive: readonly boolean[], accurateSteps = 0,
): BlendLayout {
  const nInputs = masks.length;
  const nJoints = nInputs > 0 ? masks[0].length : 0;
  const firstOwner = new Int16Array(nJoints).fill(-1);
  const unionMask = new Uint8Array(nJoints);
  const lists: Int16Array[] = [];
  for (let i = 0; i < nInputs; i++) {
    const m = masks[i];
    if (m.length !== nJoints) throw new Error('[pose] blend input masks differ in joint count');
    let count = 0;
    for (let j = 0; j < nJoints; j++) count += m[j] === 1 ? 1 : 0;
    const list = new Int16Array(count);
    let k = 0;
    for (let j = 0; j < nJoints; j++) {
      if (m[j] !== 1) continue;
      list[k++] = j;
      if (!additive[i]) {
        unionMask[j] = 1;
        if (firstOwner[j] < 0) firstOwner[j] = i;
      }
    }
    lists.push(list);
  }
  let nu = 0;
  for (let j = 0; j < nJoints; j++) nu += unionMask[j];
  const union = new Int16Array(nu);
  for (let j = 0, k = 0; j < nJoints; j++) if (unionMask[j] === 1) union[k++] = j;
  return {
    nJoints, nInputs, lists, masks: masks.map((m) => m.slice()),
    additive: Uint8Array.from(additive, (a) => (a ? 1 : 0)),
    firstOwner, union, accurateSteps,
  };
}

/** Scratch for blends of up to `nJoints` joints. Bind-time: allocates. */
export function createBlendScratch(nJoints: number): BlendScratch {
  return {
    accT: new Float64Array(3 * nJoints),
    accR: new Float64Array(4 * nJoints),
    wsum: new Float64Array(nJoints),
    tmp: new Float64Array(16),
  };
}

/**
 * Blends `inputs` (ordered as in the layout) with `weights` into `out`.
 * `refValid` says whether `out.r` holds this blend's previous output (the hemisphere
 * reference); when false the first owning input is the reference. `out` must not be one
 * of the inputs. Writes `out.t`, `out.r` for the union of contributions and the
 * additive joints, and `out.channels`. Allocates: no.
 */
export function blendPoses(
  out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, layout: BlendLayout,
  scratch: BlendScratch, rest: SkeletonDef, refValid: boolean,
): void {
  blendLinearJs(out, inputs, weights, layout, scratch, refValid);
  blendPostLinear(out, inputs, weights, layout, scratch, rest);
}

/**
 * The linear pass: the normalized weighted average over the union joints (the part the
 * WebAssembly kernel replaces, see wasm/blend.wat). Allocates: no.
 */
function blendLinearJs(
  out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, layout: BlendLayout,
  scratch: BlendScratch, refValid: boolean,
): void {
  const union = layout.union, firstOwner = layout.firstOwner;
  const accT = scratch.accT, accR = scratch.accR, wsum = scratch.wsum;
  const ot = out.t, or = out.r;
  if (!refValid) {
    for (let k = 0; k < union.length; k++) {
      const j = union[k], j4 = 4 * j;
      const src = inputs[firstOwner[j]].r;
      or[j4] = src[j4]; or[j4 + 1] = src[j4 + 1]; or[j4 + 2] = src[j4 + 2]; or[j4 + 3] = src[j4 + 3];
    }
  }
  wsum.fill(0);
  accT.fill(0);
  accR.fill(0);
  for (let i = 0; i < layout.nInputs; i++) {
    const w = weights[i];
    if (layout.additive[i] === 1 || !(w > 0) || w === Infinity) continue;
    accumulateInput(inputs[i], layout.lists[i], w, or, accT, accR, wsum);
  }
  for (let k = 0; k < union.length; k++) {
    const j = union[k];
    const s = wsum[j];
    const j3 = 3 * j, j4 = 4 * j;
    const x = accR[j4], y = accR[j4 + 1], z = accR[j4 + 2], w = accR[j4 + 3];
    const len2 = x * x + y * y + z * z + w * w;
    if (s > 0 && len2 > 1e-24) {
      const inv = 1 / s;
      ot[j3] = accT[j3] * inv; ot[j3 + 1] = accT[j3 + 1] * inv; ot[j3 + 2] = accT[j3 + 2] * inv;
      const q = 1 / Math.sqrt(len2);
      or[j4] = x * q; or[j4 + 1] = y * q; or[j4 + 2] = z * q; or[j4 + 3] = w * q;
    } else {
      const src = inputs[firstOwner[j]];
      ot[j3] = src.t[j3]; ot[j3 + 1] = src.t[j3 + 1]; ot[j3 + 2] = src.t[j3 + 2];
      or[j4] = src.r[j4]; or[j4 + 1] = src.r[j4 + 1]; or[j4 + 2] = src.r[j4 + 2]; or[j4 + 3] = src.r[j4 + 3];
    }
  }
}

/**
 * The steps of {@link blendPoses} after its linear pass, on `out` as that pass left it: the
 * accurate mode's Gauss-Newton steps (when `layout.accurateSteps` > 0), the scalar channels,
 * then the additive inputs. Lets another linear pass (the WebAssembly kernel) share them.
 * Writes `out.r` (union and additive joints), `out.t` (additive joints), `out.channels` and
 * `out.hasChannel`. Allocates: no.
 */
export function blendPostLinear(
  out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, layout: BlendLayout,
  scratch: BlendScratch, rest: SkeletonDef,
): void {
  blendAccurateAndChannels(out, inputs, weights, layout, scratch);
  blendAdditiveInputs(out, inputs, weights, layout, scratch, rest);
}

/**
 * The first steps of {@link blendPostLinear}: the accurate mode's Gauss-Newton steps (when
 * `layout.accurateSteps` > 0), then the scalar channels. What the WebAssembly blend runs in JS
 * between its linear and additive kernels. Writes `out.r` (union joints), `out.channels` and
 * `out.hasChannel`. Allocates: no.
 */
export function blendAccurateAndChannels(
  out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, layout: BlendLayout, scratch: BlendScratch,
): void {
  if (layout.accurateSteps > 0) karcherRefine(out, inputs, weights, layout, scratch);
  blendChannels(out, inputs, weights, layout);
}

/**
 * The last step of {@link blendPostLinear}: joints only additive inputs own reset to rest,
 * then each additive input with a weight > 0 applied on top, in input order (the part the
 * WebAssembly additive kernel replaces, see wasm/additive.wat). Allocates: no.
 */
function blendAdditiveInputs(
  out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, layout: BlendLayout,
  scratch: BlendScratch, rest: SkeletonDef,
): void {
  // Joints only additive inputs own start from rest each call; else the layer compounds.
  for (let i = 0; i < layout.nInputs; i++) {
    if (layout.additive[i] === 1) restUnowned(out, layout.lists[i], layout.firstOwner, rest);
  }
  for (let i = 0; i < layout.nInputs; i++) {
    const w = weights[i];
    if (layout.additive[i] !== 1 || !(w > 0)) continue;
    applyAdditive(out, inputs[i], layout.lists[i], w > 1 ? 1 : w, rest, scratch.tmp);
  }
}

/** Adds one input's weighted joints into the accumulators, hemisphere-aligned to `ref`. */
function accumulateInput(
  input: Pose, list: Int16Array, w: number, ref: Float32Array,
  accT: Float64Array, accR: Float64Array, wsum: Float64Array,
): void {
  const it = input.t, ir = input.r;
  for (let k = 0; k < list.length; k++) {
    const j = list[k];
    const j3 = 3 * j, j4 = 4 * j;
    const x = ir[j4], y = ir[j4 + 1], z = ir[j4 + 2], qw = ir[j4 + 3];
    const d = x * ref[j4] + y * ref[j4 + 1] + z * ref[j4 + 2] + qw * ref[j4 + 3];
    const s = d < 0 ? -w : w;
    accR[j4] += x * s; accR[j4 + 1] += y * s; accR[j4 + 2] += z * s; accR[j4 + 3] += qw * s;
    accT[j3] += it[j3] * w; accT[j3 + 1] += it[j3 + 1] * w; accT[j3 + 2] += it[j3 + 2] * w;
    wsum[j] += w;
  }
}

/** Writes the rest pose into the listed joints that no non-additive input owns. */
function restUnowned(out: Pose, list: Int16Array, firstOwner: Int16Array, rest: SkeletonDef): void {
  const rt = rest.restT, rr = rest.restR, ot = out.t, or = out.r;
  for (let k = 0; k < list.length; k++) {
    const j = list[k];
    if (firstOwner[j] >= 0) continue;
    const j3 = 3 * j, j4 = 4 * j;
    ot[j3] = rt[j3]; ot[j3 + 1] = rt[j3 + 1]; ot[j3 + 2] = rt[j3 + 2];
    or[j4] = rr[j4]; or[j4 + 1] = rr[j4 + 1]; or[j4 + 2] = rr[j4 + 2]; or[j4 + 3] = rr[j4 + 3];
  }
}

/**
 * out = out * (rest^-1 * input)^w and out.t += w * (input.t - rest.t) on the listed joints,
 * the additive layer of three.js and Unity (the power is an exact slerp from the identity).
 */
function applyAdditive(
  out: Pose, input: Pose, list: Int16Array, w: number, rest: SkeletonDef, tmp: Float64Array,
): void {
  const rt = rest.restT, rr = rest.restR, ot = out.t, or = out.r, it = input.t, ir = input.r;
  for (let k = 0; k < list.length; k++) {
    const j = list[k];
    const j3 = 3 * j, j4 = 4 * j;
    ot[j3] += w * (it[j3] - rt[j3]);
    ot[j3 + 1] += w * (it[j3 + 1] - rt[j3 + 1]);
    ot[j3 + 2] += w * (it[j3 + 2] - rt[j3 + 2]);
    // delta = conj(rest) * input
    const ax = -rr[j4], ay = -rr[j4 + 1], az = -rr[j4 + 2], aw = rr[j4 + 3];
    const bx = ir[j4], by = ir[j4 + 1], bz = ir[j4 + 2], bw = ir[j4 + 3];
    let dx = ax * bw + aw * bx + ay * bz - az * by;
    let dy = ay * bw + aw * by + az * bx - ax * bz;
    let dz = az * bw + aw * bz + ax * by - ay * bx;
    let dw = aw * bw - ax * bx - ay * by - az * bz;
    if (dw < 0) { dx = -dx; dy = -dy; dz = -dz; dw = -dw; }
    // delta^w, a slerp from the identity: nlerp with its parameter corrected by Zeux
    // Kapoulkine's fit ("Approximating slerp", 2015), within 0.05 degrees of the exact power
    // at every angle and weight (tests/core/pose/blend-additive.test.ts) for the cost of a few
    // multiplies instead of atan2, sin and cos. The normalization happens after the product.
    const d = dw;
    const ca = 1.0904 + d * (-3.2452 + d * (3.55645 - d * 1.43519));
    const cb = 0.848013 + d * (-1.06021 + d * 0.215638);
    const h = w - 0.5;
    const wt = w + w * h * (w - 1) * (ca * h * h + cb);
    dx *= wt; dy *= wt; dz *= wt; dw = 1 - wt + wt * dw;
    // out = out * delta^w
    const ox = or[j4], oy = or[j4 + 1], oz = or[j4 + 2], ow = or[j4 + 3];
    tmp[0] = ox * dw + ow * dx + oy * dz - oz * dy;
    tmp[1] = oy * dw + ow * dy + oz * dx - ox * dz;
    tmp[2] = oz * dw + ow * dz + ox * dy - oy * dx;
    tmp[3] = ow * dw - ox * dx - oy * dy - oz * dz;
    qNormalize(or, j4, tmp, 0);
  }
}

/** Scalar channels: the weighted mean over the non-additive inputs that own each channel. */
function blendChannels(out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, layout: BlendLayout): void {
  const nc = out.channels.length;
  for (let c = 0; c < nc; c++) {
    let sum = 0, wsum = 0, first = -1;
    for (let i = 0; i < layout.nInputs; i++) {
      const input = inputs[i];
      if (layout.additive[i] === 1 || input.hasChannel[c] !== 1) continue;
      if (first < 0) first = i;
      const w = weights[i];
      if (!(w > 0) || w === Infinity) continue;
      sum += input.channels[c] * w;
      wsum += w;
    }
    if (wsum > 0) out.channels[c] = sum / wsum;
    else if (first >= 0) out.channels[c] = inputs[first].channels[c];
    out.hasChannel[c] = first >= 0 ? 1 : 0;
  }
}
