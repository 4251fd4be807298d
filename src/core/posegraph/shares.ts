/**
 * Effective shares (DESIGN.md section 4, paper 4.3): how much of each joint of the final pose
 * comes from each choreographer, computed from the blend weights alone (so it is
 * deterministic), by walking the plan back from the output.
 *
 * Two propagations run together:
 * - provenance: through a transformer, the joints it owns are credited to it and not to its
 *   input (it overwrote them); this is what the editor's per-bone view shows and how a
 *   choreographer learns that it is in full control of its joints;
 * - dependency: through a transformer, its input keeps its whole share, because the
 *   transformer computes from it (reach solves from the torso it was given). Level of detail
 *   uses this one, so an input a transformer needs is never bypassed.
 */
import type { CompiledGraph } from './compile.ts';

/** Preallocated share buffers for one compiled graph. */
export interface ShareState {
  /** Provenance share per slot and joint: slot * nJoints + joint. */
  readonly prov: Float32Array;
  /** Dependency share per slot and joint. */
  readonly dep: Float32Array;
  /** Provenance share per choreographer (plan order) and joint, over its own joints. */
  readonly choreographer: Float32Array;
  /** 1 where a choreographer's dependency share is below the LOD threshold on every joint it owns (never for one that owns none). */
  readonly bypassed: Uint8Array;
}

/** Allocates share buffers for `plan`. Bind-time. */
export function createShareState(plan: CompiledGraph): ShareState {
  return {
    prov: new Float32Array(plan.nSlots * plan.nJoints),
    dep: new Float32Array(plan.nSlots * plan.nJoints),
    choreographer: new Float32Array(plan.choreographers.length * plan.nJoints),
    bypassed: new Uint8Array(plan.choreographers.length),
  };
}

/**
 * Recomputes every share from the current blend input weights (`weights[k]` for input k of
 * the weight program) and marks choreographers below `plan.lodThreshold` as bypassed
 * (a threshold of 0 bypasses none). Writes `state`. Allocates: no.
 */
export function computeShares(plan: CompiledGraph, weights: Float64Array, state: ShareState): void {
  const n = plan.nJoints;
  const prov = state.prov, dep = state.dep;
  prov.fill(0);
  dep.fill(0);
  const o = plan.outputSlot * n;
  for (let j = 0; j < n; j++) {
    prov[o + j] = 1;
    dep[o + j] = 1;
  }
  // Slots are numbered in topological order, so every consumer of slot s has a larger number.
  for (let s = plan.nSlots - 1; s >= 0; s--) {
    const producer = plan.slotProducers[s];
    const so = s * n;
    if (producer.kind === 'filter') {
      addInto(prov, producer.inputSlot * n, prov, so, n);
      addInto(dep, producer.inputSlot * n, dep, so, n);
    } else if (producer.kind === 'choreographer') {
      const c = plan.choreographers[producer.index];
      const co = producer.index * n;
      const mask = c.mask;
      for (let j = 0; j < n; j++) state.choreographer[co + j] = mask[j] === 1 ? prov[so + j] : 0;
      if (producer.inputSlot >= 0) {
        const io = producer.inputSlot * n;
        for (let j = 0; j < n; j++) {
          dep[io + j] += dep[so + j];
          if (mask[j] !== 1) prov[io + j] += prov[so + j];
        }
      }
    } else {
      propagateBlend(plan, producer.index, weights, prov, dep, so, n);
    }
  }
  const threshold = plan.lodThreshold;
  for (let c = 0; c < plan.choreographers.length; c++) {
    const ch = plan.choreographers[c];
    const so = ch.slot * n;
    let max = 0, owns = 0;
    for (let j = 0; j < n; j++) {
      if (ch.mask[j] !== 1) continue;
      owns = 1;
      if (dep[so + j] > max) max = dep[so + j];
    }
    // A choreographer that owns no joints (a face driving only morph weights) is never
    // bypassed: its output is not a pose, so no share of the pose measures it.
    state.bypassed[c] = owns === 1 && max < threshold ? 1 : 0;
  }
}

function addInto(dst: Float32Array, d: number, src: Float32Array, s: number, n: number): void {
  for (let j = 0; j < n; j++) dst[d + j] += src[s + j];
}

function propagateBlend(
  plan: CompiledGraph, b: number, weights: Float64Array,
  prov: Float32Array, dep: Float32Array, so: number, n: number,
): void {
  const blend = plan.blends[b];
  const layout = blend.layout;
  const base = blend.weightBase;
  for (let j = 0; j < n; j++) {
    const ps = prov[so + j], ds = dep[so + j];
    if (ps === 0 && ds === 0) continue;
    let wsum = 0;
    for (let i = 0; i < layout.nInputs; i++) {
      if (layout.additive[i] === 1 || layout.masks[i][j] !== 1) continue;
      const w = weights[base + i];
      if (w > 0 && w !== Infinity) wsum += w;
    }
    const first = layout.firstOwner[j];
    for (let i = 0; i < layout.nInputs; i++) {
      if (layout.masks[i][j] !== 1) continue;
      const w = weights[base + i];
      let share: number;
      if (layout.additive[i] === 1) share = w > 0 ? (w > 1 ? 1 : w) : 0;
      else if (wsum > 0) share = w > 0 && w !== Infinity ? w / wsum : 0;
      else share = i === first ? 1 : 0;
      if (share === 0) continue;
      const io = blend.inputSlots[i] * n + j;
      prov[io] += ps * share;
      dep[io] += ds * share;
    }
  }
}
