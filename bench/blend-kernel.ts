/**
 * The blend kernels side by side: blendPoses (JS) against blendPosesWasm (the WebAssembly
 * SIMD linear pass, then the same JS post-linear steps), on a crowd of characters that each
 * blend k full-body inputs. The bar: 1000 characters x 32 joints x 6 inputs under
 * 2 ms a frame on one core, cost linear in k.
 *
 *   node --import tsx bench/blend-kernel.ts [--seconds S]
 */
import { performance } from 'node:perf_hooks';
import { pathToFileURL } from 'node:url';
import {
  blendPoses, createBlendLayout, createBlendScratch, type Pose,
} from '../src/core/pose/index.ts';
import { blendPosesWasm, createWasmPoseArena } from '../src/core/pose/wasm/index.ts';
import { createRng } from '../src/core/world/index.ts';
import {
  createReferenceHumanoid, createSkeletonDef, type JointSpec, type SkeletonDef,
} from '../src/core/skeleton/index.ts';

/** Options for {@link measureBlendKernels}. */
export interface BlendKernelBenchOptions {
  /** Characters blended per frame. Default 1000. */
  characters?: number;
  /** Joints per skeleton: 32 is the reference humanoid, other counts a chain. Default 32. */
  joints?: number;
  /** Input counts to measure. Default [1, 3, 6, 8]. */
  ks?: number[];
  /** Measuring time per k, both kernels together, after warm-up. Default 1. */
  seconds?: number;
}

/** Milliseconds per frame (best round's median), scaled to 1000 characters. */
export interface BlendKernelTiming {
  k: number;
  jsMsPer1000: number;
  wasmMsPer1000: number;
}

/** The project's seeded stream (sfc32) as a function, for the fixtures below. */
function seeded(seed: number): () => number {
  const rng = createRng(seed);
  return () => rng.next();
}

function makeSkeleton(joints: number): SkeletonDef {
  if (joints === 32) return createReferenceHumanoid();
  const specs: JointSpec[] = [];
  for (let j = 0; j < joints; j++) specs.push({ name: `j${j}`, parent: j === 0 ? null : `j${j - 1}`, t: [0, 0.1, 0] });
  return createSkeletonDef(specs);
}

/** A rotation of `angle` radians about a uniformly random axis, into q. */
function randomRotation(rng: () => number, angle: number, q: Float64Array): void {
  const z = 2 * rng() - 1, phi = 2 * Math.PI * rng(), r = Math.sqrt(1 - z * z);
  const s = Math.sin(angle / 2);
  q[0] = r * Math.cos(phi) * s; q[1] = r * Math.sin(phi) * s; q[2] = z * s; q[3] = Math.cos(angle / 2);
}

/** out[o..o+3] = a * b (x y z w). */
function mulInto(out: Float32Array, o: number, a: Float64Array, b: Float64Array): void {
  out[o] = a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1];
  out[o + 1] = a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0];
  out[o + 2] = a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3];
  out[o + 3] = a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2];
}

function median(xs: number[]): number {
  const s = xs.slice().sort((a, b) => a - b);
  return s[s.length >> 1];
}

/** Runs `frame` repeatedly for `seconds`, pushing each frame's milliseconds. */
function timeFrames(frame: () => void, seconds: number, into: number[]): void {
  const end = performance.now() + seconds * 1000;
  let now = performance.now();
  do {
    frame();
    const t = performance.now();
    into.push(t - now);
    now = t;
  } while (now < end);
}

/**
 * Builds `characters` characters of `joints` joints with k full-body inputs each (distinct
 * rotations within 60 degrees of each other, weights between 0.2 and 0.4), warms up, then
 * times both kernels in 5 alternating rounds on the same poses; returns, per k, the best
 * round's median ms per frame, scaled to 1000 characters. Bench-only: allocates freely.
 */
export function measureBlendKernels(options: BlendKernelBenchOptions = {}): BlendKernelTiming[] {
  const nChars = options.characters ?? 1000, nJoints = options.joints ?? 32;
  const ks = options.ks ?? [1, 3, 6, 8], seconds = options.seconds ?? 1;
  const skeleton = makeSkeleton(nJoints);
  const results: BlendKernelTiming[] = [];
  for (const k of ks) {
    const rng = seeded(1000 + k);
    const poseBytes = (16 * nJoints + 4 * (3 * nJoints + 1) + nJoints + 15) & ~15;
    const arena = createWasmPoseArena({ capacityBytes: nChars * (k + 2) * poseBytes + 16 * 1024 });
    const full = new Uint8Array(nJoints).fill(1);
    const layout = createBlendLayout(Array.from({ length: k }, () => full), Array.from({ length: k }, () => false));
    const wl = arena.bindLayout(layout);
    const scratch = createBlendScratch(nJoints);
    const inputs: Pose[][] = [], outJs: Pose[] = [], outWasm: Pose[] = [], weights: Float64Array[] = [];
    const base = new Float64Array(4), delta = new Float64Array(4);
    for (let c = 0; c < nChars; c++) {
      const list: Pose[] = [];
      for (let i = 0; i < k; i++) list.push(arena.allocPose(skeleton));
      for (let j = 0; j < nJoints; j++) {
        randomRotation(rng, Math.PI * rng(), base);
        for (let i = 0; i < k; i++) {
          randomRotation(rng, (Math.PI / 6) * rng(), delta); // each within 30 degrees of base
          mulInto(list[i].r, 4 * j, base, delta);
          for (let a = 0; a < 3; a++) list[i].t[3 * j + a] += 0.05 * (2 * rng() - 1);
        }
      }
      inputs.push(list);
      outJs.push(arena.allocPose(skeleton));
      outWasm.push(arena.allocPose(skeleton));
      weights.push(Float64Array.from({ length: k }, () => 0.2 + 0.2 * rng()));
    }
    for (let c = 0; c < nChars; c++) {
      blendPoses(outJs[c], inputs[c], weights[c], layout, scratch, skeleton, false);
      blendPosesWasm(arena, wl, outWasm[c], inputs[c], weights[c], layout, scratch, skeleton, false);
    }
    const frameJs = (): void => {
      for (let c = 0; c < nChars; c++) blendPoses(outJs[c], inputs[c], weights[c], layout, scratch, skeleton, true);
    };
    const frameWasm = (): void => {
      for (let c = 0; c < nChars; c++) {
        blendPosesWasm(arena, wl, outWasm[c], inputs[c], weights[c], layout, scratch, skeleton, true);
      }
    };
    const warm: number[] = [];
    timeFrames(frameJs, 0.25, warm);
    timeFrames(frameWasm, 0.25, warm);
    // Best of the rounds' medians: a round that shared its core with another process is
    // slower, never faster, so the best round is the closest to an idle core.
    let js = Infinity, wasm = Infinity;
    const rounds = 5, slice = seconds / (2 * rounds), frames: number[] = [];
    for (let r = 0; r < rounds; r++) {
      frames.length = 0;
      timeFrames(frameJs, slice, frames);
      js = Math.min(js, median(frames));
      frames.length = 0;
      timeFrames(frameWasm, slice, frames);
      wasm = Math.min(wasm, median(frames));
    }
    const scale = 1000 / nChars;
    results.push({ k, jsMsPer1000: js * scale, wasmMsPer1000: wasm * scale });
    arena.dispose();
  }
  return results;
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const at = process.argv.indexOf('--seconds');
  const seconds = at > 0 ? Number(process.argv[at + 1]) : 1;
  const rows = measureBlendKernels({ ks: [1, 2, 3, 4, 5, 6, 7, 8], seconds });
  console.log('blend kernels, 1000 characters x 32 joints, ms per frame (best of 5 round medians, one core)');
  console.log('   k   js ms   wasm ms   js/wasm');
  for (const r of rows) {
    console.log(
      `${String(r.k).padStart(4)} ${r.jsMsPer1000.toFixed(3).padStart(7)} ${r.wasmMsPer1000.toFixed(3).padStart(9)}`
      + ` ${(r.jsMsPer1000 / r.wasmMsPer1000).toFixed(2).padStart(9)}`,
    );
  }
}
