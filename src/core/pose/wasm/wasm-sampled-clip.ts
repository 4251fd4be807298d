/**
 * The WebAssembly SampledClip: samples through the arena's SIMD kernel, with the same values
 * as the JS sampleClip bit for bit. The coordinator hands these out when its poses live in a
 * wasm arena. A choreographer's own scratch poses (plain typed arrays, outside the arena)
 * are sampled by the JS function instead: the same values, so results never depend on where
 * a pose lives.
 */
import { sampleClip, type BoundClip, type SampledClip } from '../../clip/index.ts';
import type { Pose } from '../pose.ts';
import type { WasmClip } from './wasm-clip-skin.ts';
import type { WasmPose, WasmPoseArena } from './wasm-pose-arena.ts';

/** A bound clip copied into a wasm arena (once per BoundClip; the arena caches it). */
export class WasmSampledClip implements SampledClip {
  private readonly wclip: WasmClip;

  constructor(readonly bound: BoundClip, private readonly arena: WasmPoseArena) {
    this.wclip = arena.bindClip(bound);
  }

  /** Samples at `at.time` into `out` (the SIMD kernel when `out` is a pose of this arena). Allocates: no. */
  sample(at: { readonly time: number }, out: Pose): void {
    if ((out as Partial<WasmPose>).arenaKey === this.wclip.arenaKey) this.arena.sampleClip(this.wclip, at, out);
    else sampleClip(this.bound, at, out);
  }
}

/** Arena bytes that binding `clip` with `nTargets` channels takes at most (keys, table). */
export function wasmClipBytes(nFrames: number, nJoints: number, hasT: boolean): number {
  return 64 + nFrames * nJoints * (hasT ? 28 : 16) + 16 + 8 * nJoints;
}
