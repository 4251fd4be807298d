/**
 * The whole blend with the WebAssembly kernels: the same result as blendPoses.
 */
import type { SkeletonDef } from '../../skeleton/index.ts';
import { blendAccurateAndChannels, type BlendLayout, type BlendScratch } from '../blend.ts';
import type { Pose } from '../pose.ts';
import type { WasmBlendLayout, WasmPoseArena } from './wasm-pose-arena.ts';

/**
 * `blendPoses` with its linear pass and its additive pass run by `arena`'s SIMD kernels, and
 * in between, in JS and in blendPostLinear's order, the accurate mode and the channels
 * (`blendAccurateAndChannels`). `wl` must be `arena.bindLayout(layout)`; `out` and the inputs
 * must be poses of `arena`. Arguments and result as blendPoses, bit for bit. Writes into
 * `out`. Allocates: no (the first call with a new `rest` copies its rest pose into the arena,
 * unless `bindLayout` was given it).
 */
export function blendPosesWasm(
  arena: WasmPoseArena, wl: WasmBlendLayout, out: Pose, inputs: readonly Pose[],
  weights: ArrayLike<number>, layout: BlendLayout, scratch: BlendScratch, rest: SkeletonDef,
  refValid: boolean,
): void {
  if (wl.layout !== layout) throw new Error('[pose] wasm blend layout was bound from another layout');
  arena.blendLinear(out, inputs, weights, wl, refValid);
  blendAccurateAndChannels(out, inputs, weights, layout, scratch);
  if (wl.additiveInputs.length > 0) arena.blendAdditive(out, inputs, weights, wl, rest);
}
