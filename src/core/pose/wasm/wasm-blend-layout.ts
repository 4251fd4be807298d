/**
 * Bound blend layouts and rest poses of a wasm pose arena: their types and the bind-time
 * encoders that copy them into the arena's memory. The per-frame calls that read them are
 * `WasmPoseArena.blendLinear` (blend.wat) and `blendAdditive` (additive.wat).
 *
 * Arena memory, per bound layout (one block, 16-byte aligned; a layout that does not fit
 * takes nothing):
 *   the linear part (blend.wat): i32 entry count, from +16 per union joint j: i32 12*j,
 *     i32 16*j, i32 owner count n, n u8 non-additive owner indices padded to 4 bytes
 *   the additive part, at the next 16 bytes, when the layout has additive inputs
 *     (additive.wat): i32 U, i32 A, from +16 U i32 joints only additive inputs own, then per
 *     additive input i32 16*i, i32 pair count P, P pairs of i32 joints
 * Per bound rest pose (once per skeleton per arena): r f32[4n] | t f32[3n + 1], 16-byte aligned.
 */
import type { SkeletonDef } from '../../skeleton/index.ts';
import type { BlendLayout } from '../blend.ts';
import type { ArenaAllocator } from './wasm-clip-skin.ts';

/** Most inputs a blend may have here: owner indices are stored as bytes. */
export const WASM_BLEND_MAX_INPUTS = 256;

/** A blend layout copied into an arena's memory by {@link WasmPoseArena.bindLayout}. */
export interface WasmBlendLayout {
  /** The layout it was bound from. */
  readonly layout: BlendLayout;
  /** Where the encoded layout starts in the arena's memory (see blend.wat). */
  readonly byteOffset: number;
  /** Bytes of the whole block: the linear part and the additive part. */
  readonly byteLength: number;
  readonly nJoints: number;
  readonly nInputs: number;
  /** The additive inputs' indices, ascending (empty: the blend has no additive pass). */
  readonly additiveInputs: Uint8Array;
  /** Where the additive part starts (see additive.wat); 0 when there are no additive inputs. */
  readonly additiveByteOffset: number;
  /**
   * The skeleton whose rest pose the additive pass reads: `bindLayout`'s `rest`, else the
   * last one `blendAdditive` was called with; null until either.
   */
  readonly rest: SkeletonDef | null;
  /** Identifies the arena that bound it. */
  readonly arenaKey: object;
}

/** A skeleton's rest pose copied into an arena (shared by every layout bound to it). */
export interface WasmRest {
  readonly rByteOffset: number;
  readonly tByteOffset: number;
  readonly nJoints: number;
}

/** The arena's own view of a bound layout: the rest it reads is rebound in place. */
export class BoundLayout implements WasmBlendLayout {
  rest: SkeletonDef | null = null;
  /** The bound rest pose's r and t in the arena (0 while `rest` is null). */
  restRByteOffset = 0;
  restTByteOffset = 0;
  readonly nJoints: number;
  readonly nInputs: number;

  constructor(
    readonly layout: BlendLayout, readonly byteOffset: number, readonly byteLength: number,
    readonly additiveInputs: Uint8Array, readonly additiveByteOffset: number, readonly arenaKey: object,
  ) {
    this.nJoints = layout.nJoints;
    this.nInputs = layout.nInputs;
  }

  /** Points the additive pass at `rest` (bound by {@link encodeRest}) for `skeleton`. */
  setRest(skeleton: SkeletonDef, rest: WasmRest): void {
    if (rest.nJoints < this.nJoints) {
      throw new Error(`[pose] rest skeleton has ${rest.nJoints} joints, the blend layout ${this.nJoints}`);
    }
    this.rest = skeleton;
    this.restRByteOffset = rest.rByteOffset;
    this.restTByteOffset = rest.tByteOffset;
  }
}

/**
 * Copies `layout`'s contributions into the arena (see the file header): per union joint its
 * non-additive owners in input order (the first is the layout's first owner); per additive
 * input its joints in pairs; the joints only additive inputs own. Throws on more than
 * {@link WASM_BLEND_MAX_INPUTS} inputs or an inconsistent layout. Bind-time.
 */
export function encodeLayout(mem: ArenaAllocator, layout: BlendLayout, arenaKey: object): BoundLayout {
  const nIn = layout.nInputs, nJ = layout.nJoints, union = layout.union;
  if (nIn > WASM_BLEND_MAX_INPUTS) throw new Error(`[pose] a wasm blend takes at most ${WASM_BLEND_MAX_INPUTS} inputs`);
  const owners: number[][] = [];
  for (let j = 0; j < nJ; j++) owners.push([]);
  const additive: number[] = [];
  const additiveOnly = new Uint8Array(nJ);
  for (let i = 0; i < nIn; i++) {
    const list = layout.lists[i];
    for (let k = 0; k < list.length; k++) {
      const j = list[k];
      if (!(j >= 0 && j < nJ) || (k > 0 && j <= list[k - 1])) throw new Error('[pose] blend layout is inconsistent');
      if (layout.additive[i] !== 1) owners[j].push(i);
      else if (layout.firstOwner[j] < 0) additiveOnly[j] = 1;
    }
    if (layout.additive[i] === 1) additive.push(i);
  }
  let linear = 16;
  for (let k = 0; k < union.length; k++) linear += 12 + ((owners[union[k]].length + 3) & ~3);
  const linearBytes = linear;
  linear = (linear + 15) & ~15;
  let nOnly = 0;
  for (let j = 0; j < nJ; j++) nOnly += additiveOnly[j];
  let extra = 0;
  if (additive.length > 0) {
    extra = 16 + 4 * nOnly;
    for (let k = 0; k < additive.length; k++) extra += 8 + 8 * ((layout.lists[additive[k]].length + 1) >> 1);
  }
  const size = extra > 0 ? linear + extra : linearBytes;
  const base = mem.alloc(size);
  const view = new DataView(mem.buffer, base, size);
  view.setInt32(0, union.length, true);
  let p = 16;
  for (let k = 0; k < union.length; k++) {
    const j = union[k], own = owners[j];
    if (own.length === 0 || own[0] !== layout.firstOwner[j]) throw new Error('[pose] blend layout is inconsistent');
    view.setInt32(p, 12 * j, true);
    view.setInt32(p + 4, 16 * j, true);
    view.setInt32(p + 8, own.length, true);
    for (let m = 0; m < own.length; m++) view.setUint8(p + 12 + m, own[m]);
    p += 12 + ((own.length + 3) & ~3);
  }
  if (additive.length > 0) {
    p = linear;
    view.setInt32(p, nOnly, true);
    view.setInt32(p + 4, additive.length, true);
    p += 16;
    for (let j = 0; j < nJ; j++) {
      if (additiveOnly[j] !== 1) continue;
      view.setInt32(p, j, true);
      p += 4;
    }
    for (let k = 0; k < additive.length; k++) {
      const list = layout.lists[additive[k]], m = list.length;
      view.setInt32(p, 16 * additive[k], true);
      view.setInt32(p + 4, (m + 1) >> 1, true);
      p += 8;
      for (let q = 0; q < m; q += 2) {
        view.setInt32(p, list[q], true);
        view.setInt32(p + 4, list[q + 1 < m ? q + 1 : q], true);
        p += 8;
      }
    }
  }
  return new BoundLayout(
    layout, base, size, Uint8Array.from(additive), additive.length > 0 ? base + linear : 0, arenaKey,
  );
}

/** Arena bytes a bound rest pose of `nJoints` joints takes: r, t and t's padding float, to 16. */
export function wasmRestBytes(nJoints: number): number {
  return (16 * nJoints + 4 * (3 * nJoints + 1) + 15) & ~15;
}

/**
 * Copies `skeleton`'s restR and restT into the arena (a snapshot: later edits to them are not
 * seen). Bind-time.
 */
export function encodeRest(mem: ArenaAllocator, skeleton: SkeletonDef): WasmRest {
  const n = skeleton.parents.length;
  if (skeleton.restR.length < 4 * n || skeleton.restT.length < 3 * n) {
    throw new Error('[pose] skeleton rest pose is shorter than its joints');
  }
  const at = mem.alloc(wasmRestBytes(n));
  new Float32Array(mem.buffer, at, 4 * n).set(skeleton.restR.subarray(0, 4 * n));
  new Float32Array(mem.buffer, at + 16 * n, 3 * n).set(skeleton.restT.subarray(0, 3 * n));
  return { rByteOffset: at, tByteOffset: at + 16 * n, nJoints: n };
}
