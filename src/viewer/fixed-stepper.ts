/**
 * A fixed-step accumulator: turns real elapsed time into a whole number of simulation steps,
 * so the world always advances in equal frames whatever the display's refresh rate.
 */

/** Options for {@link createFixedStepper}. */
export interface FixedStepperOptions {
  /** Simulated seconds per step. Default 1/60. */
  dt?: number;
  /** Most steps one call may return; the rest of a long stall is dropped. Default 4. */
  maxSteps?: number;
}

/** A fixed-step accumulator; created by {@link createFixedStepper}. */
export interface FixedStepper {
  /**
   * Given the current real time in seconds, returns how many steps to run now. The first
   * call only starts the clock and returns 0. Allocates: no.
   */
  advance(nowSeconds: number): number;
  /** Forgets the last reading (after a pause), so the next call returns 0. */
  reset(): void;
}

/** Creates a fixed-step accumulator (defaults: 60 Hz, at most 4 steps a call). */
export function createFixedStepper(options: FixedStepperOptions = {}): FixedStepper {
  const dt = options.dt ?? 1 / 60;
  const maxSteps = options.maxSteps ?? 4;
  if (!(dt > 0)) throw new Error(`[viewer] fixed step dt must be > 0, got ${dt}`);
  let last = NaN;
  let pending = 0;
  return {
    advance(nowSeconds: number): number {
      if (Number.isNaN(last)) {
        last = nowSeconds;
        return 0;
      }
      pending += Math.max(0, nowSeconds - last);
      last = nowSeconds;
      // A hair of tolerance, so 60 Hz displays do not alternate 0 and 2 steps from rounding.
      let n = Math.floor(pending / dt + 1e-6);
      pending -= n * dt;
      if (pending < 0) pending = 0;
      if (n > maxSteps) {
        n = maxSteps;
        pending = 0;
      }
      return n;
    },
    reset(): void {
      last = NaN;
      pending = 0;
    },
  };
}
