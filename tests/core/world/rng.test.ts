import { describe, expect, it } from 'vitest';
import { createRng, fnv1a32, fnv1a32Utf8, FNV1A32_OFFSET, lnPortable, mix32, rngForStream, type Rng } from '../../../src/core/world/rng.ts';

/** The first `n` uint32 outputs of `rng`. */
function draws(rng: Rng, n: number): number[] {
  const out: number[] = [];
  for (let i = 0; i < n; i++) out.push(rng.nextUint32());
  return out;
}

/** sfc32 as commonly published (closure form), written apart from the code under test. */
function referenceSfc32(a: number, b: number, c: number, d: number): () => number {
  return () => {
    a |= 0; b |= 0; c |= 0; d |= 0;
    const t = (((a + b) | 0) + d) | 0;
    d = (d + 1) | 0;
    a = b ^ (b >>> 9);
    b = (c + (c << 3)) | 0;
    c = (c << 21) | (c >>> 11);
    c = (c + t) | 0;
    return t >>> 0;
  };
}

/** FNV-1a over TextEncoder's UTF-8 bytes: the reference for fnv1a32. */
function referenceFnv(s: string): number {
  let h = 0x811c9dc5;
  for (const byte of new TextEncoder().encode(s)) h = Math.imul(h ^ byte, 0x01000193) >>> 0;
  return h >>> 0;
}

describe('fnv1a32', () => {
  it('matches the published FNV-1a 32-bit test vectors', () => {
    expect(fnv1a32('')).toBe(0x811c9dc5);
    expect(fnv1a32('a')).toBe(0xe40c292c);
    expect(fnv1a32('foobar')).toBe(0xbf9cf968);
  });

  it('hashes the UTF-8 bytes of non-ASCII text, surrogate pairs and lone surrogates as TextEncoder does', () => {
    for (const s of ['é', '漢字', 'smile 😀!', 'lone \ud800 high', 'lone \udc00 low', 'end \ud83d', 'ÿ\u07ff\u0800\uffff']) {
      expect(fnv1a32(s)).toBe(referenceFnv(s));
    }
  });

  it('continues a hash across strings as one concatenated byte stream', () => {
    expect(fnv1a32Utf8(fnv1a32Utf8(FNV1A32_OFFSET, 'foo'), 'bar')).toBe(fnv1a32('foobar'));
  });
});

describe('mix32', () => {
  it('maps distinct inputs to distinct outputs on a sample (it is a bijection)', () => {
    const seen = new Set<number>();
    for (let i = 0; i < 10000; i++) seen.add(mix32(i));
    expect(seen.size).toBe(10000);
    expect(mix32(1)).not.toBe(1);
  });
});

describe('createRng', () => {
  it('gives the recorded first values for seed 42 (a reproducibility check across engines)', () => {
    expect(draws(createRng(42), 5)).toEqual([0x7b99940a, 0x187b0201, 0x0f2772a4, 0xa4692554, 0x170a947f]);
    expect(draws(createRng(0), 2)).toEqual([0xacd3417b, 0x2de2e58f]);
  });

  it('gives the same sequence for the same seed and different ones for different seeds', () => {
    expect(draws(createRng(123), 1000)).toEqual(draws(createRng(123), 1000));
    expect(draws(createRng(123), 10)).not.toEqual(draws(createRng(124), 10));
  });

  it('keeps seeds that differ only above bit 32, and negative seeds, apart', () => {
    expect(draws(createRng(1), 4)).not.toEqual(draws(createRng(1 + 2 ** 32), 4));
    expect(draws(createRng(-1), 4)).not.toEqual(draws(createRng(2 ** 32 - 1), 4));
  });

  it('throws on a seed that is not a safe integer', () => {
    expect(() => createRng(1.5)).toThrow(/\[world\]/);
    expect(() => createRng(Number.NaN)).toThrow(/\[world\]/);
    expect(() => createRng(2 ** 60)).toThrow(/\[world\]/);
  });

  it('is sfc32: the same state gives the same outputs as a reference implementation', () => {
    const rng = createRng(9);
    const [a, b, c, d] = rng.state();
    const ref = referenceSfc32(a, b, c, d);
    for (let i = 0; i < 1000; i++) expect(rng.nextUint32()).toBe(ref());
  });

  it('returns next() as exactly nextUint32() * 2^-32, inside [0, 1)', () => {
    const a = createRng(5), b = createRng(5);
    for (let i = 0; i < 1000; i++) {
      const x = a.next();
      expect(x).toBe(b.nextUint32() / 4294967296);
      expect(x).toBeGreaterThanOrEqual(0);
      expect(x).toBeLessThan(1);
    }
  });
});

describe('rngForStream', () => {
  it('gives the recorded first values for scene seed 42 and id "alice"', () => {
    expect(draws(rngForStream(42, 'alice'), 2)).toEqual([0x68902c9f, 0xe776ca60]);
  });

  it('gives each id the same sequence whatever the order streams are created and drawn in', () => {
    const ids = ['alice', 'bob', 'carol'];
    const forward = ids.map((id) => rngForStream(7, id));
    const backward = ids.slice().reverse().map((id) => rngForStream(7, id)).reverse();
    // Interleave draws differently in the two sets.
    const f = forward.map((r) => draws(r, 50));
    const b: number[][] = [[], [], []];
    for (let i = 0; i < 50; i++) for (let k = 2; k >= 0; k--) b[k].push(backward[k].nextUint32());
    expect(b).toEqual(f);
  });

  it('gives different ids, and different scene seeds, different sequences', () => {
    const a = draws(rngForStream(7, 'alice'), 8);
    expect(draws(rngForStream(7, 'bob'), 8)).not.toEqual(a);
    expect(draws(rngForStream(7, 'alicf'), 8)).not.toEqual(a);
    expect(draws(rngForStream(8, 'alice'), 8)).not.toEqual(a);
    expect(draws(createRng(7), 8)).not.toEqual(a);
  });

  it('gives a thousand character ids pairwise different first outputs', () => {
    const firsts = new Set<number>();
    for (let i = 0; i < 1000; i++) firsts.add(rngForStream(1, `npc-${i}`).nextUint32());
    expect(firsts.size).toBe(1000);
  });
});

describe('state and setState', () => {
  it('round-trip: restoring a saved state replays the same values', () => {
    const rng = createRng(77);
    draws(rng, 10);
    const saved = rng.state();
    const after = draws(rng, 100);
    rng.setState(saved);
    expect(draws(rng, 100)).toEqual(after);
    const other = createRng(1);
    other.setState(saved);
    expect(draws(other, 100)).toEqual(after);
  });

  it('hands out a copy, so changing it does not change the generator', () => {
    const a = createRng(3), b = createRng(3);
    const s = a.state();
    s[0] ^= 1;
    expect(a.nextUint32()).toBe(b.nextUint32());
    expect(Array.from(a.state())).toEqual(Array.from(b.state()));
  });

  it('accepts plain arrays and rejects a wrong length or words that are not uint32', () => {
    const rng = createRng(3);
    rng.setState([1, 2, 3, 4]);
    expect(Array.from(rng.state())).toEqual([1, 2, 3, 4]);
    expect(() => rng.setState([1, 2, 3])).toThrow(/\[world\]/);
    expect(() => rng.setState([1, 2, 3, -1])).toThrow(/\[world\]/);
    expect(() => rng.setState([1, 2, 3, 2 ** 32])).toThrow(/\[world\]/);
    expect(() => rng.setState([1, 2, 0.5, 4])).toThrow(/\[world\]/);
  });

  it('still produces a varied stream from the all-zero state', () => {
    const rng = createRng(0);
    rng.setState([0, 0, 0, 0]);
    expect(new Set(draws(rng, 100)).size).toBe(100);
  });
});

describe('distributions', () => {
  it('has a mean of next() within 0.01 of 0.5 over 100k draws', () => {
    const rng = createRng(2024);
    let sum = 0;
    for (let i = 0; i < 100_000; i++) sum += rng.next();
    expect(Math.abs(sum / 100_000 - 0.5)).toBeLessThan(0.01);
  });

  it('covers int(lo, hi) uniformly, including a negative lo, and never leaves the range', () => {
    const rng = createRng(11);
    const counts = new Array<number>(10).fill(0);
    for (let i = 0; i < 100_000; i++) counts[rng.int(-3, 7) + 3]++;
    // Any value outside [-3, 7) or fractional would land outside the ten buckets.
    expect(counts.length).toBe(10);
    expect(counts.reduce((a, b) => a + b, 0)).toBe(100_000);
    // Expected 10000 each; one standard deviation is about 95.
    for (const c of counts) expect(Math.abs(c - 10_000)).toBeLessThan(500);
  });

  it('draws int over the widest range 2^32 and a span of one', () => {
    const rng = createRng(12);
    for (let i = 0; i < 100; i++) {
      const k = rng.int(0, 2 ** 32);
      expect(k >= 0 && k < 2 ** 32 && Number.isInteger(k)).toBe(true);
      expect(rng.int(5, 6)).toBe(5);
    }
  });

  it('rejects int ranges that are empty, fractional or wider than 2^32', () => {
    const rng = createRng(12);
    expect(() => rng.int(3, 3)).toThrow(/\[world\]/);
    expect(() => rng.int(4, 3)).toThrow(/\[world\]/);
    expect(() => rng.int(0, 2.5)).toThrow(/\[world\]/);
    expect(() => rng.int(0, 2 ** 32 + 1)).toThrow(/\[world\]/);
  });

  it('keeps range(lo, hi) inside [lo, hi) with the midpoint as mean', () => {
    const rng = createRng(13);
    let sum = 0;
    let outside = 0;
    for (let i = 0; i < 100_000; i++) {
      const x = rng.range(-2, 6);
      if (!(x >= -2 && x < 6)) outside++;
      sum += x;
    }
    expect(outside).toBe(0);
    expect(Math.abs(sum / 100_000 - 2)).toBeLessThan(0.05);
  });

  it('picks every element of an array about equally often and throws on an empty one', () => {
    const rng = createRng(14);
    const items = ['a', 'b', 'c', 'd'] as const;
    const counts: Record<string, number> = { a: 0, b: 0, c: 0, d: 0 };
    for (let i = 0; i < 40_000; i++) counts[rng.pick(items)]++;
    for (const k of items) expect(Math.abs(counts[k] - 10_000)).toBeLessThan(400);
    expect(() => rng.pick([])).toThrow(/\[world\]/);
  });

  it('gives normal() a mean near 0 and a variance near 1', () => {
    const rng = createRng(7);
    const n = 200_000;
    let sum = 0, sq = 0, beyond2 = 0;
    for (let i = 0; i < n; i++) {
      const x = rng.normal();
      sum += x; sq += x * x;
      if (Math.abs(x) > 2) beyond2++;
    }
    expect(Math.abs(sum / n)).toBeLessThan(0.01);
    expect(Math.abs(sq / n - 1)).toBeLessThan(0.02);
    // P(|x| > 2) = 0.0455 for a standard normal.
    expect(Math.abs(beyond2 / n - 0.0455)).toBeLessThan(0.003);
  });

  it('reproduces the recorded first normal() values for seed 7', () => {
    const rng = createRng(7);
    const got = [rng.normal(), rng.normal(), rng.normal()];
    expect(got).toEqual(GOLDEN_NORMALS_SEED_7);
  });
});

/** Recorded once from this implementation; a change means normal() is no longer reproducible. */
const GOLDEN_NORMALS_SEED_7 = [0.42551555411342973, 0.6153716639855437, -0.8706799225674312];

describe('lnPortable', () => {
  it('agrees with Math.log to within 4 ulps over a wide range', () => {
    const rng = createRng(15);
    for (let i = 0; i < 20_000; i++) {
      const x = rng.next() * 2 ** rng.int(-60, 60) + 2 ** -70;
      const want = Math.log(x);
      const got = lnPortable(x);
      const ulp = Math.max(Math.abs(want), 1e-300) * 2 ** -52;
      expect(Math.abs(got - want)).toBeLessThanOrEqual(4 * ulp + 1e-300);
    }
    expect(lnPortable(1)).toBe(0);
  });

  it('handles the edge cases like Math.log without looping forever', () => {
    expect(lnPortable(0)).toBe(-Infinity);
    expect(lnPortable(Infinity)).toBe(Infinity);
    expect(lnPortable(-1)).toBeNaN();
    expect(lnPortable(Number.NaN)).toBeNaN();
    expect(Math.abs(lnPortable(Number.MIN_VALUE) - Math.log(Number.MIN_VALUE))).toBeLessThan(1e-12);
  });
});
