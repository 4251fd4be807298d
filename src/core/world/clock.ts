/**
 * Clocks, injected (STYLE.md convention 5): core code never reads an ambient clock. The
 * world's simulated time comes from its fixed-step frame counter; a Clock only says how much
 * real time has passed, to decide how many steps to run.
 */

/** A source of real time in seconds. Only differences between readings mean anything. */
export interface Clock {
  /** The current reading in seconds. Allocates: no. */
  now(): number;
}

/** A clock that moves only when told to: for tests, replays and offline rendering. */
export interface ManualClock extends Clock {
  /** Moves the clock forward by `dt` seconds (finite, >= 0; throws otherwise). */
  advance(dt: number): void;
  /** Sets the reading to `t` seconds (finite; may go backward). */
  set(t: number): void;
}

/** The part of the Web Performance API a performance clock needs (milliseconds). */
export interface PerformanceLike {
  /** Milliseconds since some origin, monotonic. */
  now(): number;
}

/** A manual clock reading `start` seconds (default 0). */
export function createManualClock(start = 0): ManualClock {
  if (!Number.isFinite(start)) throw new Error(`[world] clock start must be finite, got ${start}`);
  let t = start;
  return {
    now: () => t,
    advance(dt: number): void {
      if (!(dt >= 0) || !Number.isFinite(dt)) {
        throw new Error(`[world] clock.advance needs a finite dt >= 0, got ${dt}`);
      }
      t += dt;
    },
    set(next: number): void {
      if (!Number.isFinite(next)) throw new Error(`[world] clock.set needs a finite time, got ${next}`);
      t = next;
    },
  };
}

/**
 * A clock over `perf.now()` (milliseconds), read in seconds. Pass `performance` from the
 * page, worker or Node; core never touches the global itself. The clock keeps a reference
 * to `perf` and does not own it.
 */
export function createPerformanceClock(perf: PerformanceLike): Clock {
  return { now: () => perf.now() / 1000 };
}
