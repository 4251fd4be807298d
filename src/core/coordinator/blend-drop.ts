/**
 * Level of detail inside a blend: inputs that a frame need not read.
 *
 * An input is dropped when the choreographer that wrote it is bypassed (its share is below
 * the LOD threshold: a generator keeps a stale shadow that carries next to no weight, a
 * transformer's shadow is a copy of its input) or passive (a transformer that reports its
 * shadow equal to its input this frame, such as an idle ragdoll). A transformer's copy brings
 * nothing its own input does not already bring to the same blend, so dropping it changes the
 * result only by rounding; a bypassed generator's stale shadow is dropped as the design's
 * level of detail says (DESIGN.md section 4: below the threshold it does not take part).
 *
 * What a set of dropped inputs means for a blend is worked out once per set (the set changes
 * when parameters cross the threshold or a ragdoll starts or ends, not per frame):
 * - DROP_NONE: blend every input (a dropped input would leave a joint no other input owns, or
 *   nothing would be left).
 * - DROP_WEIGHTS: blend the rest, with the dropped inputs' weights set to zero.
 * - k >= 0: only input k is left and it owns every joint of the blend: copy it (no blend).
 */
import type { BlendLayout } from '../pose/index.ts';
import type { CompiledGraph } from '../posegraph/index.ts';
import type { Choreographer } from './choreographer.ts';

/** Blend every input. */
export const DROP_NONE = -1;
/** Blend with the dropped inputs' weights at zero. */
export const DROP_WEIGHTS = -2;

/**
 * The plan for `layout` when the inputs in bit set `dropped` (bit k = input k) are dropped.
 * `scratch` is a joint mask of the layout's size. Allocates: no.
 */
export function planBlendDrop(layout: BlendLayout, dropped: number, scratch: Uint8Array): number {
  const n = layout.nInputs;
  if (dropped === 0) return DROP_NONE;
  // The joints the kept non-additive inputs own; an additive input that is kept needs a
  // real blend.
  scratch.fill(0);
  let kept = -1, nKept = 0, keptAdditive = false;
  for (let k = 0; k < n; k++) {
    if ((dropped & (1 << k)) !== 0) continue;
    nKept++;
    kept = k;
    if (layout.additive[k] === 1) { keptAdditive = true; continue; }
    const list = layout.lists[k];
    for (let i = 0; i < list.length; i++) scratch[list[i]] = 1;
  }
  if (nKept === 0) return DROP_NONE;
  // Every joint of the blend must still have an owner.
  const union = layout.union;
  for (let i = 0; i < union.length; i++) if (scratch[union[i]] === 0) return DROP_NONE;
  if (nKept === 1 && !keptAdditive) return kept;
  return DROP_WEIGHTS;
}

/** Blend inputs past this index are never dropped (the dropped set is a 32-bit set). */
const MAX_DROP_INPUTS = 30;

/** What a blend reads this frame: a copy of one input, or a blend with `weights`. */
export interface BlendChoice {
  /** The input to copy, or -1: blend with `weights`. */
  copy: number;
  weights: ArrayLike<number>;
}

/**
 * A coordinator's blend level of detail: per blend input, the choreographer that wrote it,
 * and per blend the plan for the dropped set it last saw. Bind-time: allocates; `choose`
 * does not.
 */
export class BlendDrop {
  /** Per blend input: the choreographer that wrote it, or -1. */
  private readonly inputChor: Int16Array[];
  /** Per choreographer: 1 for a transformer that can be passive. */
  private readonly canBePassive: Uint8Array;
  /** Per blend: the dropped set the plan is for (-1: none yet), and the plan. */
  private readonly bits: Int32Array;
  private readonly plans: Int32Array;
  private readonly zeroed: Float64Array[];
  private readonly scratch: Uint8Array;
  private readonly choice: BlendChoice = { copy: -1, weights: new Float64Array(0) };

  constructor(private readonly plan: CompiledGraph, private readonly chors: readonly Choreographer[]) {
    this.inputChor = plan.blends.map((b) => Int16Array.from(b.inputSlots, (s, k) => {
      const p = plan.slotProducers[s];
      return p.kind === 'choreographer' && k < MAX_DROP_INPUTS ? p.index : -1;
    }));
    this.canBePassive = Uint8Array.from(plan.choreographers, (c, i) => (c.inputSlot >= 0 && chors[i].passive !== undefined ? 1 : 0));
    this.bits = new Int32Array(plan.blends.length).fill(-1);
    this.plans = new Int32Array(plan.blends.length).fill(DROP_NONE);
    this.zeroed = plan.blends.map((b) => new Float64Array(b.inputSlots.length));
    this.scratch = new Uint8Array(plan.nJoints);
  }

  /** What blend i reads this frame, given its weights and the choreographers bypassed now. Allocates: no. */
  choose(i: number, weights: Float64Array, bypassed: Uint8Array): BlendChoice {
    const choice = this.choice;
    choice.copy = -1;
    choice.weights = weights;
    const dropped = this.dropped(i, bypassed);
    if (dropped === 0) return choice;
    if (dropped !== this.bits[i]) {
      this.bits[i] = dropped;
      this.plans[i] = planBlendDrop(this.plan.blends[i].layout, dropped, this.scratch);
    }
    const planned = this.plans[i];
    if (planned >= 0) {
      choice.copy = planned;
    } else if (planned === DROP_WEIGHTS) {
      const w = this.zeroed[i];
      let sum = 0;
      for (let k = 0; k < w.length; k++) {
        const v = (dropped & (1 << k)) !== 0 ? 0 : weights[k];
        w[k] = v;
        sum += v;
      }
      if (sum > 0) choice.weights = w;
    }
    return choice;
  }

  /** Bit set of blend i's inputs written by a bypassed or passive choreographer this frame. */
  private dropped(i: number, bypassed: Uint8Array): number {
    const ic = this.inputChor[i];
    let bits = 0;
    for (let k = 0; k < ic.length; k++) {
      const c = ic[k];
      if (c < 0) continue;
      if (bypassed[c] === 1 || (this.canBePassive[c] === 1 && this.chors[c].passive!())) bits |= 1 << k;
    }
    return bits;
  }
}
