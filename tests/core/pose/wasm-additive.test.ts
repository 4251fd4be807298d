import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import wabtInit from 'wabt';
import {
  blendPoses, createBlendLayout, createBlendScratch, type BlendLayout, type Pose,
} from '../../../src/core/pose/index.ts';
import {
  ADDITIVE_WASM_BYTE_LENGTH, additiveWasmBytes, BLEND_WASM_BYTE_LENGTH, blendPosesWasm, blendWasmBytes,
  createWasmPoseArena, wasmRestBytes, type WasmPoseArena,
} from '../../../src/core/pose/wasm/index.ts';
import { createSkeletonDef, type JointSpec, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { sampleAllocations } from '../../helpers/allocation.ts';
import { mulberry32, type Rng } from '../../helpers/rng.ts';
import { randomMask } from '../../helpers/pose-fixtures.ts';

const root = fileURLToPath(new URL('../../../', import.meta.url));

/** A uniformly random unit quaternion (Shoemake), either sign. */
function randomQuat(rng: Rng, out: Float32Array | number[], o: number): void {
  const u1 = rng(), u2 = 2 * Math.PI * rng(), u3 = 2 * Math.PI * rng();
  const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
  out[o] = a * Math.sin(u2); out[o + 1] = a * Math.cos(u2);
  out[o + 2] = b * Math.sin(u3); out[o + 3] = b * Math.cos(u3);
}

/** A chain of `n` joints whose rest rotations are random (never the identity) and rest translations nonzero. */
function makeRestSkeleton(rng: Rng, n: number): SkeletonDef {
  const joints: JointSpec[] = [];
  for (let j = 0; j < n; j++) {
    const q = [0, 0, 0, 0];
    randomQuat(rng, q, 0);
    joints.push({
      name: `j${j}`, parent: j === 0 ? null : `j${Math.floor(rng() * j)}`,
      t: [2 * rng() - 1, 2 * rng() - 1, 2 * rng() - 1], r: [q[0], q[1], q[2], q[3]],
    });
  }
  return createSkeletonDef(joints);
}

function randomizePose(rng: Rng, pose: Pose): void {
  for (let j = 0; j < pose.nJoints; j++) {
    randomQuat(rng, pose.r, 4 * j);
    for (let a = 0; a < 3; a++) pose.t[3 * j + a] = 2 * rng() - 1;
  }
}

/** An additive pose: the rest pose turned by up to `maxAngle` radians per joint, moved a little. */
function nearRest(rng: Rng, pose: Pose, skeleton: SkeletonDef, maxAngle: number): void {
  const rr = skeleton.restR;
  for (let j = 0; j < pose.nJoints; j++) {
    const ax = 2 * rng() - 1, ay = 2 * rng() - 1, az = 2 * rng() - 1;
    const len = Math.hypot(ax, ay, az) || 1, half = (maxAngle * rng()) / 2, s = Math.sin(half) / len;
    const dx = ax * s, dy = ay * s, dz = az * s, dw = Math.cos(half);
    const x = rr[4 * j], y = rr[4 * j + 1], z = rr[4 * j + 2], w = rr[4 * j + 3];
    const sign = rng() < 0.2 ? -1 : 1; // q and -q are the same rotation: the kernel must flip
    pose.r[4 * j] = sign * (w * dx + x * dw + y * dz - z * dy);
    pose.r[4 * j + 1] = sign * (w * dy + y * dw + z * dx - x * dz);
    pose.r[4 * j + 2] = sign * (w * dz + z * dw + x * dy - y * dx);
    pose.r[4 * j + 3] = sign * (w * dw - x * dx - y * dy - z * dz);
    for (let a = 0; a < 3; a++) pose.t[3 * j + a] = skeleton.restT[3 * j + a] + 0.1 * (2 * rng() - 1);
  }
}

/** A weight: mostly in (0, 1], often exactly 0 or 1, sometimes above 1, negative, NaN or infinite. */
function randomWeight(rng: Rng): number {
  const u = rng();
  if (u < 0.1) return 0;
  if (u < 0.18) return 1;
  if (u < 0.24) return 1 + 2 * rng();
  if (u < 0.26) return 1e6;
  if (u < 0.29) return Number.NaN;
  if (u < 0.31) return -0.5;
  if (u < 0.33) return Infinity;
  if (u < 0.35) return 1e-9 * rng();
  return 1 - rng();
}

/** Index and values of the first float where Object.is tells the two apart, or null. */
function firstDifference(a: Float32Array, b: Float32Array): string | null {
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return `[${i}] ${a[i]} vs ${b[i]}`;
  return null;
}

interface Case {
  skeleton: SkeletonDef;
  inputs: Pose[];
  outJs: Pose;
  outWasm: Pose;
  layout: BlendLayout;
  weights: Float64Array;
}

/**
 * One random blend: 1 to 3 base inputs owning partial joint sets (so some joints have no
 * base owner), 1 to 4 additive inputs owning partial sets, two outputs with equal contents.
 */
function makeCase(
  arena: WasmPoseArena, skeleton: SkeletonDef, rng: Rng, nChannels: number, accurateSteps: number,
): Case {
  const n = skeleton.parents.length;
  const nBase = 1 + Math.floor(rng() * 3), nAdd = 1 + Math.floor(rng() * 4), k = nBase + nAdd;
  const additive: boolean[] = [];
  for (let i = 0; i < nBase; i++) additive.push(false);
  for (let i = 0; i < nAdd; i++) additive.push(true);
  // shuffle, so additive inputs sit anywhere in the input order
  for (let i = k - 1; i > 0; i--) {
    const s = Math.floor(rng() * (i + 1));
    [additive[i], additive[s]] = [additive[s], additive[i]];
  }
  const inputs: Pose[] = [], masks: Uint8Array[] = [];
  for (let i = 0; i < k; i++) {
    const p = arena.allocPose(skeleton, nChannels);
    if (additive[i]) nearRest(rng, p, skeleton, rng() < 0.2 ? Math.PI : 1.2);
    else randomizePose(rng, p);
    for (let c = 0; c < nChannels; c++) { p.channels[c] = rng(); p.hasChannel[c] = rng() < 0.7 ? 1 : 0; }
    inputs.push(p);
    const u = rng();
    masks.push(randomMask(rng, n, u < 0.15 ? 1 : u < 0.2 ? 0 : 0.2 + 0.7 * rng()));
  }
  const layout = createBlendLayout(masks, additive, accurateSteps);
  const weights = new Float64Array(k);
  for (let i = 0; i < k; i++) weights[i] = randomWeight(rng);
  const outJs = arena.allocPose(skeleton, nChannels), outWasm = arena.allocPose(skeleton, nChannels);
  randomizePose(rng, outJs);
  outWasm.t.set(outJs.t);
  outWasm.r.set(outJs.r);
  return { skeleton, inputs, outJs, outWasm, layout, weights };
}

/** Runs both blends on `c` and returns where they first differ, or null. */
function compare(arena: WasmPoseArena, c: Case, refValid: boolean, bindRest: boolean): string | null {
  const wl = arena.bindLayout(c.layout, bindRest ? c.skeleton : undefined);
  const scratch = createBlendScratch(c.skeleton.parents.length);
  blendPoses(c.outJs, c.inputs, c.weights, c.layout, scratch, c.skeleton, refValid);
  blendPosesWasm(arena, wl, c.outWasm, c.inputs, c.weights, c.layout, scratch, c.skeleton, refValid);
  const t = firstDifference(c.outJs.t, c.outWasm.t), r = firstDifference(c.outJs.r, c.outWasm.r);
  const ch = firstDifference(c.outJs.channels, c.outWasm.channels);
  if (t !== null) return `t ${t}`;
  if (r !== null) return `r ${r}`;
  if (ch !== null) return `channels ${ch}`;
  return null;
}

describe('the WebAssembly additive kernel', () => {
  it('is a second module under the 4096-byte synchronous-compile limit, beside the first', () => {
    const add = additiveWasmBytes(), blend = blendWasmBytes();
    expect(add.length).toBe(ADDITIVE_WASM_BYTE_LENGTH);
    expect(blend.length).toBe(BLEND_WASM_BYTE_LENGTH);
    expect(add.length).toBeLessThan(4096);
    expect(blend.length).toBeLessThan(4096);
    expect(WebAssembly.validate(add)).toBe(true);
    const imports = WebAssembly.Module.imports(new WebAssembly.Module(add));
    expect(imports).toEqual([{ module: 'env', name: 'memory', kind: 'memory' }]);
  });

  it('ships exactly the bytes that additive.wat assembles to, the same on every build', async () => {
    const wabt = await wabtInit();
    const text = readFileSync(new URL('../../../src/core/pose/wasm/additive.wat', import.meta.url), 'utf8');
    const build = (): number[] => {
      const mod = wabt.parseWat('additive.wat', text, { simd: true });
      try {
        mod.resolveNames();
        mod.validate();
        return Array.from(mod.toBinary({ log: false, write_debug_names: false, canonicalize_lebs: true }).buffer);
      } finally {
        mod.destroy();
      }
    };
    const first = build();
    expect(build()).toEqual(first);
    expect(Array.from(additiveWasmBytes())).toEqual(first);
  });

  it('is up to date: build-wasm --check passes on the committed files', () => {
    const out = execFileSync(process.execPath, ['scripts/build-wasm.mjs', '--check'], { cwd: root, encoding: 'utf8' });
    expect(out).toContain(`additive-wasm-bytes.ts up to date (${ADDITIVE_WASM_BYTE_LENGTH} bytes)`);
    expect(out).toContain(`blend-wasm-bytes.ts up to date (${BLEND_WASM_BYTE_LENGTH} bytes)`);
  }, 30_000);

  it('matches blendPoses float for float on random blends with additive inputs and non-identity rest', () => {
    const rng = mulberry32(20261213);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 23 });
    const skeletons = [makeRestSkeleton(rng, 32), makeRestSkeleton(rng, 7), makeRestSkeleton(rng, 1)];
    let additiveOnly = 0, sawNaN = 0, sawAbove1 = 0, sawZero = 0, sawOne = 0;
    for (let trial = 0; trial < 360; trial++) {
      const skeleton = skeletons[trial % 3];
      const nChannels = trial % 4 === 1 ? 3 : 0, steps = trial % 5 === 2 ? 3 : 0;
      const c = makeCase(arena, skeleton, rng, nChannels, steps);
      for (let j = 0; j < c.layout.nJoints; j++) {
        if (c.layout.firstOwner[j] < 0 && c.layout.masks.some((m, i) => m[j] === 1 && c.layout.additive[i] === 1)) additiveOnly++;
      }
      for (let i = 0; i < c.weights.length; i++) {
        if (c.layout.additive[i] !== 1) continue;
        const w = c.weights[i];
        if (Number.isNaN(w)) sawNaN++;
        else if (w > 1) sawAbove1++;
        else if (w === 0) sawZero++;
        else if (w === 1) sawOne++;
      }
      // two frames: the second from the first's output (joints only additive inputs own must
      // be reset to rest, not compound)
      const first = compare(arena, c, false, trial % 2 === 0);
      expect(first, `trial ${trial}, first frame`).toBeNull();
      for (let i = 0; i < c.weights.length; i++) if (rng() < 0.5) c.weights[i] = randomWeight(rng);
      const second = compare(arena, c, true, trial % 2 === 1);
      expect(second, `trial ${trial}, second frame`).toBeNull();
    }
    expect(additiveOnly).toBeGreaterThan(100);
    expect(Math.min(sawNaN, sawAbove1, sawZero, sawOne)).toBeGreaterThan(5);
    arena.dispose();
  });

  it('resets joints only additive inputs own to rest, whatever the weights', () => {
    const rng = mulberry32(3);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const sk = makeRestSkeleton(rng, 4);
    const base = arena.allocPose(sk), add = arena.allocPose(sk), out = arena.allocPose(sk);
    randomizePose(rng, base);
    nearRest(rng, add, sk, 1);
    randomizePose(rng, out);
    // base owns joints 0 1; the additive input joints 1 2; joint 3 belongs to nobody
    const layout = createBlendLayout([Uint8Array.of(1, 1, 0, 0), Uint8Array.of(0, 1, 1, 0)], [false, true]);
    const wl = arena.bindLayout(layout, sk);
    const scratch = createBlendScratch(4);
    const before3 = Array.from(out.r.subarray(12, 16));
    for (const w of [0, Number.NaN, -1]) {
      blendPosesWasm(arena, wl, out, [base, add], [1, w], layout, scratch, sk, false);
      expect(Array.from(out.r.subarray(8, 12))).toEqual(Array.from(sk.restR.subarray(8, 12)));
      expect(Array.from(out.t.subarray(6, 9))).toEqual(Array.from(sk.restT.subarray(6, 9)));
      expect(Array.from(out.r.subarray(4, 8))).toEqual(Array.from(base.r.subarray(4, 8)));
      expect(Array.from(out.r.subarray(12, 16))).toEqual(before3);
    }
    // the same weight twice gives the same pose: joint 2 restarts from rest each call
    blendPosesWasm(arena, wl, out, [base, add], [1, 0.6], layout, scratch, sk, true);
    const once = Array.from(out.r);
    blendPosesWasm(arena, wl, out, [base, add], [1, 0.6], layout, scratch, sk, true);
    expect(Array.from(out.r)).toEqual(once);
    expect(out.r[8]).not.toBe(sk.restR[8]);
    arena.dispose();
  });

  it('caps weights above 1 at 1 and treats NaN, 0 and negative weights alike', () => {
    const rng = mulberry32(11);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const sk = makeRestSkeleton(rng, 5);
    const base = arena.allocPose(sk), add = arena.allocPose(sk), out = arena.allocPose(sk);
    randomizePose(rng, base);
    nearRest(rng, add, sk, 2);
    const layout = createBlendLayout([Uint8Array.of(1, 1, 1, 1, 1), Uint8Array.of(1, 0, 1, 1, 1)], [false, true]);
    const wl = arena.bindLayout(layout);
    const scratch = createBlendScratch(5);
    const run = (w: number): number[] => {
      blendPosesWasm(arena, wl, out, [base, add], [1, w], layout, scratch, sk, false);
      return [...out.t, ...out.r];
    };
    const atOne = run(1);
    expect(run(1.5)).toEqual(atOne);
    expect(run(Infinity)).toEqual(atOne);
    const atZero = run(0);
    expect(run(Number.NaN)).toEqual(atZero);
    expect(run(-2)).toEqual(atZero);
    expect(atOne).not.toEqual(atZero);
    // weight 1 puts the whole translation delta on joint 2; joint 1 is not the layer's
    run(1);
    expect(out.t[3]).toBe(base.t[3]);
    expect(Math.abs(out.t[6] - (base.t[6] + add.t[6] - sk.restT[6]))).toBeLessThan(1e-6);
    arena.dispose();
  });

  it('applies additive inputs that share joints in input order, each as blendPoses does', () => {
    const rng = mulberry32(5);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const sk = makeRestSkeleton(rng, 3);
    const base = arena.allocPose(sk), a = arena.allocPose(sk), b = arena.allocPose(sk);
    randomizePose(rng, base);
    nearRest(rng, a, sk, 2);
    nearRest(rng, b, sk, 2);
    const full = Uint8Array.of(1, 1, 1);
    const layout = createBlendLayout([full, full, full], [false, true, true]);
    const results: number[][] = [];
    for (const order of [[base, a, b], [base, b, a]]) {
      const outJs = arena.allocPose(sk), outWasm = arena.allocPose(sk);
      blendPoses(outJs, order, [1, 0.7, 0.4], layout, createBlendScratch(3), sk, false);
      blendPosesWasm(arena, arena.bindLayout(layout), outWasm, order, [1, 0.7, 0.4], layout, createBlendScratch(3), sk, false);
      expect(firstDifference(outJs.r, outWasm.r)).toBeNull();
      expect(firstDifference(outJs.t, outWasm.t)).toBeNull();
      results.push(Array.from(outWasm.r));
    }
    expect(results[0]).not.toEqual(results[1]); // rotations do not commute
    arena.dispose();
  });

  it('copies each skeleton\'s rest pose into the arena once, at bindLayout or at the first blend', () => {
    const rng = mulberry32(8);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const skA = makeRestSkeleton(rng, 6), skB = makeRestSkeleton(rng, 6);
    const full = new Uint8Array(6).fill(1), half = Uint8Array.of(1, 1, 1, 0, 0, 0);
    const layout = createBlendLayout([half, full], [false, true]);
    const plain = createBlendLayout([full], [false]);
    const restBytes = (16 * 6 + 4 * 19 + 15) & ~15;
    expect(wasmRestBytes(6)).toBe(restBytes);
    // no additive inputs: no rest pose, and the layout's size as before
    let used = arena.usedBytes;
    const wlPlain = arena.bindLayout(plain, skA);
    expect(wlPlain.additiveInputs.length).toBe(0);
    expect(wlPlain.rest).toBeNull();
    expect(arena.usedBytes - used).toBe((16 + 6 * 16 + 15) & ~15);
    used = arena.usedBytes;
    const wl1 = arena.bindLayout(layout, skA);
    const layoutBytes = arena.usedBytes - used - restBytes;
    expect(wl1.rest).toBe(skA);
    used = arena.usedBytes;
    const wl2 = arena.bindLayout(layout, skA);
    expect(arena.usedBytes - used).toBe(layoutBytes);
    used = arena.usedBytes;
    const wl3 = arena.bindLayout(layout);
    expect(wl3.rest).toBeNull();
    expect(arena.usedBytes - used).toBe(layoutBytes);
    const base = arena.allocPose(skA), add = arena.allocPose(skA);
    randomizePose(rng, base);
    nearRest(rng, add, skA, 1);
    const outs = [wl1, wl2, wl3].map(() => arena.allocPose(skA));
    const outJs = arena.allocPose(skA);
    const scratch = createBlendScratch(6);
    // skA is bound: binding it for wl3 takes nothing; skB is new, then cached
    used = arena.usedBytes;
    for (const sk of [skA, skB, skA, skB]) {
      blendPoses(outJs, [base, add], [1, 0.8], layout, scratch, sk, false);
      [wl1, wl2, wl3].forEach((wl, i) => {
        blendPosesWasm(arena, wl, outs[i], [base, add], [1, 0.8], layout, scratch, sk, false);
        expect(firstDifference(outJs.r, outs[i].r)).toBeNull();
        expect(firstDifference(outJs.t, outs[i].t)).toBeNull();
        expect(wl.rest).toBe(sk);
      });
    }
    expect(arena.usedBytes - used).toBe(restBytes);
    arena.dispose();
  });

  it('refuses additive inputs from elsewhere, a rest with too few joints, and a full arena', () => {
    const rng = mulberry32(9);
    const a = createWasmPoseArena({ capacityBytes: 1 << 16 }), b = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const sk = makeRestSkeleton(rng, 4), small = makeRestSkeleton(rng, 3);
    const layout = createBlendLayout([Uint8Array.of(1, 1, 1, 1), Uint8Array.of(0, 1, 1, 0)], [false, true]);
    const wl = a.bindLayout(layout);
    const base = a.allocPose(sk), out = a.allocPose(sk), foreign = b.allocPose(sk);
    const scratch = createBlendScratch(4);
    expect(() => blendPosesWasm(a, wl, out, [base, foreign], [1, 1], layout, scratch, sk, false)).toThrow('[pose] blend input 1');
    expect(() => a.blendAdditive(out, [base, base], [1, 1], b.bindLayout(layout), sk)).toThrow('another arena');
    expect(() => a.bindLayout(layout, small)).toThrow('[pose] rest skeleton has 3 joints');
    expect(() => blendPosesWasm(a, wl, out, [base, base], [1, 1], layout, scratch, small, false)).toThrow('[pose] rest skeleton has 3 joints');
    // a layout that fits without its rest pose takes nothing when the rest does not fit
    const tiny = createWasmPoseArena({ capacityBytes: 600 });
    const used = tiny.usedBytes;
    expect(() => tiny.bindLayout(layout, makeRestSkeleton(rng, 20))).toThrow('[pose] wasm arena full');
    expect(tiny.usedBytes).toBe(used);
    a.dispose();
    expect(() => a.blendAdditive(out, [base, base], [1, 1], wl, sk)).toThrow('disposed');
    b.dispose();
    tiny.dispose();
  });

  it('runs 100,000 additive blends without allocating in the project code', async () => {
    const rng = mulberry32(12);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 18 });
    const sk = makeRestSkeleton(rng, 32);
    const inputs = [arena.allocPose(sk), arena.allocPose(sk), arena.allocPose(sk)];
    randomizePose(rng, inputs[0]);
    randomizePose(rng, inputs[1]);
    nearRest(rng, inputs[2], sk, 1);
    const layout = createBlendLayout([randomMask(rng, 32, 0.8), randomMask(rng, 32, 0.8), randomMask(rng, 32, 0.6)], [false, false, true]);
    const wl = arena.bindLayout(layout, sk);
    const out = arena.allocPose(sk), scratch = createBlendScratch(32);
    const weights = Float64Array.of(0.6, 0.4, 0.7);
    const frame = (n: number): void => {
      for (let i = 0; i < n; i++) {
        weights[2] = (i & 7) / 7;
        blendPosesWasm(arena, wl, out, inputs, weights, layout, scratch, sk, true);
      }
    };
    // Warm up to the optimizing tier; it compiles on a background thread, which a loaded
    // machine delays, so the warm-up is long.
    frame(100_000);
    const sites = await sampleAllocations(() => frame(100_000), 128);
    // optimized code reports what it inlined under the outermost function: here `frame`
    const ours = sites.filter((s) => s.url.includes('/src/') || s.url.endsWith('wasm-additive.test.ts'));
    // a boxed double per call would sample as about 1.6 MB here; the bound is a byte a call
    expect(ours.reduce((sum, s) => sum + s.bytes, 0), JSON.stringify(ours)).toBeLessThan(100_000);
    arena.dispose();
  }, 60_000);
});
