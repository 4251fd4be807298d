/**
 * Seeded random numbers for the world (DESIGN.md section 8). The generator is sfc32
 * (Chris Doty-Humphrey's Small Fast Counting generator, 32-bit variant, as in PractRand):
 * 128 bits of state, the last word a counter, so every state (all zeros included) has a
 * period of at least 2^32 and about 2^127 on average. The whole state is one
 * `Uint32Array(4)`, laid out
 *   [0] a   [1] b   [2] c   [3] counter
 * so a world snapshot copies it with {@link Rng.state} and puts it back with
 * {@link Rng.setState}.
 *
 * Every operation is integer arithmetic on exact doubles (`Math.imul`, shifts, `>>> 0`,
 * stores into the Uint32Array), plus IEEE-754 `+ - * /` and `Math.sqrt` in
 * {@link Rng.normal}, so the same seed gives the same numbers, bit for bit, in every engine.
 * No engine-defined function (`Math.log`, `Math.cos`, ...) is used.
 */

/** The FNV-1a 32-bit offset basis. */
export const FNV1A32_OFFSET = 0x811c9dc5;
/** The FNV-1a 32-bit prime. */
export const FNV1A32_PRIME = 0x01000193;

const GOLDEN = 0x9e3779b9; // 2^32 / phi, the Weyl increment of splitmix32
const TWO_POW_32 = 4294967296;
const TWO_POW_MINUS_32 = 1 / TWO_POW_32;
const LN2 = 0.6931471805599453; // the double nearest ln 2
const SQRT1_2 = 0.7071067811865476;

/**
 * Feeds one byte into an FNV-1a 32-bit hash. Allocates: no.
 */
function fnvByte(h: number, byte: number): number {
  return Math.imul(h ^ byte, FNV1A32_PRIME);
}

/**
 * Continues the FNV-1a 32-bit hash `hash` over the UTF-8 bytes of `str` (lone surrogates
 * encode as U+FFFD, as `TextEncoder` does) and returns the new hash as a uint32. Start from
 * {@link FNV1A32_OFFSET}. Allocates: no.
 */
export function fnv1a32Utf8(hash: number, str: string): number {
  let h = hash | 0;
  const n = str.length;
  for (let i = 0; i < n; i++) {
    let c = str.charCodeAt(i);
    if (c < 0x80) {
      h = fnvByte(h, c);
      continue;
    }
    if (c < 0x800) {
      h = fnvByte(h, 0xc0 | (c >>> 6));
      h = fnvByte(h, 0x80 | (c & 0x3f));
      continue;
    }
    if (c >= 0xd800 && c <= 0xdfff) {
      const lo = i + 1 < n ? str.charCodeAt(i + 1) : 0;
      if (c <= 0xdbff && lo >= 0xdc00 && lo <= 0xdfff) {
        const cp = 0x10000 + ((c - 0xd800) << 10) + (lo - 0xdc00);
        h = fnvByte(h, 0xf0 | (cp >>> 18));
        h = fnvByte(h, 0x80 | ((cp >>> 12) & 0x3f));
        h = fnvByte(h, 0x80 | ((cp >>> 6) & 0x3f));
        h = fnvByte(h, 0x80 | (cp & 0x3f));
        i++;
        continue;
      }
      c = 0xfffd;
    }
    h = fnvByte(h, 0xe0 | (c >>> 12));
    h = fnvByte(h, 0x80 | ((c >>> 6) & 0x3f));
    h = fnvByte(h, 0x80 | (c & 0x3f));
  }
  return h >>> 0;
}

/**
 * FNV-1a 32-bit hash of the UTF-8 bytes of `str`, as a uint32 (`fnv1a32('a') === 0xe40c292c`).
 * Non-cryptographic. Allocates: no.
 */
export function fnv1a32(str: string): number {
  return fnv1a32Utf8(FNV1A32_OFFSET, str);
}

/**
 * The splitmix32 output finaliser (the "lowbias32" constants of Chris Wellons' hash
 * prospector): a bijection on uint32 with good avalanche. `mix32(0) === 0`.
 * Allocates: no.
 */
export function mix32(x: number): number {
  let z = x | 0;
  z = Math.imul(z ^ (z >>> 16), 0x21f0aaad);
  z = Math.imul(z ^ (z >>> 15), 0x735a2d97);
  return (z ^ (z >>> 15)) >>> 0;
}

/**
 * Writes the initial sfc32 state for the 64-bit key (k0, k1) into `out`, then runs 12
 * rounds, as PractRand's seeding does, so nearby keys diverge. Distinct keys give distinct
 * states: a and b are bijections of k0 and k1, and the sfc32 round is a bijection.
 *   a = mix32(k0 + G), b = mix32(k1 + 2G), c = mix32((k0 ^ k1) + 3G), counter = 1,
 * with G = 0x9e3779b9 and sums mod 2^32.
 */
function seedState(out: Uint32Array, k0: number, k1: number): void {
  out[0] = mix32((k0 + GOLDEN) | 0);
  out[1] = mix32((k1 + 2 * GOLDEN) | 0);
  out[2] = mix32(((k0 ^ k1) + 3 * GOLDEN) | 0);
  out[3] = 1;
  for (let i = 0; i < 12; i++) sfc32(out);
}

/** One sfc32 round on `s`; returns the output as a uint32. Allocates: no. */
function sfc32(s: Uint32Array): number {
  const a = s[0], b = s[1], c = s[2], d = s[3];
  const t = (((a + b) | 0) + d) | 0;
  // Stores into a Uint32Array wrap mod 2^32, and every sum here is an exact integer double.
  s[3] = d + 1;
  s[0] = b ^ (b >>> 9);
  s[1] = c + (c << 3);
  s[2] = ((c << 21) | (c >>> 11)) + t;
  return t >>> 0;
}

/**
 * ln(x) for finite x > 0 from `+ - * /` only, so it gives the same bits in every engine
 * (`Math.log` is engine-defined). x is scaled by exact powers of two into [sqrt(1/2), sqrt(2)),
 * then ln m = 2 atanh((m - 1) / (m + 1)) by its odd series, 13 terms (|f| < 0.1716); agrees
 * with `Math.log` to a few ulps. Edge cases as `Math.log`: 0 gives -Infinity, Infinity gives
 * Infinity, negatives and NaN give NaN. Allocates: no.
 */
export function lnPortable(x: number): number {
  if (!(x > 0)) return x === 0 ? -Infinity : NaN;
  if (x === Infinity) return Infinity;
  let m = x;
  let k = 0;
  while (m >= 2) { m *= 0.5; k++; }
  while (m < 1) { m *= 2; k--; }
  if (m >= 2 * SQRT1_2) { m *= 0.5; k++; }
  const f = (m - 1) / (m + 1);
  const f2 = f * f;
  let s = 1 / 25;
  for (let n = 23; n >= 1; n -= 2) s = 1 / n + f2 * s;
  return k * LN2 + 2 * f * s;
}

/**
 * A seeded random stream. Owns its state; nothing else writes it. Not thread-safe: one
 * stream per character (see {@link rngForStream}).
 */
export interface Rng {
  /** A uniform number in [0, 1): `nextUint32() * 2^-32`, exact. Allocates: no. */
  next(): number;
  /** A uniform integer in [0, 2^32). Allocates: no. */
  nextUint32(): number;
  /**
   * A uniform number in [lo, hi) (lo + (hi - lo) * next(); rounding can give hi itself when
   * the span is huge relative to lo). One draw. Allocates: no.
   */
  range(lo: number, hi: number): number;
  /**
   * A uniform integer in [lo, hiExclusive), unbiased (rejection on uint32 draws, so usually
   * one draw). lo and hiExclusive are integers with 0 < hiExclusive - lo <= 2^32; anything
   * else throws. Allocates: no.
   */
  int(lo: number, hiExclusive: number): number;
  /** A uniformly chosen element of `arr`; throws when `arr` is empty. Allocates: no. */
  pick<T>(arr: ArrayLike<T>): T;
  /**
   * A standard normal deviate (mean 0, variance 1) by Marsaglia's polar method. The
   * second deviate of each pair is dropped so the state stays the four words; the logarithm
   * is computed portably (see the file header), so results match across engines.
   * Usually 2 draws, sometimes more. Allocates: no.
   */
  normal(): number;
  /** A copy of the state (`Uint32Array(4)`, layout in the file header). Allocates: yes. */
  state(): Uint32Array;
  /** Replaces the state with a copy of `s` (4 uint32 words; throws otherwise). Allocates: no. */
  setState(s: ArrayLike<number>): void;
}

class Sfc32Rng implements Rng {
  private readonly s: Uint32Array;

  constructor(k0: number, k1: number) {
    this.s = new Uint32Array(4);
    seedState(this.s, k0, k1);
  }

  nextUint32(): number {
    return sfc32(this.s);
  }

  next(): number {
    return sfc32(this.s) * TWO_POW_MINUS_32;
  }

  range(lo: number, hi: number): number {
    return lo + (hi - lo) * this.next();
  }

  int(lo: number, hiExclusive: number): number {
    const span = hiExclusive - lo;
    if (!Number.isInteger(lo) || !Number.isInteger(hiExclusive) || !(span > 0) || span > TWO_POW_32) {
      throw new Error(`[world] rng.int needs integers with 0 < hi - lo <= 2^32, got [${lo}, ${hiExclusive})`);
    }
    // Largest multiple of span not above 2^32; draws at or above it would bias the modulo.
    const limit = TWO_POW_32 - (TWO_POW_32 % span);
    let r = sfc32(this.s);
    while (r >= limit) r = sfc32(this.s);
    return lo + (r % span);
  }

  pick<T>(arr: ArrayLike<T>): T {
    if (arr.length === 0) throw new Error('[world] rng.pick of an empty array');
    return arr[this.int(0, arr.length)];
  }

  normal(): number {
    let u = 0, v = 0, q = 0;
    do {
      u = 2 * this.next() - 1;
      v = 2 * this.next() - 1;
      q = u * u + v * v;
    } while (q >= 1 || q === 0);
    return u * Math.sqrt((-2 * lnPortable(q)) / q);
  }

  state(): Uint32Array {
    return new Uint32Array(this.s);
  }

  setState(s: ArrayLike<number>): void {
    if (s.length !== 4) throw new Error(`[world] rng state must have 4 words, got ${s.length}`);
    for (let i = 0; i < 4; i++) {
      const w = s[i];
      if (!Number.isInteger(w) || w < 0 || w >= TWO_POW_32) {
        throw new Error(`[world] rng state word ${i} is not a uint32: ${w}`);
      }
      this.s[i] = w;
    }
  }
}

/** Splits an integer seed into its low and high uint32 words (two's complement for negatives). */
function seedWords(seed: number, what: string): [number, number] {
  if (!Number.isSafeInteger(seed)) throw new Error(`[world] ${what} must be a safe integer, got ${seed}`);
  return [seed >>> 0, Math.floor(seed / TWO_POW_32) >>> 0];
}

/**
 * A generator seeded from `seed`, a safe integer (negative allowed). The 64-bit key is
 * (seed mod 2^32, floor(seed / 2^32) mod 2^32), so every safe integer gives its own stream;
 * see `seedState` in the source for the exact mapping. Throws on a non-integer seed.
 */
export function createRng(seed: number): Rng {
  const [lo, hi] = seedWords(seed, 'seed');
  return new Sfc32Rng(lo, hi);
}

/**
 * The stream for `streamId` (a character id) in a scene seeded with `sceneSeed`: the key is
 * (mix32(lo ^ mix32(hi ^ 0x85ebca6b)), fnv1a32(streamId)) with lo, hi the seed's words as in
 * {@link createRng}. It depends only on the two arguments, never on creation order or on
 * which worker asks, and differs from `createRng(sceneSeed)`. Two ids collide only when
 * their FNV-1a hashes do (about 1 in 2^32 per pair).
 */
export function rngForStream(sceneSeed: number, streamId: string): Rng {
  const [lo, hi] = seedWords(sceneSeed, 'scene seed');
  return new Sfc32Rng(mix32(lo ^ mix32(hi ^ 0x85ebca6b)), fnv1a32(streamId));
}
