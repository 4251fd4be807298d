import { describe, expect, it } from 'vitest';
import { bindClip, sampleClip, type BoundClip, type ClipDef } from '../../../src/core/clip/index.ts';
import { createPose, type Pose } from '../../../src/core/pose/index.ts';
import { blendWasmBytes, createWasmPoseArena, type WasmPoseArena } from '../../../src/core/pose/wasm/index.ts';
import { scheduleJointPairs } from '../../../src/core/pose/wasm/wasm-clip-skin.ts';
import {
  computeRestInverseBind, computeSkinningMatrices, computeWorldMatrices, createReferenceHumanoid,
  createSkeletonDef, type JointSpec, type SkeletonDef,
} from '../../../src/core/skeleton/index.ts';
import { mulberry32, type Rng } from '../../helpers/rng.ts';

/** A random rotation: unit (Shoemake), sometimes unnormalized, zero, tiny or huge. */
function randomQuat(rng: Rng, out: Float32Array, o: number): void {
  const u1 = rng(), u2 = 2 * Math.PI * rng(), u3 = 2 * Math.PI * rng();
  const a = Math.sqrt(1 - u1), b = Math.sqrt(u1), v = rng();
  const s = v < 0.05 ? 0 : v < 0.1 ? 1e-30 : v < 0.15 ? 3e18 : v < 0.3 ? 0.2 + 2 * rng() : 1;
  out[o] = s * a * Math.sin(u2); out[o + 1] = s * a * Math.cos(u2);
  out[o + 2] = s * b * Math.sin(u3); out[o + 3] = s * b * Math.cos(u3);
}

/** The index of the first element where a and b differ (Object.is), or -1. */
function firstDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return 0;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return i;
  return -1;
}

function makeSkeleton(rng: Rng, n: number, shape: 'tree' | 'chain' | 'star' | 'forest'): SkeletonDef {
  const joints: JointSpec[] = [];
  for (let j = 0; j < n; j++) {
    let parent: string | null = null;
    if (j > 0 && shape === 'chain') parent = `j${j - 1}`;
    else if (j > 0 && shape === 'star') parent = 'j0';
    else if (j > 0 && (shape === 'tree' || rng() < 0.8)) parent = `j${Math.floor(rng() * j)}`;
    joints.push({ name: `j${j}`, parent, t: [2 * rng() - 1, 2 * rng() - 1, 2 * rng() - 1] });
  }
  return createSkeletonDef(joints);
}

interface ClipCase {
  bound: BoundClip;
  nJoints: number;
}

/** A random clip over `nJoints` joints: some channels skipped (-1), some joints doubled. */
function makeClipCase(rng: Rng, trial: number): ClipCase {
  const nJoints = 1 + Math.floor(rng() * 40);
  const nc = 1 + Math.floor(rng() * 45);
  const nFrames = trial % 7 === 0 ? 1 : trial % 7 === 1 ? 2 : 2 + Math.floor(rng() * (trial % 3 === 0 ? 300 : 20));
  const r = new Float32Array(4 * nFrames * nc);
  for (let k = 0; k < nFrames * nc; k++) randomQuat(rng, r, 4 * k);
  // neighbouring keys on opposite hemispheres, to exercise the shorter-arc flip both ways
  for (let k = nc; k < nFrames * nc; k++) if (rng() < 0.3) for (let i = 0; i < 4; i++) r[4 * k + i] = -r[4 * (k - nc) + i] * (0.9 + 0.2 * rng());
  const t = trial % 4 === 1 ? undefined : Float32Array.from({ length: 3 * nFrames * nc }, () => 4 * rng() - 2);
  const targets = new Int16Array(nc);
  for (let c = 0; c < nc; c++) targets[c] = rng() < 0.25 ? -1 : Math.floor(rng() * nJoints);
  const fps = [30, 24, 60, 29.97, 0.5, 120][trial % 6];
  const clip: ClipDef = {
    name: `clip${trial}`, fps, nFrames, joints: Array.from({ length: nc }, (_, c) => `c${c}`), r, t, loop: trial % 2 === 0,
  };
  return { bound: { clip, targets, mask: new Uint8Array(nJoints), missing: [], duration: (nFrames - 1) / fps }, nJoints };
}

/** Times around and far beyond the clip: negative, past the end, on keys, huge, not finite. */
function sampleTimes(rng: Rng, duration: number, fps: number): number[] {
  const out = [0, -0, duration, -duration, 1 / fps, 3 / fps, duration + 1 / fps, 1e6, -1e6, 1e12, 1e17, -1e17, 1e300, -1e300];
  out.push(Infinity, -Infinity, Number.NaN, Number.MIN_VALUE);
  for (let i = 0; i < 24; i++) out.push((6 * rng() - 3) * (duration + 0.1));
  return out;
}

function arenaPoseLike(arena: WasmPoseArena, n: number, src: Pose): Pose {
  const p = arena.allocPose(makeSkeleton(mulberry32(1), n, 'chain'));
  p.r.set(src.r); p.t.set(src.t);
  return p;
}

describe('wasm clip sampling', () => {
  it('matches sampleClip bit for bit on random clips and times', () => {
    const rng = mulberry32(20260401);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 24 });
    let compared = 0, nanSeen = false;
    for (let trial = 0; trial < 160; trial++) {
      const { bound, nJoints } = makeClipCase(rng, trial);
      const wclip = arena.bindClip(bound);
      const js = createPose(makeSkeleton(rng, nJoints, 'chain'));
      for (let j = 0; j < nJoints; j++) { randomQuat(rng, js.r, 4 * j); for (let a = 0; a < 3; a++) js.t[3 * j + a] = rng(); }
      const wasm = arenaPoseLike(arena, nJoints, js);
      for (const time of sampleTimes(rng, bound.duration, bound.clip.fps)) {
        const at = { time };
        sampleClip(bound, at, js);
        arena.sampleClip(wclip, at, wasm);
        const dr = firstDifference(js.r, wasm.r), dt = firstDifference(js.t, wasm.t);
        if (dr >= 0 || dt >= 0) {
          throw new Error(`trial ${trial} time ${time}: r[${dr}] ${js.r[dr]} vs ${wasm.r[dr]}, t[${dt}] ${js.t[dt]} vs ${wasm.t[dt]}`);
        }
        nanSeen ||= Number.isNaN(js.r[0]);
        compared++;
      }
    }
    expect(compared).toBeGreaterThan(6000);
    expect(nanSeen).toBe(true);
    arena.dispose();
  });

  it('matches on the reference humanoid with a real clip, and leaves t alone without keys', () => {
    const skeleton = createReferenceHumanoid();
    const n = skeleton.parents.length;
    const r = new Float32Array(4 * 3 * n);
    const rng = mulberry32(3);
    for (let k = 0; k < 3 * n; k++) randomQuat(rng, r, 4 * k);
    const clip: ClipDef = { name: 'walk', fps: 30, nFrames: 3, joints: skeleton.jointNames, r, loop: true };
    const bound = bindClip(clip, skeleton);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const js = createPose(skeleton), wasm = arena.allocPose(skeleton);
    for (const time of [0, 0.01, 0.05, 0.07, -0.2]) {
      sampleClip(bound, { time }, js);
      arena.sampleClip(arena.bindClip(bound), { time }, wasm);
      expect(Array.from(wasm.r)).toEqual(Array.from(js.r));
    }
    expect(Array.from(wasm.t)).toEqual(Array.from(skeleton.restT));
    arena.dispose();
  });

  it('copies a bound clip once: the same BoundClip gives the same WasmClip and no more bytes', () => {
    const skeleton = createReferenceHumanoid();
    const n = skeleton.parents.length;
    const clip: ClipDef = {
      name: 'c', fps: 30, nFrames: 10, joints: skeleton.jointNames, r: new Float32Array(40 * n), t: new Float32Array(30 * n), loop: true,
    };
    const arena = createWasmPoseArena({ capacityBytes: 1 << 20 });
    const a = bindClip(clip, skeleton);
    const wa = arena.bindClip(a);
    const used = arena.usedBytes;
    // keys 10 x 32 x (16 + 12) + 4 bytes, to 16; targets 16 + 8 x 32
    expect(used).toBe(((8960 + 4 + 15) & ~15) + 16 + 256);
    expect(arena.bindClip(a)).toBe(wa);
    expect(arena.usedBytes).toBe(used);
    // another binding of the same ClipDef shares its keys and adds only its targets
    const b = bindClip(clip, skeleton);
    expect(arena.bindClip(b)).not.toBe(wa);
    expect(arena.usedBytes).toBe(used + 16 + 256);
    // another arena keeps its own copy
    const other = createWasmPoseArena({ capacityBytes: 1 << 20 });
    expect(other.bindClip(a)).not.toBe(wa);
    other.dispose();
    arena.dispose();
  });

  it('throws when the arena is full, and a clip that did not fit takes no bytes', () => {
    const skeleton = createReferenceHumanoid();
    const n = skeleton.parents.length;
    const clip: ClipDef = { name: 'big', fps: 30, nFrames: 100, joints: skeleton.jointNames, r: new Float32Array(400 * n), loop: false };
    const arena = createWasmPoseArena({ capacityBytes: 4096 });
    expect(() => arena.bindClip(bindClip(clip, skeleton))).toThrow('[pose] wasm arena full');
    expect(arena.usedBytes).toBe(0);
    const tiny: ClipDef = { ...clip, name: 'tiny', nFrames: 1, r: new Float32Array(4 * n) };
    arena.bindClip(bindClip(tiny, skeleton));
    expect(arena.usedBytes).toBe(512 + 16 + 256);
    arena.dispose();
  });

  it('refuses clips without frames or keys, foreign poses and clips, small poses and use after dispose', () => {
    const skeleton = createReferenceHumanoid();
    const n = skeleton.parents.length;
    const a = createWasmPoseArena({ capacityBytes: 1 << 18 }), b = createWasmPoseArena({ capacityBytes: 1 << 18 });
    const clip: ClipDef = { name: 'c', fps: 30, nFrames: 2, joints: skeleton.jointNames, r: new Float32Array(8 * n), loop: false };
    expect(() => a.bindClip(bindClip({ ...clip, nFrames: 0 }, skeleton))).toThrow('nFrames');
    expect(() => a.bindClip(bindClip({ ...clip, r: new Float32Array(4 * n) }, skeleton))).toThrow('fewer keys');
    const wa = a.bindClip(bindClip(clip, skeleton));
    const at = { time: 0 };
    expect(() => a.sampleClip(wa, at, createPose(skeleton))).toThrow('[pose] clip sample output');
    expect(() => a.sampleClip(wa, at, b.allocPose(skeleton))).toThrow('[pose] clip sample output');
    expect(() => a.sampleClip(wa, at, a.allocPose(makeSkeleton(mulberry32(2), 8, 'chain')))).toThrow('[pose] clip sample output');
    expect(() => b.sampleClip(wa, at, b.allocPose(skeleton))).toThrow('another arena');
    const out = a.allocPose(skeleton);
    a.dispose();
    expect(() => a.sampleClip(wa, at, out)).toThrow('disposed');
    expect(() => a.bindClip(bindClip(clip, skeleton))).toThrow('disposed');
    b.dispose();
  });
});

describe('wasm world and skinning matrices', () => {
  it('match computeWorldMatrices + computeSkinningMatrices bit for bit on random skeletons and poses', () => {
    const rng = mulberry32(77);
    const arena = createWasmPoseArena({ capacityBytes: 1 << 23 });
    const shapes = ['tree', 'chain', 'star', 'forest'] as const;
    const scratch = new Float32Array(16);
    for (let trial = 0; trial < 120; trial++) {
      const n = trial < 8 ? 1 + trial : 1 + Math.floor(rng() * 70);
      const skeleton = makeSkeleton(rng, n, shapes[trial % 4]);
      // rest inverse binds, or arbitrary matrices (row 3 garbage: the affine multiply ignores it)
      const ib = trial % 3 === 0
        ? Float32Array.from({ length: 16 * n }, () => 4 * rng() - 2)
        : computeRestInverseBind(skeleton);
      const ws = arena.bindSkeleton(skeleton, ib);
      const pose = arena.allocPose(skeleton);
      // translations over 16 decades, and in some trials a child undoing its parent's offset
      // (nearly cancelling sums), so that a sum taken in another order shows in float32
      for (let j = 0; j < n; j++) {
        randomQuat(rng, pose.r, 4 * j);
        for (let a = 0; a < 3; a++) pose.t[3 * j + a] = 10 ** (16 * rng() - 8) * (rng() < 0.5 ? -1 : 1);
        const p = skeleton.parents[j];
        if (p >= 0 && trial % 2 === 1 && rng() < 0.7) {
          pose.r.set([1e-3 * rng(), 1e-3 * rng(), 1e-3 * rng(), 1], 4 * j);
          for (let a = 0; a < 3; a++) pose.t[3 * j + a] = -pose.t[3 * p + a] * (1 + 1e-6 * rng());
        }
      }
      const extra = trial % 5 === 0 ? 2 : 0;
      const world = arena.allocMatrices(n + extra), skin = arena.allocMatrices(n + extra);
      world.m.fill(7); skin.m.fill(7);
      const worldJs = new Float32Array(16 * (n + extra)).fill(7), skinJs = new Float32Array(16 * (n + extra)).fill(7);
      computeWorldMatrices(skeleton, pose.t, pose.r, worldJs, scratch);
      computeSkinningMatrices(n, worldJs, ib, skinJs);
      arena.skinningMatrices(ws, pose, world, skin);
      const dw = firstDifference(worldJs, world.m), ds = firstDifference(skinJs, skin.m);
      if (dw >= 0 || ds >= 0) {
        throw new Error(`trial ${trial} (${n} joints): world[${dw}] ${worldJs[dw]} vs ${world.m[dw]}, skin[${ds}] ${skinJs[ds]} vs ${skin.m[ds]}`);
      }
    }
    arena.dispose();
  });

  it('matches on the reference humanoid, whose root is not at the origin', () => {
    const skeleton = createReferenceHumanoid();
    const n = skeleton.parents.length;
    const arena = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const ib = computeRestInverseBind(skeleton);
    const pose = arena.allocPose(skeleton);
    const world = arena.allocMatrices(n), skin = arena.allocMatrices(n);
    arena.skinningMatrices(arena.bindSkeleton(skeleton, ib), pose, world, skin);
    const worldJs = new Float32Array(16 * n), skinJs = new Float32Array(16 * n);
    computeWorldMatrices(skeleton, pose.t, pose.r, worldJs, new Float32Array(16));
    computeSkinningMatrices(n, worldJs, ib, skinJs);
    expect(Array.from(world.m)).toEqual(Array.from(worldJs));
    expect(Array.from(skin.m)).toEqual(Array.from(skinJs));
    // at rest the skinning matrices are the identity, within float32 rounding
    for (let i = 0; i < 16 * n; i++) expect(Math.abs(skin.m[i] - ((i % 16) % 5 === 0 ? 1 : 0))).toBeLessThan(1e-6);
    arena.dispose();
  });

  it('schedules every joint once, after its parent, roots only beside roots', () => {
    const rng = mulberry32(5);
    for (let trial = 0; trial < 200; trial++) {
      const sk = makeSkeleton(rng, 1 + Math.floor(rng() * 60), (['tree', 'chain', 'star', 'forest'] as const)[trial % 4]);
      const parents = sk.parents, order = scheduleJointPairs(parents);
      const pairOf = new Int32Array(parents.length).fill(-1);
      for (let k = 0; k < order.length; k += 2) {
        const a = order[k], b = order[k + 1];
        expect(parents[a] < 0).toBe(parents[b] < 0);
        for (const j of a === b ? [a] : [a, b]) {
          expect(pairOf[j]).toBe(-1);
          pairOf[j] = k >> 1;
          if (parents[j] >= 0) {
            expect(pairOf[parents[j]]).toBeGreaterThanOrEqual(0);
            expect(pairOf[parents[j]]).toBeLessThan(k >> 1);
          }
        }
      }
      expect(Array.from(pairOf).every((p) => p >= 0)).toBe(true);
    }
    // the humanoid packs into 17 pairs: the root alone, then 31 joints two by two
    expect(scheduleJointPairs(createReferenceHumanoid().parents).length).toBe(34);
  });

  it('binds a skeleton once per inverse bind array and counts its bytes', () => {
    const skeleton = createReferenceHumanoid();
    const arena = createWasmPoseArena({ capacityBytes: 1 << 16 });
    const ib = computeRestInverseBind(skeleton);
    const ws = arena.bindSkeleton(skeleton, ib);
    const used = arena.usedBytes;
    expect(used).toBe(16 + 17 * (16 + 192));
    expect(arena.bindSkeleton(skeleton, ib)).toBe(ws);
    expect(arena.usedBytes).toBe(used);
    expect(arena.bindSkeleton(skeleton, ib.slice())).not.toBe(ws);
    const m = arena.allocMatrices(32);
    expect(m.m.length).toBe(512);
    expect(m.byteOffset).toBe(m.m.byteOffset);
    expect(m.byteOffset % 16).toBe(0);
    arena.dispose();
  });

  it('throws when full and refuses bad arguments', () => {
    const skeleton = createReferenceHumanoid();
    const ib = computeRestInverseBind(skeleton);
    const small = createWasmPoseArena({ capacityBytes: 2048 });
    expect(() => small.bindSkeleton(skeleton, ib)).toThrow('[pose] wasm arena full');
    expect(() => small.allocMatrices(64)).toThrow('[pose] wasm arena full');
    expect(() => small.allocMatrices(-1)).toThrow('non-negative');
    small.dispose();
    const a = createWasmPoseArena({ capacityBytes: 1 << 18 }), b = createWasmPoseArena({ capacityBytes: 1 << 18 });
    expect(() => a.bindSkeleton(skeleton, ib.subarray(16))).toThrow('16 floats per joint');
    const backwards: SkeletonDef = { ...skeleton, parents: Int16Array.of(1, -1) };
    expect(() => a.bindSkeleton(backwards, ib)).toThrow('parents must come before');
    const ws = a.bindSkeleton(skeleton, ib);
    const pose = a.allocPose(skeleton), w = a.allocMatrices(32), s = a.allocMatrices(32);
    expect(() => a.skinningMatrices(ws, pose, w, w)).toThrow('two matrix buffers');
    expect(() => a.skinningMatrices(ws, pose, w, a.allocMatrices(31))).toThrow('two matrix buffers');
    expect(() => a.skinningMatrices(ws, pose, b.allocMatrices(32), s)).toThrow('two matrix buffers');
    expect(() => a.skinningMatrices(ws, createPose(skeleton), w, s)).toThrow('[pose] skinning pose');
    expect(() => b.skinningMatrices(ws, b.allocPose(skeleton), b.allocMatrices(32), b.allocMatrices(32))).toThrow('another arena');
    a.dispose();
    expect(() => a.skinningMatrices(ws, pose, w, s)).toThrow('disposed');
    expect(() => a.bindSkeleton(skeleton, ib)).toThrow('disposed');
    b.dispose();
  });
});

describe('the wasm module', () => {
  it('stays under the 4096-byte synchronous-compile limit and exports the three kernels', () => {
    const bytes = blendWasmBytes();
    expect(bytes.length).toBeLessThan(4096);
    const names = WebAssembly.Module.exports(new WebAssembly.Module(bytes)).map((e) => e.name).sort();
    expect(names).toEqual(['blendLinear', 'sampleClip', 'skin']);
  });
});
