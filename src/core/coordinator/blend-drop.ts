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
