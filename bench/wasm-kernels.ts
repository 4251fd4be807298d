/**
 * Clip sampling and world + skinning matrices, JS against the wasm arena's kernels, on a crowd
 * of reference humanoids (32 joints): each character samples the four bench clips (all 32
 * joints, hips translation too) at its own time, then computes its world and skinning
 * matrices from one of the sampled poses. Both sides produce the same bits (checked first).
 *
 *   node --expose-gc --import tsx bench/wasm-kernels.ts [--seconds S] [--characters N]
 */
import { performance } from 'node:perf_hooks';
import { pathToFileURL } from 'node:url';
import { getHeapSpaceStatistics } from 'node:v8';
import { bindClip, sampleClip, type BoundClip } from '../src/core/clip/index.ts';
import { createPose, type Pose } from '../src/core/pose/index.ts';
import { createWasmPoseArena, type WasmClip, type WasmMatrices } from '../src/core/pose/wasm/index.ts';
import {
  computeRestInverseBind, computeSkinningMatrices, computeWorldMatrices, createReferenceHumanoid,
} from '../src/core/skeleton/index.ts';
import { makeBenchClip } from './blend-clips.ts';

const DT = 1 / 60;
const CLIPS_PER_CHARACTER = 4;

/** Options for {@link measureSampleAndSkin}. */
export interface SampleAndSkinBenchOptions {
  /** Characters per frame. Default 1000. */
  characters?: number;
  /** Measuring time per kernel and side, after warm-up. Default 1. */
  seconds?: number;
}

/** Microseconds per 32-joint clip sample and per 32-joint skinning (world + skin matrices). */
export interface SampleAndSkinTiming {
  characters: number;
  jsSampleUs: number;
  wasmSampleUs: number;
  jsSkinUs: number;
  wasmSkinUs: number;
  /** Both sides wrote the same bits (clip poses, world and skinning matrices). */
  bitsEqual: boolean;
  /**
   * JS heap bytes the warm wasm frame (both kernels, every character) allocated per call: the
   * growth of V8's young generation over 2 frames (too few to fill it), with --expose-gc (else
   * NaN). A boxed double per call would show as 16 or more; a few tenths is V8's own noise.
   */
  wasmHeapBytesPerCall: number;
}

function median(xs: number[]): number {
  const s = xs.slice().sort((a, b) => a - b);
  return s[s.length >> 1];
}

/** Best of 5 rounds' medians of `frame`'s milliseconds, run for `seconds` in all. */
function bestMedianMs(frame: () => void, seconds: number): number {
  let best = Infinity;
  const rounds = 5, frames: number[] = [];
  for (let r = 0; r < rounds; r++) {
    (globalThis as { gc?: () => void }).gc?.();
    frames.length = 0;
    const end = performance.now() + (seconds * 1000) / rounds;
    let now = performance.now();
    do {
      frame();
      const t = performance.now();
      frames.push(t - now);
      now = t;
    } while (now < end);
    best = Math.min(best, median(frames));
  }
  return best;
}

function youngBytes(): number {
  let used = 0;
  for (const space of getHeapSpaceStatistics()) if (space.space_name === 'new_space') used += space.space_used_size;
  return used;
}

/** Young-generation bytes `frame` allocates per call over `frames` frames (NaN without gc). */
function heapBytesPerCall(frame: () => void, frames: number, callsPerFrame: number): number {
  const gc = (globalThis as { gc?: () => void }).gc;
  if (gc === undefined) return Number.NaN;
  frame();
  gc();
  const before = youngBytes();
  for (let f = 0; f < frames; f++) frame();
  return Math.max(0, youngBytes() - before) / (frames * callsPerFrame);
}

function sameBits(a: Float32Array, b: Float32Array): boolean {
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}

/**
 * Builds the crowd on both sides, checks that they agree bit for bit, then times each kernel
 * (JS, then wasm, each warmed up first). Bench-only: allocates freely.
 */
export function measureSampleAndSkin(options: SampleAndSkinBenchOptions = {}): SampleAndSkinTiming {
  const n = options.characters ?? 1000, seconds = options.seconds ?? 1;
  const skeleton = createReferenceHumanoid();
  const nj = skeleton.parents.length;
  const bounds: BoundClip[] = [];
  for (let k = 0; k < CLIPS_PER_CHARACTER; k++) bounds.push(bindClip(makeBenchClip(skeleton, `clip-${k}`, k + 1, 25), skeleton));
  const inverseBind = computeRestInverseBind(skeleton);
  const poseBytes = (16 * nj + 4 * (3 * nj + 1) + nj + 15) & ~15;
  const arena = createWasmPoseArena({ capacityBytes: n * (CLIPS_PER_CHARACTER * poseBytes + 128 * nj) + (1 << 20) });
  const wclips: WasmClip[] = bounds.map((b) => arena.bindClip(b));
  const wskel = arena.bindSkeleton(skeleton, inverseBind);
  const scratchM = new Float32Array(16);
  const times: { time: number }[] = [];
  const jsPoses: Pose[][] = [], wasmPoses: Pose[][] = [];
  const jsWorld: Float32Array[] = [], jsSkin: Float32Array[] = [], wasmWorld: WasmMatrices[] = [], wasmSkin: WasmMatrices[] = [];
  for (let i = 0; i < n; i++) {
    times.push({ time: (i * 0.013) % 2 });
    jsPoses.push(bounds.map(() => createPose(skeleton)));
    wasmPoses.push(bounds.map(() => arena.allocPose(skeleton)));
    jsWorld.push(new Float32Array(16 * nj)); jsSkin.push(new Float32Array(16 * nj));
    wasmWorld.push(arena.allocMatrices(nj)); wasmSkin.push(arena.allocMatrices(nj));
  }
  const sampleJs = (): void => {
    for (let i = 0; i < n; i++) {
      const at = times[i], poses = jsPoses[i];
      for (let k = 0; k < CLIPS_PER_CHARACTER; k++) sampleClip(bounds[k], at, poses[k]);
      at.time += DT;
    }
  };
  const sampleWasm = (): void => {
    for (let i = 0; i < n; i++) {
      const at = times[i], poses = wasmPoses[i];
      for (let k = 0; k < CLIPS_PER_CHARACTER; k++) arena.sampleClip(wclips[k], at, poses[k]);
      at.time += DT;
    }
  };
  const skinJs = (): void => {
    for (let i = 0; i < n; i++) {
      const pose = jsPoses[i][0];
      computeWorldMatrices(skeleton, pose.t, pose.r, jsWorld[i], scratchM);
      computeSkinningMatrices(nj, jsWorld[i], inverseBind, jsSkin[i]);
    }
  };
  const skinWasm = (): void => {
    for (let i = 0; i < n; i++) arena.skinningMatrices(wskel, wasmPoses[i][0], wasmWorld[i], wasmSkin[i]);
  };

  // the same inputs on both sides, then compare every output
  sampleJs();
  for (const at of times) at.time -= DT;
  sampleWasm();
  skinJs();
  skinWasm();
  let bitsEqual = true;
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < CLIPS_PER_CHARACTER; k++) {
      bitsEqual &&= sameBits(jsPoses[i][k].r, wasmPoses[i][k].r) && sameBits(jsPoses[i][k].t, wasmPoses[i][k].t);
    }
    bitsEqual &&= sameBits(jsWorld[i], wasmWorld[i].m) && sameBits(jsSkin[i], wasmSkin[i].m);
  }

  const samples = n * CLIPS_PER_CHARACTER, us = 1000;
  bestMedianMs(sampleJs, 0.25);
  const jsSampleUs = (bestMedianMs(sampleJs, seconds) * us) / samples;
  bestMedianMs(sampleWasm, 0.25);
  const wasmSampleUs = (bestMedianMs(sampleWasm, seconds) * us) / samples;
  bestMedianMs(skinJs, 0.25);
  const jsSkinUs = (bestMedianMs(skinJs, seconds) * us) / n;
  bestMedianMs(skinWasm, 0.25);
  const wasmSkinUs = (bestMedianMs(skinWasm, seconds) * us) / n;
  const wasmFrame = (): void => { sampleWasm(); skinWasm(); };
  const wasmHeapBytesPerCall = heapBytesPerCall(wasmFrame, 2, n * (CLIPS_PER_CHARACTER + 1));
  arena.dispose();
  return { characters: n, jsSampleUs, wasmSampleUs, jsSkinUs, wasmSkinUs, bitsEqual, wasmHeapBytesPerCall };
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const arg = (name: string, fallback: number): number => {
    const at = process.argv.indexOf(name);
    return at > 0 ? Number(process.argv[at + 1]) : fallback;
  };
  const r = measureSampleAndSkin({ characters: arg('--characters', 1000), seconds: arg('--seconds', 1) });
  console.log(`clip sampling and skinning, ${r.characters} characters x 32 joints, us per call (best of 5 round medians, one core)`);
  console.log('                                js us   wasm us   js/wasm');
  const row = (name: string, js: number, wasm: number): string =>
    `${name.padEnd(30)} ${js.toFixed(3).padStart(6)} ${wasm.toFixed(3).padStart(9)} ${(js / wasm).toFixed(2).padStart(9)}`;
  console.log(row('clip sample (32 joints)', r.jsSampleUs, r.wasmSampleUs));
  console.log(row('world + skinning (32 joints)', r.jsSkinUs, r.wasmSkinUs));
  console.log(`bit for bit equal: ${r.bitsEqual}`);
  console.log(`wasm JS-heap bytes allocated per call: ${r.wasmHeapBytesPerCall.toFixed(3)}`);
  if (!r.bitsEqual || r.wasmHeapBytesPerCall > 2) process.exitCode = 1;
}
