/** Small statistics for tests that assert on distributions. */

/** The q-quantile (0..1) of the values by the nearest-rank method: no interpolation. */
export function quantile(values: readonly number[], q: number): number {
  if (values.length === 0) throw new Error('[tests] quantile of no values');
  const sorted = values.slice().sort((a, b) => a - b);
  const rank = Math.min(sorted.length, Math.max(1, Math.ceil(q * sorted.length)));
  return sorted[rank - 1];
}
