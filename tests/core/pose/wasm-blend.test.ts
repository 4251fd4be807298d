import { readFileSync } from 'node:fs';
import { describe, expect, it, vi } from 'vitest';
import wabtInit from 'wabt';
import {
  blendPoses, createBlendLayout, createBlendScratch, createPose, type BlendLayout, type Pose,
} from '../../../src/core/pose/index.ts';
import {
  BLEND_WASM_BYTE_LENGTH, blendPosesWasm, blendWasmBytes, createWasmPoseArena, decodeBase64,
  isWasmSimdSupported, type WasmPoseArena,
} from '../../../src/core/pose/wasm/index.ts';
import { BLEND_WASM_BASE64 } from '../../../src/core/pose/wasm/blend-wasm-bytes.ts';
import { createReferenceHumanoid, createSkeletonDef, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { mulberry32, type Rng } from '../../helpers/rng.ts';
import { randomMask } from '../../helpers/pose-fixtures.ts';

/** A uniformly random unit quaternion (Shoemake), either sign. */
function randomQuat(rng: Rng, out: Float32Array, o: number): void {
  const u1 = rng(), u2 = 2 * Math.PI * rng(), u3 = 2 * Math.PI * rng();
  const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
  out[o] = a * Math.sin(u2); out[o + 1] = a * Math.cos(u2);
  out[o + 2] = b * Math.sin(u3); out[o + 3] = b * Math.cos(u3);
}

/** Fills every joint of `pose` with random rotations (some near `pose`'s first joint) and translations. */
function randomizePose(rng: Rng, pose: Pose): void {
  for (let j = 0; j < pose.nJoints; j++) {
    randomQuat(rng, pose.r, 4 * j);
    for (let a = 0; a < 3; a++) pose.t[3 * j + a] = 2 * rng() - 1;
  }
}

/** A weight: mostly in (0, 1], sometimes 0, negative, NaN, infinite or large. */
function randomWeight(rng: Rng): number {
  const u = rng();
  if (u < 0.08) return 0;
  if (u < 0.1) return -0.5;
  if (u < 0.11) return Number.NaN;
  if (u < 0.12) return Infinity;
  if (u < 0.14) return 1e6 * rng();
  if (u < 0.16) return 1e-12 * rng(); // sums near the 1e-12 length under which the first owner wins
  return 1 - rng();
}

function maxAbsDiff(a: Float32Array, b: Float32Array): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) {
    const d = Math.abs(a[i] - b[i]);
    if (!(d <= m)) m = Number.isNaN(d) ? Infinity : d;
  }
  return m;
}

function bitsEqual(a: Float32Array, b: Float32Array): boolean {
  const ua = new Uint32Array(a.buffer, a.byteOffset, a.length), ub = new Uint32Array(b.buffer, b.byteOffset, b.length);
  for (let i = 0; i < ua.length; i++) if (ua[i] !== ub[i]) return false;
  return true;
}

function makeChainSkeleton(n: number): SkeletonDef {
  const joints = [];
  for (let j = 0; j < n; j++) joints.push({ name: `j${j}`, parent: j === 0 ? null : `j${j - 1}`, t: [0, 0.1, 0] as const });
  return createSkeletonDef(joints);
}

interface Case {
  arena: WasmPoseArena;
  skeleton: SkeletonDef;
  inputs: Pose[];
  outJs: Pose;
  outWasm: Pose;
  layout: BlendLayout;
  weights: Float64Array;
}

/** One random blend: k inputs with random masks and weights, two outputs with equal contents. */
function makeCase(arena: WasmPoseArena, skeleton: SkeletonDef, rng: Rng, k: number, nChannels = 0, additiveP = 0, accurateSteps = 0): Case {
  const n = skeleton.parents.length;
  const inputs: Pose[] = [];
  const masks: Uint8Array[] = [];
  const additive: boolean[] = [];
  for (let i = 0; i < k; i++) {
    const p = arena.allocPose(skeleton, nChannels);
    randomizePose(rng, p);
    for (let c = 0; c < nChannels; c++) { p.channels[c] = rng(); p.hasChannel[c] = rng() < 0.7 ? 1 : 0; }
    // some inputs copy or negate another's rotations: antipodal and duplicate contributions
    if (i > 0 && rng() < 0.3) {
      const src = inputs[Math.floor(rng() * i)], sign = rng() < 0.5 ? -1 : 1;
      for (let q = 0; q < 4 * n; q++) p.r[q] = sign * src.r[q];
    }
    inputs.push(p);
    masks.push(randomMask(rng, n, rng() < 0.3 ? 1 : 0.3 + 0.7 * rng()));
    additive.push(rng() < additiveP);
  }
  const layout = createBlendLayout(masks, additive, accurateSteps);
  const weights = new Float64Array(k);
  for (let i = 0; i < k; i++) weights[i] = randomWeight(rng);
  if (rng() < 0.1) weights.fill(0);
  const outJs = arena.allocPose(skeleton, nChannels), outWasm = arena.allocPose(skeleton, nChannels);
  randomizePose(rng, outJs);
  outWasm.t.set(outJs.t);
  outWasm.r.set(outJs.r);
  return { arena, skeleton, inputs, outJs, outWasm, layout, weights };
}

const humanoid = createReferenceHumanoid();

describe('the WebAssembly blend kernel', () => {
  it('is supported here and is a module under the 4096-byte synchronous-compile limit', () => {
    expect(isWasmSimdSupported()).toBe(true);
    const bytes = blendWasmBytes();
    expect(bytes.length).toBe(BLEND_WASM_BYTE_LENGTH);
    expect(bytes.length).toBeLessThan(4096);
    expect(WebAssembly.validate(bytes)).toBe(true);
  });

  it('ships exactly the bytes that blend.wat assembles to', async () => {
    const wabt = await wabtInit();
    const text = readFileSync(new URL('../../../src/core/pose/wasm/blend.wat', import.meta.url), 'utf8');
    const mod = wabt.parseWat('blend.wat', text, { simd: true });
    mod.resolveNames();
    mod.validate();
    const built = mod.toBinary({ log: false, write_debug_names: false, canonicalize_lebs: true }).buffer;
    mod.destroy();
    expect(Array.from(blendWasmBytes())).toEqual(Array.from(built));
  });

  it('decodes base64 the same with and without atob', () => {
    const withAtob = decodeBase64(BLEND_WASM_BASE64);
    vi.stubGlobal('atob', undefined);
    try {
      expect(Array.from(decodeBase64(BLEND_WASM_BASE64))).toEqual(Array.from(withAtob));
      expect(Array.from(decodeBase64('AP8Q'))).toEqual([0, 255, 16]);
      expect(Array.from(decodeBase64('AP8='))).toEqual([0, 255]);
    } finally {
      vi.unstubAllGlobals();
    }
  });

  it('matches blendPoses on random poses, masks and weights, 1 to 8 inputs, bit for bit', () => {
    const rng = mulberry32(20261212);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 22 });
    const chain7 = makeChainSkeleton(7);
    const scratch = createBlendScratch(humanoid.parents.length);
    let worst = 0, allBitsEqual = true, fallbacks = 0;
    for (let trial = 0; trial < 400; trial++) {
      const skeleton = trial % 4 === 3 ? chain7 : humanoid;
      const c = makeCase(arena, skeleton, rng, 1 + (trial % 8));
      const refValid = trial % 2 === 0;
      const wl = arena.bindLayout(c.layout);
      blendPoses(c.outJs, c.inputs, c.weights, c.layout, scratch, skeleton, refValid);
      arena.blendLinear(c.outWasm, c.inputs, c.weights, wl, refValid);
      worst = Math.max(worst, maxAbsDiff(c.outJs.t, c.outWasm.t), maxAbsDiff(c.outJs.r, c.outWasm.r));
      allBitsEqual &&= bitsEqual(c.outJs.t, c.outWasm.t) && bitsEqual(c.outJs.r, c.outWasm.r);
      if (c.weights.every((w) => !(w > 0) || w === Infinity)) fallbacks++;
    }
    expect(fallbacks).toBeGreaterThan(0);
    expect(worst).toBeLessThanOrEqual(2e-6);
    expect(allBitsEqual).toBe(true);
    arena.dispose();
  });

  it('takes the first owner where the aligned sum vanishes and leaves unowned joints alone', () => {
    const arena = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const sk = makeChainSkeleton(4);
    const a = arena.allocPose(sk), b = arena.allocPose(sk), outJs = arena.allocPose(sk), outWasm = arena.allocPose(sk);
    // joint 0: q and -q, both orthogonal to the previous output (d = 0 and -0), cancel exactly
    a.r.set([0, 0, 0, 1], 0); b.r.set([0, 0, 0, -1], 0);
    a.t.set([1, 2, 3], 0); b.t.set([5, 6, 7], 0);
    // joint 1: antipodal inputs are aligned, not cancelled
    a.r.set([0, 0.6, 0, 0.8], 4); b.r.set([0, -0.6, 0, -0.8], 4);
    // joint 2: d = 0 exactly counts as the near hemisphere (no flip), d < 0 flips
    a.r.set([0, 1, 0, 0], 8); b.r.set([-0.6, 0.8, 0, 0], 8);
    for (const out of [outJs, outWasm]) {
      out.r.set([1, 0, 0, 0], 0);
      out.r.set([0, 0.6, 0, 0.8], 4);
      out.r.set([1, 0, 0, 0], 8);
      out.t.set([9, 9, 9], 9);
      out.r.set([0.5, 0.5, 0.5, 0.5], 12);
    }
    const layout = createBlendLayout([Uint8Array.of(1, 1, 1, 0), Uint8Array.of(1, 1, 1, 0)], [false, false]);
    const wl = arena.bindLayout(layout);
    blendPoses(outJs, [a, b], [0.5, 0.5], layout, createBlendScratch(4), sk, true);
    arena.blendLinear(outWasm, [a, b], [0.5, 0.5], wl, true);
    expect(Array.from(outWasm.t.subarray(0, 3))).toEqual([1, 2, 3]);
    expect(Array.from(outWasm.r.subarray(0, 4))).toEqual([0, 0, 0, 1]);
    expect(outWasm.r[5]).toBeCloseTo(0.6, 6);
    // 0.5 * (0, 1, 0, 0) - 0.5 * (-0.6, 0.8, 0, 0), normalized
    expect(outWasm.r[8]).toBeCloseTo(0.6 / Math.sqrt(0.36 + 0.04), 6);
    expect(outWasm.r[9]).toBeCloseTo(0.2 / Math.sqrt(0.36 + 0.04), 6);
    expect(Array.from(outWasm.t.subarray(9, 12))).toEqual([9, 9, 9]);
    expect(Array.from(outWasm.r.subarray(12, 16))).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(bitsEqual(outJs.t, outWasm.t) && bitsEqual(outJs.r, outWasm.r)).toBe(true);
    arena.dispose();
  });

  it('skips zero-weight inputs entirely, even ones holding NaN', () => {
    const arena = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const sk = makeChainSkeleton(2);
    const bad = arena.allocPose(sk), good = arena.allocPose(sk), out = arena.allocPose(sk);
    bad.r.fill(Number.NaN); bad.t.fill(Number.NaN);
    const layout = createBlendLayout([Uint8Array.of(1, 1), Uint8Array.of(1, 1)], [false, false]);
    arena.blendLinear(out, [bad, good], [0, 1], arena.bindLayout(layout), true);
    expect(Array.from(out.r)).toEqual([0, 0, 0, 1, 0, 0, 0, 1]);
    expect(Array.from(out.t)).toEqual(Array.from(sk.restT));
    arena.dispose();
  });

  it('takes the first owner when the weighted sum is shorter than 1e-12', () => {
    const arena = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const sk = makeChainSkeleton(1);
    const a = arena.allocPose(sk), b = arena.allocPose(sk), out = arena.allocPose(sk);
    a.r.set([0, 0, 0, 1]); b.r.set([0, 0.6, 0, 0.8]);
    const layout = createBlendLayout([Uint8Array.of(1), Uint8Array.of(1)], [false, false]);
    const wl = arena.bindLayout(layout);
    arena.blendLinear(out, [a, b], [4e-13, 4e-13], wl, false);
    expect(Array.from(out.r)).toEqual([0, 0, 0, 1]);
    arena.blendLinear(out, [a, b], [8e-13, 8e-13], wl, false);
    expect(out.r[1]).toBeGreaterThan(0.3);
    arena.dispose();
  });

  it('gives blendPoses\' result through blendPostLinear with additive inputs, channels and the accurate mode', () => {
    const rng = mulberry32(7);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 22 });
    const scratch = createBlendScratch(humanoid.parents.length);
    let worst = 0, allBitsEqual = true;
    for (let trial = 0; trial < 120; trial++) {
      const c = makeCase(arena, humanoid, rng, 2 + (trial % 7), 3, 0.3, trial % 3 === 0 ? 0 : 3);
      const refValid = trial % 2 === 1;
      const wl = arena.bindLayout(c.layout);
      blendPoses(c.outJs, c.inputs, c.weights, c.layout, scratch, humanoid, refValid);
      blendPosesWasm(arena, wl, c.outWasm, c.inputs, c.weights, c.layout, scratch, humanoid, refValid);
      worst = Math.max(worst, maxAbsDiff(c.outJs.t, c.outWasm.t), maxAbsDiff(c.outJs.r, c.outWasm.r));
      worst = Math.max(worst, maxAbsDiff(c.outJs.channels, c.outWasm.channels));
      allBitsEqual &&= bitsEqual(c.outJs.t, c.outWasm.t) && bitsEqual(c.outJs.r, c.outWasm.r)
        && bitsEqual(c.outJs.channels, c.outWasm.channels);
      expect(Array.from(c.outWasm.hasChannel)).toEqual(Array.from(c.outJs.hasChannel));
    }
    expect(worst).toBeLessThanOrEqual(2e-6);
    expect(allBitsEqual).toBe(true);
    arena.dispose();
  });
});

describe('the wasm pose arena', () => {
  it('hands out rest poses whose views never detach, and counts its bytes', () => {
    const arena = createWasmPoseArena({ capacityBytes: 10_000 });
    const buffer = arena.memory.buffer;
    const p = arena.allocPose(humanoid, 2);
    expect(Array.from(p.r)).toEqual(Array.from(humanoid.restR));
    expect(Array.from(p.t)).toEqual(Array.from(humanoid.restT));
    expect(p.r.byteOffset % 16).toBe(0);
    expect(p.channels.length).toBe(2);
    // r 512 + t 388 (one float of padding) + channels 8 + has 32 + hasChannel 2 = 942, to 16
    expect(arena.usedBytes).toBe(944);
    expect(() => arena.memory.grow(1)).toThrow();
    expect(arena.memory.buffer).toBe(buffer);
    arena.dispose();
  });

  it('throws "[pose] wasm arena full" when a pose or a layout does not fit', () => {
    const arena = createWasmPoseArena({ capacityBytes: 2000 });
    arena.allocPose(humanoid);
    arena.allocPose(humanoid);
    expect(() => arena.allocPose(humanoid)).toThrow('[pose] wasm arena full');
    const full = Uint8Array.from({ length: 32 }, () => 1);
    const layout = createBlendLayout([full, full, full, full, full], [false, false, false, false, false]);
    expect(() => arena.bindLayout(layout)).toThrow('[pose] wasm arena full');
    arena.dispose();
  });

  it('refuses poses and layouts from elsewhere, and any use after dispose', () => {
    const a = createWasmPoseArena({ capacityBytes: 1 << 16 }), b = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const sk = makeChainSkeleton(2);
    const layout = createBlendLayout([Uint8Array.of(1, 1)], [false]);
    const wlA = a.bindLayout(layout), wlB = b.bindLayout(layout);
    const inA = a.allocPose(sk), outA = a.allocPose(sk), inB = b.allocPose(sk);
    expect(() => a.blendLinear(outA, [inB], [1], wlA, false)).toThrow('[pose] blend input 0');
    expect(() => a.blendLinear(outA, [inA], [1], wlB, false)).toThrow('another arena');
    expect(() => a.blendLinear(createPose(sk), [inA], [1], wlA, false)).toThrow('[pose] blend output');
    expect(() => blendPosesWasm(a, wlA, outA, [inA], [1], createBlendLayout([Uint8Array.of(1, 1)], [false]),
      createBlendScratch(2), sk, false)).toThrow('another layout');
    a.dispose();
    a.dispose();
    expect(a.isDisposed).toBe(true);
    expect(() => a.blendLinear(outA, [inA], [1], wlA, false)).toThrow('disposed');
    expect(() => a.allocPose(sk)).toThrow('disposed');
    b.dispose();
  });
});
