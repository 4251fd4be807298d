/**
 * The whole blend with the WebAssembly linear pass: the same result as blendPoses.
 */
import type { SkeletonDef } from '../../skeleton/index.ts';
import { blendPostLinear, type BlendLayout, type BlendScratch } from '../blend.ts';
import type { Pose } from '../pose.ts';
import type { WasmBlendLayout, WasmPoseArena } from './wasm-pose-arena.ts';

/**
 * `blendPoses` with its linear pass run by `arena`'s SIMD kernel, then the same
 * accurate mode, channels and additive inputs in JS (`blendPostLinear`). `wl` must be
 * `arena.bindLayout(layout)`; `out` and the non-additive inputs must be poses of `arena`.
 * Arguments and result as blendPoses (the linear pass matches it bit for bit). Writes into
 * `out`. Allocates: no.
 */
export function blendPosesWasm(
  arena: WasmPoseArena, wl: WasmBlendLayout, out: Pose, inputs: readonly Pose[],
  weights: ArrayLike<number>, layout: BlendLayout, scratch: BlendScratch, rest: SkeletonDef,
  refValid: boolean,
): void {
  if (wl.layout !== layout) throw new Error('[pose] wasm blend layout was bound from another layout');
  arena.blendLinear(out, inputs, weights, wl, refValid);
  blendPostLinear(out, inputs, weights, layout, scratch, rest);
}
