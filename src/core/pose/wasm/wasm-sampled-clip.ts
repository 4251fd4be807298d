/**
 * The WebAssembly SampledClip: samples through the arena's SIMD kernel, with the same values
 * as the JS sampleClip bit for bit. The coordinator hands these out when its poses live in a
 * wasm arena.
 */
import type { BoundClip, SampledClip } from '../../clip/index.ts';
import type { Pose } from '../pose.ts';
import type { WasmClip } from './wasm-clip-skin.ts';
import type { WasmPoseArena } from './wasm-pose-arena.ts';

/** A bound clip copied into a wasm arena (once per BoundClip; the arena caches it). */
export class WasmSampledClip implements SampledClip {
  private readonly wclip: WasmClip;

  constructor(readonly bound: BoundClip, private readonly arena: WasmPoseArena) {
    this.wclip = arena.bindClip(bound);
  }

  /** Samples at `at.time` into `out`, a pose of this arena. Allocates: no. */
  sample(at: { readonly time: number }, out: Pose): void {
    this.arena.sampleClip(this.wclip, at, out);
  }
}

/** Arena bytes that binding `clip` with `nTargets` channels takes at most (keys, table). */
export function wasmClipBytes(nFrames: number, nJoints: number, hasT: boolean): number {
  return 64 + nFrames * nJoints * (hasT ? 28 : 16) + 16 + 8 * nJoints;
}
