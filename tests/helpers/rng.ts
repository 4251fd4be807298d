/**
 * Seeded randomness for tests. Every random test draws from one of these with a fixed seed,
 * so a failure reproduces exactly; `Math.random` never appears in tests.
 */

/** A source of uniform numbers in [0, 1). */
export type Rng = () => number;

/** mulberry32: a small, fast 32-bit generator, plenty for test fixtures. */
export function mulberry32(seed: number): Rng {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Uniform in [lo, hi). */
export function uniform(rng: Rng, lo: number, hi: number): number {
  return lo + (hi - lo) * rng();
}

/** Uniform in (0, 1]: never zero, for weights that must be positive. */
export function uniformPositive(rng: Rng): number {
  return 1 - rng();
}
