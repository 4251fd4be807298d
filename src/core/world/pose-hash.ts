/**
 * The pose hash (DESIGN.md section 8): FNV-1a 32-bit (offset basis 0x811c9dc5, prime
 * 0x01000193, one byte at a time, `h = (h ^ byte) * prime mod 2^32`) over a byte stream that
 * another implementation can rebuild exactly:
 *
 *   float32 array   each element's IEEE-754 binary32 bit pattern as 4 bytes, little-endian,
 *                   read from the raw bits (NaN payloads and -0 kept as stored)
 *   number          rounded to float32 (round to nearest even), then as one float32 above
 *   uint32          4 bytes, little-endian
 *   string          its UTF-8 byte length as a uint32, then the UTF-8 bytes (lone surrogates
 *                   as U+FFFD, as TextEncoder)
 *
 * {@link hashPoses} streams, for each character in ascending id order (ids compared by
 * UTF-16 code units, JavaScript's `<`): the id as a string, every element of `t`, every
 * element of `r`, every element of `rootPosition` as a number, then `rootHeading` as a
 * number. No separators or counts besides the string length. The hash is
 * non-cryptographic: it tells runs apart, nothing more.
 */
import { FNV1A32_OFFSET, FNV1A32_PRIME, fnv1a32Utf8 } from './rng.ts';

/** An incremental pose hasher. Owns its scratch buffers; reuse one per caller. */
export interface PoseHasher {
  /** Starts over from the FNV-1a offset basis. Allocates: no. */
  reset(): void;
  /**
   * Hashes the raw bits of every element of `a` (a view: only its own byteOffset/length
   * range is read). Allocates: no while consecutive calls pass views of the same buffer
   * (the hasher keeps one Uint32Array over the last buffer seen); one view when the buffer
   * changes.
   */
  addFloat32Array(a: Float32Array): void;
  /** Hashes `x` rounded to float32. Allocates: no. */
  addFloat(x: number): void;
  /** Hashes `w` (taken mod 2^32) as a uint32. Allocates: no. */
  addUint32(w: number): void;
  /** Hashes `s` as a length-prefixed UTF-8 string. Allocates: no. */
  addString(s: string): void;
  /** The hash so far, a uint32. Allocates: no. */
  value(): number;
}

/** One character's final pose and root placement, as hashed by {@link hashPoses}. */
export interface PoseHashInput {
  /** The character id; unique within the list. */
  id: string;
  /** Local translations, 3 per joint. */
  t: Float32Array;
  /** Local rotations, 4 per joint, x y z w. */
  r: Float32Array;
  /** Root position in metres (3 numbers expected; every element is hashed). */
  rootPosition: ArrayLike<number>;
  /** Root heading in radians. */
  rootHeading: number;
}

/** Feeds the 4 little-endian bytes of uint32 `w` into hash `h`. Allocates: no. */
function fnvWord(h: number, w: number): number {
  h = Math.imul(h ^ (w & 0xff), FNV1A32_PRIME);
  h = Math.imul(h ^ ((w >>> 8) & 0xff), FNV1A32_PRIME);
  h = Math.imul(h ^ ((w >>> 16) & 0xff), FNV1A32_PRIME);
  return Math.imul(h ^ (w >>> 24), FNV1A32_PRIME);
}

/** The UTF-8 byte length of `s` (lone surrogates count as the 3 bytes of U+FFFD). Allocates: no. */
function utf8ByteLength(s: string): number {
  let bytes = 0;
  const n = s.length;
  for (let i = 0; i < n; i++) {
    const c = s.charCodeAt(i);
    if (c < 0x80) bytes += 1;
    else if (c < 0x800) bytes += 2;
    else if (c >= 0xd800 && c <= 0xdbff && i + 1 < n) {
      const lo = s.charCodeAt(i + 1);
      if (lo >= 0xdc00 && lo <= 0xdfff) { bytes += 4; i++; } else bytes += 3;
    } else bytes += 3;
  }
  return bytes;
}

const EMPTY_VIEW: Uint32Array<ArrayBufferLike> = new Uint32Array(0);

class FnvPoseHasher implements PoseHasher {
  private h = FNV1A32_OFFSET | 0;
  // Reading bits through a Uint32Array over the caller's buffer, rather than copying each
  // float through a number, keeps NaN payloads intact (engines may canonicalise NaNs).
  private viewBuffer: ArrayBufferLike | null = null;
  private view: Uint32Array<ArrayBufferLike> = EMPTY_VIEW;
  private readonly scratchF32 = new Float32Array(1);
  private readonly scratchU32 = new Uint32Array(this.scratchF32.buffer);

  reset(): void {
    this.h = FNV1A32_OFFSET | 0;
  }

  addFloat32Array(a: Float32Array): void {
    const n = a.length;
    if (n === 0) return;
    // A Float32Array's byteOffset is always a multiple of 4, so its words line up.
    const start = a.byteOffset >>> 2;
    if (a.buffer !== this.viewBuffer || start + n > this.view.length) {
      this.viewBuffer = a.buffer;
      this.view = new Uint32Array(a.buffer, 0, a.buffer.byteLength >>> 2);
    }
    const v = this.view;
    let h = this.h;
    for (let i = 0; i < n; i++) h = fnvWord(h, v[start + i]);
    this.h = h;
  }

  addFloat(x: number): void {
    this.scratchF32[0] = x;
    this.h = fnvWord(this.h, this.scratchU32[0]);
  }

  addUint32(w: number): void {
    this.h = fnvWord(this.h, w >>> 0);
  }

  addString(s: string): void {
    this.h = fnvWord(this.h, utf8ByteLength(s)) | 0;
    this.h = fnv1a32Utf8(this.h, s) | 0;
  }

  value(): number {
    return this.h >>> 0;
  }

  /** Drops the cached view, so the hasher keeps no caller buffer alive. */
  forgetBuffer(): void {
    this.viewBuffer = null;
    this.view = EMPTY_VIEW;
  }
}

/** A new pose hasher at the offset basis. */
export function createPoseHasher(): PoseHasher {
  return new FnvPoseHasher();
}

const sharedHasher = new FnvPoseHasher();
const sortScratch: PoseHashInput[] = [];

/** Orders by id (code-unit order, the same in every engine): the world's character order. */
export function compareById(a: { readonly id: string }, b: { readonly id: string }): number {
  return a.id < b.id ? -1 : a.id > b.id ? 1 : 0;
}

/**
 * The pose hash of a set of characters (format in the file header). The order of `chars`
 * does not matter; it is not mutated (a module scratch array is sorted instead). Throws on
 * duplicate ids. Allocates: nothing per float; one Uint32Array view per distinct buffer
 * per call, and whatever the engine's sort allocates.
 */
export function hashPoses(chars: readonly PoseHashInput[]): number {
  const list = sortScratch;
  list.length = 0;
  for (let i = 0; i < chars.length; i++) list.push(chars[i]);
  list.sort(compareById);
  try {
    const hasher = sharedHasher;
    hasher.reset();
    for (let i = 0; i < list.length; i++) {
      const c = list[i];
      if (i > 0 && list[i - 1].id === c.id) throw new Error(`[world] hashPoses: duplicate character id "${c.id}"`);
      hasher.addString(c.id);
      hasher.addFloat32Array(c.t);
      hasher.addFloat32Array(c.r);
      const p = c.rootPosition;
      for (let k = 0; k < p.length; k++) hasher.addFloat(p[k]);
      hasher.addFloat(c.rootHeading);
    }
    return hasher.value();
  } finally {
    // Drop the references so module state keeps no poses alive.
    list.length = 0;
    sharedHasher.forgetBuffer();
  }
}
