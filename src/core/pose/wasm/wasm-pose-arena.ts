/**
 * A pose arena in WebAssembly memory, and the SIMD kernels over it: the linear pass of the
 * blend, clip sampling, and world plus skinning matrices (blend.wat), and the blend's additive
 * pass (additive.wat, a second module over the same memory: each module must stay under 4 KB).
 * The kernels can only read poses that live in their memory, so poses that go through them
 * are allocated here; they are ordinary {@link Pose} objects (typed-array views), usable by
 * every JS function that takes a Pose. Layouts, rest poses, clips and skeletons are copied in
 * once by `bindLayout` / `bindClip` / `bindSkeleton` (wasm-blend-layout.ts and
 * wasm-clip-skin.ts have their encodings).
 *
 * Memory layout (one WebAssembly.Memory, imported by the module):
 *   [0, 4096)                   per-call table, written just before each call: 256 blend
 *                               input slots of 16 bytes (i32 r byte offset, i32 t byte
 *                               offset, f64 weight: the linear pass's for the non-additive
 *                               inputs, the additive pass's for the others); or a clip
 *                               sample's f64 a, f64 b, i32 k0, i32 k1; the skin kernel keeps
 *                               its store table at [256, 512)
 *   [4096, 4096 + capacity)     bump-allocated, never freed: poses, bound layouts, rest
 *                               poses, clips, skeletons and matrix buffers
 *   per pose, 16-byte aligned:  r f32[4n] | t f32[3n + 1] | channels f32[c] | has u8[n] |
 *                               hasChannel u8[c], padded to 16 bytes
 * The memory's initial size equals its maximum and it never grows: growing a memory
 * detaches its ArrayBuffer, which would empty every Float32Array view held by the poses.
 * The extra float after t lets the kernel load a joint's translation as one v128 at the last
 * joint without reading past the pose (the fourth lane is never used).
 */
import { clipKeysAt, type BoundClip, type ClipDef, type ClipKeys } from '../../clip/index.ts';
import type { SkeletonDef } from '../../skeleton/index.ts';
import type { BlendLayout } from '../blend.ts';
import { createPose, type Pose } from '../pose.ts';
import { additiveWasmBytes } from './additive-wasm-bytes.ts';
import { blendWasmBytes } from './blend-wasm-bytes.ts';
import {
  encodeLayout, encodeRest, type BoundLayout, type WasmBlendLayout, type WasmRest,
} from './wasm-blend-layout.ts';
import {
  encodeClip, encodeClipData, encodeMatrices, encodeSkeleton,
  type ClipData, type WasmClip, type WasmMatrices, type WasmSkeleton,
} from './wasm-clip-skin.ts';

/** Bytes of the per-call input table at address 0. */
const TABLE_BYTES = 4096;
export { WASM_BLEND_MAX_INPUTS, wasmRestBytes, type WasmBlendLayout } from './wasm-blend-layout.ts';
const PAGE_BYTES = 65536;
/** Largest memory wasm32 engines reliably give: 2 GiB. */
const MAX_MEMORY_BYTES = 2 ** 31;

/** `(module (func (result v128) (i32x4.splat (i32.const 0))))`: valid only with SIMD. */
const SIMD_PROBE = new Uint8Array([
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 8, 1, 6, 0, 65, 0, 253, 17, 11,
]);

/** True when this engine validates WebAssembly SIMD (fixed-width, 128-bit). */
export function isWasmSimdSupported(): boolean {
  return typeof WebAssembly === 'object' && WebAssembly.validate(SIMD_PROBE);
}

/** Options for {@link createWasmPoseArena}. */
export interface WasmPoseArenaOptions {
  /**
   * Bytes for poses, bound layouts, rest poses, clips, skeletons and matrices, fixed for the
   * arena's life. A 32-joint pose with no channels takes 944 bytes; a layout 16 + 32 * (12 +
   * owners rounded up to 4) at most, and with additive inputs 16 more, 4 per joint only
   * they own, and per additive input 8 + 8 per pair of its joints; a rest pose (once per
   * skeleton with additive blends) 28 per joint plus 4 ({@link wasmRestBytes}); a clip's keys
   * 28 * nFrames * joints + 4 (once per ClipDef) plus 16 + 8 * targets per BoundClip; a
   * skeleton 208 per joint pair (17 pairs for the reference humanoid) plus 16; a matrix
   * buffer 64 per joint. All rounded up to 16.
   */
  capacityBytes: number;
}

/**
 * A pose stored in a wasm arena: a {@link Pose} that also carries its byte offsets, because
 * reading `byteOffset` and `buffer` of typed arrays costs about 10 ns each in V8 (Node 20),
 * which per input per character would cost more than the kernel saves.
 */
export interface WasmPose extends Pose {
  /** `r.byteOffset`: where the rotations start in the arena's memory. */
  readonly rByteOffset: number;
  /** `t.byteOffset`: where the translations start in the arena's memory. */
  readonly tByteOffset: number;
  /** Identifies the arena that allocated it. */
  readonly arenaKey: object;
}

/** Poses in WebAssembly memory and the SIMD kernels over them. Call `dispose()` when done. */
export interface WasmPoseArena {
  /** The arena's memory (fixed size; never grows). */
  readonly memory: WebAssembly.Memory;
  /** Bytes available for poses, layouts, clips, skeletons and matrices, as asked for. */
  readonly capacityBytes: number;
  /** Bytes taken so far by everything allocated or bound here, alignment included. */
  readonly usedBytes: number;
  readonly isDisposed: boolean;
  /**
   * A pose of `skeleton` at rest, `has` all zero, stored in this arena. Bind-time. Throws
   * `[pose] wasm arena full` when it does not fit.
   */
  allocPose(skeleton: SkeletonDef, nChannels?: number): WasmPose;
  /**
   * Copies `layout`'s contributions into this arena once: per union joint, its non-additive
   * owners in input order (the first is the layout's first owner); per additive input, its
   * joints; the joints only additive inputs own. With `rest` (and additive inputs), also
   * binds that skeleton's rest pose for the additive pass (a snapshot, once per skeleton per
   * arena: 28 bytes per joint plus 4, rounded up to 16); without, `blendAdditive` binds it on
   * its first call. Bind-time. Throws `[pose] wasm arena full` when it does not fit (and then
   * takes nothing).
   */
  bindLayout(layout: BlendLayout, rest?: SkeletonDef): WasmBlendLayout;
  /**
   * The linear pass of `blendPoses` over the union joints of `wl`: writes `out.t` and
   * `out.r` exactly as blendPoses' linear average (before its accurate mode, channels and
   * additive inputs; see `blendPostLinear`). `out` and every non-additive input must be poses
   * from this arena's `allocPose` with the layout's joint count (checked); `out` must not be
   * an input. Allocates: no.
   */
  blendLinear(
    out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, wl: WasmBlendLayout, refValid: boolean,
  ): void;
  /**
   * The additive pass of `blendPoses` (the last step of `blendPostLinear`), bit for bit: the
   * joints only additive inputs own reset to `rest`'s rest pose, then each additive input with
   * a weight > 0 applied on top, in input order. Writes `out.t` and `out.r` of the additive
   * inputs' joints. `out` and every additive input must be poses of this arena with the
   * layout's joint count (checked); `rest` must have at least the layout's joints. Does
   * nothing when the layout has no additive inputs. Allocates: no, except on the first call
   * with a `rest` that this arena has not bound yet (then as `bindLayout` with `rest`).
   */
  blendAdditive(
    out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, wl: WasmBlendLayout, rest: SkeletonDef,
  ): void;
  /**
   * Copies `bound`'s targets into this arena, and its clip's keys (`clip.r`, `clip.t`) when
   * no other BoundClip of the same ClipDef brought them in: a snapshot, so later edits to the
   * clip's arrays are not seen. Cached per BoundClip object: binding it again returns the
   * same WasmClip and takes no bytes. Bind-time. Throws `[pose] wasm arena full` when it
   * does not fit, and on a clip with no frames or too few keys.
   */
  bindClip(bound: BoundClip): WasmClip;
  /**
   * `sampleClip(wclip.bound, at, out)` (src/core/clip/sample.ts) by the wasm kernel, bit for
   * bit: writes `out.r` and, when the clip has translations, `out.t` of the clip's target
   * joints. `out` must be a pose of this arena with at least `wclip.minJoints` joints
   * (checked). The time comes in an object so no double is boxed. Allocates: no.
   */
  sampleClip(wclip: WasmClip, at: { readonly time: number }, out: Pose): void;
  /**
   * Copies `skeleton`'s parents and `inverseBind` (16 floats per joint, a snapshot) into this
   * arena. Cached per (skeleton, inverseBind) pair of objects. Bind-time. Throws `[pose] wasm
   * arena full` when it does not fit.
   */
  bindSkeleton(skeleton: SkeletonDef, inverseBind: Float32Array): WasmSkeleton;
  /** A zeroed buffer of `nJoints` matrices (16 floats each) in this arena. Bind-time. */
  allocMatrices(nJoints: number): WasmMatrices;
  /**
   * Writes into `world` what `computeWorldMatrices(skeleton, pose.t, pose.r, world.m,
   * scratch)` with a Float32Array scratch writes, and into `skin` what
   * `computeSkinningMatrices(n, world.m, inverseBind, skin.m)` then writes, bit for bit.
   * `pose` must be a pose of this arena and `world`, `skin` two different buffers of it,
   * each with at least the skeleton's joints (checked). Allocates: no.
   */
  skinningMatrices(wskel: WasmSkeleton, pose: Pose, world: WasmMatrices, skin: WasmMatrices): void;
  /** Drops the arena; its poses must not be used with it afterwards. Safe to call twice. */
  dispose(): void;
}

interface KernelExports {
  blendLinear(outR: number, outT: number, layout: number, refValid: number): void;
  sampleClip(clip: number, outR: number, outT: number): void;
  skin(skeleton: number, r: number, t: number, world: number, skin: number): void;
}

interface AdditiveExports {
  additive(outR: number, outT: number, layout: number, restR: number, restT: number): void;
}

/**
 * Creates an arena of `capacityBytes`, compiling the two kernel modules synchronously (each is
 * under 4 KB, so this is allowed on a browser's main thread too). Throws when the engine has
 * no WebAssembly SIMD: check {@link isWasmSimdSupported} first and fall back to blendPoses.
 * Bind-time: allocates.
 */
export function createWasmPoseArena(options: WasmPoseArenaOptions): WasmPoseArena {
  const cap = options.capacityBytes;
  if (!Number.isInteger(cap) || cap <= 0 || cap > MAX_MEMORY_BYTES - TABLE_BYTES) {
    throw new Error(`[pose] wasm arena capacityBytes must be an integer in [1, ${MAX_MEMORY_BYTES - TABLE_BYTES}]`);
  }
  if (!isWasmSimdSupported()) throw new Error('[pose] this engine has no WebAssembly SIMD; use blendPoses');
  if (new Uint8Array(new Uint16Array([1]).buffer)[0] !== 1) {
    throw new Error('[pose] the wasm arena needs a little-endian host');
  }
  return new Arena(cap);
}

let liveArenas = 0;
/** WebAssembly pose arenas made in this thread and not yet disposed (a resource check for embedders' tests). */
export function liveWasmPoseArenas(): number {
  return liveArenas;
}

class Arena implements WasmPoseArena {
  readonly memory: WebAssembly.Memory;
  readonly capacityBytes: number;
  isDisposed = false;
  private top = TABLE_BYTES;
  private readonly limit: number;
  /** The memory's buffer (it never detaches); the encoders write through it. */
  readonly buffer: ArrayBuffer;
  private readonly i32: Int32Array;
  private readonly f64: Float64Array;
  private readonly kernel: KernelExports;
  private readonly additiveKernel: AdditiveExports;
  private readonly key: object = {};
  private readonly clips = new WeakMap<BoundClip, WasmClip>();
  private readonly keys: ClipKeys = { k0: 0, k1: 0, a: 0, b: 1 };
  private readonly clipData = new WeakMap<ClipDef, ClipData>();
  private readonly skeletons = new WeakMap<SkeletonDef, WeakMap<Float32Array, WasmSkeleton>>();
  private readonly rests = new WeakMap<SkeletonDef, WasmRest>();

  constructor(capacityBytes: number) {
    liveArenas++;
    this.capacityBytes = capacityBytes;
    this.limit = TABLE_BYTES + capacityBytes;
    const pages = Math.ceil(this.limit / PAGE_BYTES);
    this.memory = new WebAssembly.Memory({ initial: pages, maximum: pages });
    const module = new WebAssembly.Module(blendWasmBytes());
    const instance = new WebAssembly.Instance(module, { env: { memory: this.memory } });
    this.kernel = instance.exports as unknown as KernelExports;
    const additive = new WebAssembly.Instance(new WebAssembly.Module(additiveWasmBytes()), { env: { memory: this.memory } });
    this.additiveKernel = additive.exports as unknown as AdditiveExports;
    this.buffer = this.memory.buffer;
    this.i32 = new Int32Array(this.buffer, 0, TABLE_BYTES >> 2);
    this.f64 = new Float64Array(this.buffer, 0, TABLE_BYTES >> 3);
  }

  get usedBytes(): number {
    return this.top - TABLE_BYTES;
  }

  allocPose(skeleton: SkeletonDef, nChannels = 0): WasmPose {
    this.checkLive();
    const n = skeleton.parents.length, c = nChannels;
    if (!Number.isInteger(c) || c < 0) throw new Error('[pose] nChannels must be a non-negative integer');
    const rOff = this.alloc(16 * n + 4 * (3 * n + 1) + 4 * c + n + c);
    const tOff = rOff + 16 * n;
    const cOff = tOff + 4 * (3 * n + 1);
    const hOff = cOff + 4 * c;
    const b = this.buffer;
    const p = createPose(skeleton, c, {
      r: new Float32Array(b, rOff, 4 * n),
      t: new Float32Array(b, tOff, 3 * n),
      channels: new Float32Array(b, cOff, c),
      has: new Uint8Array(b, hOff, n),
      hasChannel: new Uint8Array(b, hOff + n, c),
    });
    return {
      nJoints: p.nJoints, t: p.t, r: p.r, has: p.has, channels: p.channels, hasChannel: p.hasChannel,
      rByteOffset: rOff, tByteOffset: tOff, arenaKey: this.key,
    };
  }

  bindLayout(layout: BlendLayout, rest?: SkeletonDef): WasmBlendLayout {
    this.checkLive();
    if (rest !== undefined && rest.parents.length < layout.nJoints) {
      throw new Error(`[pose] rest skeleton has ${rest.parents.length} joints, the blend layout ${layout.nJoints}`);
    }
    const top = this.top;
    const wl = encodeLayout(this, layout, this.key);
    if (rest !== undefined && wl.additiveInputs.length > 0) {
      try {
        this.bindRest(wl, rest);
      } catch (err) {
        this.top = top; // the layout was just allocated and nothing else refers to it
        throw err;
      }
    }
    return wl;
  }

  /** `out` as a pose of this arena with `nJ` joints; throws for any other. Allocates: no. */
  private checkedOutput(out: Pose, nJ: number): WasmPose {
    const o = out as WasmPose;
    if (o.arenaKey !== this.key || o.nJoints !== nJ) {
      throw new Error('[pose] blend output is not a pose of this arena with the layout\'s joints');
    }
    return o;
  }

  /**
   * Writes blend input i's byte offsets into the call table after checking it is a pose of
   * this arena with `nJ` joints (the weight is the caller's: no double crosses this call).
   * Allocates: no.
   */
  private tableInput(i: number, input: Pose, nJ: number): void {
    const p = input as WasmPose;
    if (p.arenaKey !== this.key || p.nJoints !== nJ) {
      throw new Error(`[pose] blend input ${i} is not a pose of this arena with the layout's joints`);
    }
    this.i32[4 * i] = p.rByteOffset;
    this.i32[4 * i + 1] = p.tByteOffset;
  }

  blendLinear(
    out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, wl: WasmBlendLayout, refValid: boolean,
  ): void {
    if (this.isDisposed) throw new Error('[pose] wasm arena is disposed');
    if (wl.arenaKey !== this.key) throw new Error('[pose] blend layout was bound by another arena');
    const nJ = wl.nJoints, additive = wl.layout.additive;
    const o = this.checkedOutput(out, nJ);
    const f64 = this.f64;
    for (let i = 0; i < wl.nInputs; i++) {
      if (additive[i] === 1) continue;
      this.tableInput(i, inputs[i], nJ);
      const w = weights[i];
      f64[2 * i + 1] = w > 0 && w !== Infinity ? w : 0;
    }
    this.kernel.blendLinear(o.rByteOffset, o.tByteOffset, wl.byteOffset, refValid ? 1 : 0);
  }

  blendAdditive(
    out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, wl: WasmBlendLayout, rest: SkeletonDef,
  ): void {
    if (this.isDisposed) throw new Error('[pose] wasm arena is disposed');
    if (wl.arenaKey !== this.key) throw new Error('[pose] blend layout was bound by another arena');
    const bl = wl as BoundLayout, idx = bl.additiveInputs, nAdd = idx.length;
    if (nAdd === 0) return;
    if (bl.rest !== rest) this.bindRest(bl, rest);
    const nJ = bl.nJoints;
    const o = this.checkedOutput(out, nJ);
    const f64 = this.f64;
    for (let k = 0; k < nAdd; k++) {
      const i = idx[k];
      this.tableInput(i, inputs[i], nJ);
      // blendPostLinear's weight: skipped unless > 0 (NaN too), capped at 1
      const w = weights[i];
      f64[2 * i + 1] = w > 0 ? (w > 1 ? 1 : w) : 0;
    }
    this.additiveKernel.additive(
      o.rByteOffset, o.tByteOffset, bl.additiveByteOffset, bl.restRByteOffset, bl.restTByteOffset,
    );
  }

  bindClip(bound: BoundClip): WasmClip {
    this.checkLive();
    let wc = this.clips.get(bound);
    if (wc !== undefined) return wc;
    const top = this.top;
    let data = this.clipData.get(bound.clip);
    const fresh = data === undefined;
    data ??= encodeClipData(this, bound.clip);
    try {
      wc = encodeClip(this, bound, data, this.key);
    } catch (err) {
      if (fresh) this.top = top; // the keys were just allocated and nothing else refers to them
      throw err;
    }
    if (fresh) this.clipData.set(bound.clip, data);
    this.clips.set(bound, wc);
    return wc;
  }

  sampleClip(wclip: WasmClip, at: { readonly time: number }, out: Pose): void {
    if (this.isDisposed) throw new Error('[pose] wasm arena is disposed');
    const o = out as WasmPose;
    if (wclip.arenaKey !== this.key) throw new Error('[pose] clip was bound by another arena');
    if (o.arenaKey !== this.key || o.nJoints < wclip.minJoints) {
      throw new Error('[pose] clip sample output is not a pose of this arena with the clip\'s joints');
    }
    // sampleClip's frame arithmetic: the same function
    const keys = clipKeysAt(wclip, at, this.keys);
    let k0 = keys.k0, k1 = keys.k1, a = keys.a, b = keys.b;
    if (!(k0 >= 0)) {
      // a NaN or wrapped-negative frame: JS reads undefined keys, which makes every value NaN
      k0 = 0; k1 = 0; a = Number.NaN; b = Number.NaN;
    }
    const f64 = this.f64, i32 = this.i32;
    f64[0] = a; f64[1] = b; i32[4] = k0; i32[5] = k1;
    this.kernel.sampleClip(wclip.byteOffset, o.rByteOffset, o.tByteOffset);
  }

  bindSkeleton(skeleton: SkeletonDef, inverseBind: Float32Array): WasmSkeleton {
    this.checkLive();
    let perSkeleton = this.skeletons.get(skeleton);
    let ws = perSkeleton?.get(inverseBind);
    if (ws !== undefined) return ws;
    ws = encodeSkeleton(this, skeleton, inverseBind, this.key);
    if (perSkeleton === undefined) {
      perSkeleton = new WeakMap();
      this.skeletons.set(skeleton, perSkeleton);
    }
    perSkeleton.set(inverseBind, ws);
    return ws;
  }

  allocMatrices(nJoints: number): WasmMatrices {
    this.checkLive();
    return encodeMatrices(this, nJoints, this.key);
  }

  skinningMatrices(wskel: WasmSkeleton, pose: Pose, world: WasmMatrices, skin: WasmMatrices): void {
    if (this.isDisposed) throw new Error('[pose] wasm arena is disposed');
    const key = this.key, n = wskel.nJoints, p = pose as WasmPose;
    if (wskel.arenaKey !== key) throw new Error('[pose] skeleton was bound by another arena');
    if (p.arenaKey !== key || p.nJoints < n) throw new Error('[pose] skinning pose is not a pose of this arena with the skeleton\'s joints');
    if (world.arenaKey !== key || skin.arenaKey !== key || world.nJoints < n || skin.nJoints < n || world === skin) {
      throw new Error('[pose] world and skin must be two matrix buffers of this arena with the skeleton\'s joints');
    }
    this.kernel.skin(wskel.byteOffset, p.rByteOffset, p.tByteOffset, world.byteOffset, skin.byteOffset);
  }

  dispose(): void {
    if (!this.isDisposed) liveArenas--;
    this.isDisposed = true;
  }

  /** Points `wl`'s additive pass at `skeleton`'s rest pose, copied in once per skeleton. */
  private bindRest(wl: BoundLayout, skeleton: SkeletonDef): void {
    let rest = this.rests.get(skeleton);
    if (rest === undefined) {
      rest = encodeRest(this, skeleton);
      this.rests.set(skeleton, rest);
    }
    wl.setRest(skeleton, rest);
  }

  private checkLive(): void {
    if (this.isDisposed) throw new Error('[pose] wasm arena is disposed');
  }

  /** Reserves `bytes` (rounded up to 16) and returns their 16-byte aligned offset. */
  alloc(bytes: number): number {
    const size = (bytes + 15) & ~15;
    if (this.top + size > this.limit) {
      throw new Error(
        `[pose] wasm arena full: ${size} bytes asked, ${this.limit - this.top} of ${this.capacityBytes} left`,
      );
    }
    const at = this.top;
    this.top += size;
    return at;
  }
}
