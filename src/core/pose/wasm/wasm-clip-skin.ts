/**
 * Bound clips, bound skeletons and matrix buffers of a wasm pose arena: their types and the
 * bind-time encoders that copy them into the arena's memory (layouts in blend.wat's header).
 * The per-frame calls that use them are `WasmPoseArena.sampleClip` and `skinningMatrices`.
 *
 * Arena memory, per bound clip (each block 16-byte aligned):
 *   clip data, shared by every BoundClip of one ClipDef:
 *     r f32[4 * nFrames * nChannels] | t f32[3 * nFrames * nChannels + 1] (when the clip has t)
 *   per BoundClip: header i32[4] (r offset, t offset or 0, entry count, nChannels), then one
 *     (i32 channel, i32 joint) entry per channel whose target is not -1, in channel order
 * Per bound skeleton: header i32[4] (pair count, inverse bind offset), then per joint pair
 *   (scheduleJointPairs) i32[4] (joint, joint2, parent, parent2; -1 for a root); then per
 *   pair the inverse bind matrices as f64x2 (joint, joint2) for rows 0-2 of columns 0-3.
 */
import type { BoundClip, ClipDef } from '../../clip/index.ts';
import type { SkeletonDef } from '../../skeleton/index.ts';

/** A BoundClip copied into a wasm arena by `WasmPoseArena.bindClip`. */
export interface WasmClip {
  /** The binding it was made from (its data is copied once, at bind time). */
  readonly bound: BoundClip;
  /** Where the encoded clip header starts in the arena's memory. */
  readonly byteOffset: number;
  /** The clip's nFrames, fps and loop, as sampleClip reads them. */
  readonly nFrames: number;
  readonly fps: number;
  readonly loop: boolean;
  /** Poses sampled into must have at least this many joints (largest target + 1). */
  readonly minJoints: number;
  /** Identifies the arena that bound it. */
  readonly arenaKey: object;
}

/** A skeleton and inverse bind matrices copied into a wasm arena by `bindSkeleton`. */
export interface WasmSkeleton {
  readonly skeleton: SkeletonDef;
  readonly inverseBind: Float32Array;
  /** Where the encoded skeleton starts in the arena's memory. */
  readonly byteOffset: number;
  readonly nJoints: number;
  /** Identifies the arena that bound it. */
  readonly arenaKey: object;
}

/** A matrix buffer in a wasm arena: 16 floats per joint, column-major, from `allocMatrices`. */
export interface WasmMatrices {
  /** The matrices, a view of the arena's memory (never detaches: the memory never grows). */
  readonly m: Float32Array;
  /** `m.byteOffset`, kept apart because reading it off the view costs about 10 ns in V8. */
  readonly byteOffset: number;
  readonly nJoints: number;
  /** Identifies the arena that allocated it. */
  readonly arenaKey: object;
}

/** The two things the encoders need from an arena: its bump allocator and its buffer. */
export interface ArenaAllocator {
  /** Reserves `bytes` (rounded up to 16), returns their 16-byte aligned offset, or throws. */
  alloc(bytes: number): number;
  readonly buffer: ArrayBuffer;
}

/** Byte offsets of a clip's key data in arena memory (t 0 when the clip has none). */
export interface ClipData {
  readonly rOffset: number;
  readonly tOffset: number;
}

/**
 * Copies `clip`'s r (and t) into the arena. Throws on a clip without frames or with arrays
 * shorter than nFrames * joints say (JS sampling would read undefined there). Bind-time.
 */
export function encodeClipData(mem: ArenaAllocator, clip: ClipDef): ClipData {
  const nf = clip.nFrames, nc = clip.joints.length;
  if (!Number.isInteger(nf) || nf < 1) throw new Error(`[pose] clip "${clip.name}" needs nFrames >= 1 to bind`);
  const nr = 4 * nf * nc, nt = 3 * nf * nc;
  if (clip.r.length < nr || (clip.t !== undefined && clip.t.length < nt)) {
    throw new Error(`[pose] clip "${clip.name}" has fewer keys than nFrames x joints`);
  }
  const t = clip.t;
  // one block, so that a clip that does not fit takes nothing
  const rBytes = (4 * nr + 15) & ~15;
  const at = mem.alloc(rBytes + (t === undefined ? 0 : 4 * (nt + 1)));
  new Float32Array(mem.buffer, at, nr).set(clip.r.subarray(0, nr));
  if (t === undefined) return { rOffset: at, tOffset: 0 };
  new Float32Array(mem.buffer, at + rBytes, nt).set(t.subarray(0, nt));
  return { rOffset: at, tOffset: at + rBytes };
}

/** Encodes `bound`'s targets over `data` (see the file header). Bind-time. */
export function encodeClip(mem: ArenaAllocator, bound: BoundClip, data: ClipData, arenaKey: object): WasmClip {
  const clip = bound.clip, targets = bound.targets, nc = clip.joints.length;
  if (targets.length !== nc) throw new Error('[pose] bound clip targets do not match its joints');
  let m = 0, maxJ = -1;
  for (let c = 0; c < nc; c++) {
    if (targets[c] < 0) continue;
    m++;
    if (targets[c] > maxJ) maxJ = targets[c];
  }
  const at = mem.alloc(16 + 8 * m);
  const head = new Int32Array(mem.buffer, at, 4 + 2 * m);
  head[0] = data.rOffset; head[1] = data.tOffset; head[2] = m; head[3] = nc;
  let k = 4;
  for (let c = 0; c < nc; c++) {
    if (targets[c] < 0) continue;
    head[k++] = c;
    head[k++] = targets[c];
  }
  return {
    bound, byteOffset: at, nFrames: clip.nFrames, fps: clip.fps, loop: clip.loop, minJoints: maxJ + 1, arenaKey,
  };
}

/**
 * Encodes `skeleton`'s parents and copies `inverseBind` (16 floats per joint). Throws when
 * a parent does not come before its child or the matrices are too few. Bind-time.
 */
export function encodeSkeleton(
  mem: ArenaAllocator, skeleton: SkeletonDef, inverseBind: Float32Array, arenaKey: object,
): WasmSkeleton {
  const parents = skeleton.parents, n = parents.length;
  if (inverseBind.length < 16 * n) throw new Error('[pose] inverseBind needs 16 floats per joint');
  for (let j = 0; j < n; j++) {
    if (parents[j] >= j) throw new Error('[pose] skeleton parents must come before their children');
  }
  const pairs = scheduleJointPairs(parents);
  const nPairs = pairs.length >> 1;
  const headBytes = 16 + 16 * nPairs;
  const at = mem.alloc(headBytes + 192 * nPairs);
  const head = new Int32Array(mem.buffer, at, 4 + 4 * nPairs);
  head[0] = nPairs; head[1] = at + headBytes;
  // per pair: the two joints and their parents (-1: a root); then per pair the inverse bind
  // matrices as f64x2 (joint, joint2) for rows 0-2 of each column (m4MultiplyAffine never
  // reads row 3): the values are the float32 ones, exactly
  const ib = new Float64Array(mem.buffer, at + headBytes, 24 * nPairs);
  for (let k = 0; k < nPairs; k++) {
    const a = pairs[2 * k], b = pairs[2 * k + 1];
    head[4 + 4 * k] = a; head[5 + 4 * k] = b; head[6 + 4 * k] = parents[a]; head[7 + 4 * k] = parents[b];
    for (let c = 0; c < 4; c++) {
      for (let r = 0; r < 3; r++) {
        ib[24 * k + 2 * (3 * c + r)] = inverseBind[16 * a + 4 * c + r];
        ib[24 * k + 2 * (3 * c + r) + 1] = inverseBind[16 * b + 4 * c + r];
      }
    }
  }
  return { skeleton, inverseBind, byteOffset: at, nJoints: n, arenaKey };
}

/**
 * The skin kernel's order: joints two at a time (flattened pairs), each pair's parents in
 * earlier pairs, roots paired only with roots, a joint left alone paired with itself. Among
 * the joints whose parents are done it takes the two with the longest chain of descendants
 * below them (the lower index on a tie), so that long chains start early and the few
 * self-pairs fall at the ends of chains. Bind-time.
 */
export function scheduleJointPairs(parents: Int16Array): number[] {
  const n = parents.length, done = new Uint8Array(n), height = new Int32Array(n), order: number[] = [];
  for (let j = n - 1; j >= 0; j--) {
    const p = parents[j];
    if (p >= 0 && height[j] + 1 > height[p]) height[p] = height[j] + 1;
  }
  const roots: number[] = [];
  for (let j = 0; j < n; j++) if (parents[j] < 0) roots.push(j);
  for (let k = 0; k < roots.length; k += 2) {
    const a = roots[k], b = roots[Math.min(k + 1, roots.length - 1)];
    order.push(a, b);
    done[a] = 1; done[b] = 1;
  }
  for (let left = n - roots.length; left > 0;) {
    let a = -1, b = -1;
    for (let j = 0; j < n; j++) {
      if (done[j] || done[parents[j]] !== 1) continue;
      if (a < 0 || height[j] > height[a]) { b = a; a = j; }
      else if (b < 0 || height[j] > height[b]) b = j;
    }
    if (b < 0) b = a;
    done[a] = 1; done[b] = 1;
    order.push(a, b);
    left -= a === b ? 1 : 2;
  }
  return order;
}

/** A zeroed matrix buffer of `nJoints` joints. Bind-time. */
export function encodeMatrices(mem: ArenaAllocator, nJoints: number, arenaKey: object): WasmMatrices {
  if (!Number.isInteger(nJoints) || nJoints < 0) throw new Error('[pose] nJoints must be a non-negative integer');
  const at = mem.alloc(64 * nJoints);
  return { m: new Float32Array(mem.buffer, at, 16 * nJoints), byteOffset: at, nJoints, arenaKey };
}
