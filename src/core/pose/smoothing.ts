/**
 * Parameter smoothing (DESIGN.md section 3): each parameter's current value moves toward its
 * target at a rate in units per second, and stays inside [epsilon, 1 - epsilon] when clamped.
 */

/** The default epsilon that keeps every blend weight inside (0, 1). */
export const DEFAULT_EPSILON = 0.001;
/** The default smoothing rate in units per second (as ADAPT's sliders). */
export const DEFAULT_PARAM_RATE = 2;

/**
 * Moves `current[i]` toward `target[i]` by at most `rate[i] * dt` for i < n, then clamps to
 * [lo[i], hi[i]]. The step length comes in an object (`step.dt`, seconds) so that no double
 * is boxed across the call. Writes `current`. Allocates: no.
 */
export function smoothParams(
  current: Float64Array, target: Float64Array, rate: Float64Array,
  lo: Float64Array, hi: Float64Array, n: number, step: { readonly dt: number },
): void {
  const dt = step.dt;
  for (let i = 0; i < n; i++) {
    const step = rate[i] * dt;
    let c = current[i];
    const d = target[i] - c;
    if (d > step) c += step;
    else if (d < -step) c -= step;
    else c = target[i];
    if (c < lo[i]) c = lo[i];
    else if (c > hi[i]) c = hi[i];
    current[i] = c === c ? c : lo[i];
  }
}

/** Clamps x to [epsilon, 1 - epsilon]; NaN becomes epsilon. */
export function clampWeight(x: number, epsilon = DEFAULT_EPSILON): number {
  if (!(x > epsilon)) return epsilon;
  return x < 1 - epsilon ? x : 1 - epsilon;
}
