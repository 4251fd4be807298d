/**
 * The fixed-step loop (DESIGN.md section 8): real time, read from an injected clock, decides
 * how many fixed steps of simulated time to run; simulated time itself is derived from the
 * integer frame counter (`time = frame / rate`), never accumulated from floats, so frame N is
 * at the same time in every run, engine and worker.
 *
 * Protocol, once per rendered frame:
 *   const n = loop.tick(clock.now());   // how many steps are due
 *   for (let i = 0; i < n; i++) world.step(loop.stepSeconds);
 *   loop.advance(n);                    // the world has run them
 *   render(loop.alpha);                 // interpolate between the last two steps
 *
 * Due steps are counted from the real time elapsed since an anchor (the first tick after
 * creation, reset, resync, restore or a backward clock jump), not by summing per-tick deltas,
 * so rounding does not build up over a long session.
 */

/** Options of {@link createFixedStepLoop}. */
export interface FixedStepOptions {
  /** Steps per second of simulated time. Default 60 (poses and navigation). */
  rate: number;
  /**
   * The most steps one tick asks for; the excess is dropped (the simulation falls behind
   * real time instead of spiralling). Default 8.
   */
  maxStepsPerTick: number;
}

/** The defaults of {@link FixedStepOptions}. */
export const FIXED_STEP_DEFAULTS: Readonly<FixedStepOptions> = Object.freeze({ rate: 60, maxStepsPerTick: 8 });

/** The plain-data state of a loop, from {@link FixedStepLoop.snapshot}. */
export interface FixedStepSnapshot {
  /** The rate the snapshot was taken at; restore checks it. */
  rate: number;
  /** Steps run so far. */
  frame: number;
  /** Steps dropped so far by the spiral-of-death clamp. */
  droppedSteps: number;
}

/** A fixed-step accumulator. Owned by one world. */
export interface FixedStepLoop {
  /** Steps per second. */
  readonly rate: number;
  /** Seconds of simulated time per step: 1 / rate. */
  readonly stepSeconds: number;
  /** The most steps one tick returns. */
  readonly maxStepsPerTick: number;
  /** Steps run so far (an integer), as reported through {@link FixedStepLoop.advance}. */
  readonly frame: number;
  /** Simulated time in seconds: exactly `frame / rate`. */
  readonly time: number;
  /**
   * How far real time is past the last due step, as a fraction of a step in [0, 1): the
   * interpolation weight for rendering between the previous and the current step.
   */
  readonly alpha: number;
  /** Steps dropped by the `maxStepsPerTick` clamp since creation or reset. */
  readonly droppedSteps: number;
  /**
   * Given the real clock reading `realNowSeconds`, returns how many steps to run now (0 on
   * the first tick after an anchor, and when the clock went backward, which re-anchors).
   * Steps beyond `maxStepsPerTick` are dropped and added to `droppedSteps`. Does not move
   * `frame`. Allocates: no.
   */
  tick(realNowSeconds: number): number;
  /** Records that the world ran `n` more steps (an integer >= 0). Allocates: no. */
  advance(n: number): void;
  /** Forgets the real-time anchor (after a pause) without touching `frame`. */
  resync(): void;
  /** Back to frame 0, no dropped steps, no anchor. */
  reset(): void;
  /** The loop's state as plain data. The real-time anchor is not part of it. */
  snapshot(): FixedStepSnapshot;
  /** Puts back a snapshot's frame and dropped count, and forgets the anchor. */
  restore(s: FixedStepSnapshot): void;
}

/**
 * Tolerance in steps when turning elapsed real time into a step count, so a reading of
 * exactly k / rate seconds yields k steps despite decimal-to-binary rounding (0.7 * 60 can
 * land a hair under 42). 1e-6 of a step is 17 ns at 60 Hz.
 */
const STEP_EPSILON = 1e-6;

/** Seconds per step at `rate` steps per second. */
export function stepSeconds(rate: number): number {
  return 1 / rate;
}

class FixedStepLoopImpl implements FixedStepLoop {
  readonly rate: number;
  readonly stepSeconds: number;
  readonly maxStepsPerTick: number;
  frame = 0;
  alpha = 0;
  droppedSteps = 0;
  private anchored = false;
  private anchorReal = 0;
  private lastReal = 0;
  /** Steps since the anchor that tick has already handed out or dropped. */
  private consumed = 0;

  constructor(rate: number, maxStepsPerTick: number) {
    this.rate = rate;
    this.stepSeconds = stepSeconds(rate);
    this.maxStepsPerTick = maxStepsPerTick;
  }

  get time(): number {
    return this.frame / this.rate;
  }

  tick(realNowSeconds: number): number {
    if (!Number.isFinite(realNowSeconds)) {
      throw new Error(`[world] fixed-step tick needs a finite time, got ${realNowSeconds}`);
    }
    if (!this.anchored || realNowSeconds < this.lastReal) {
      this.anchored = true;
      this.anchorReal = realNowSeconds;
      this.lastReal = realNowSeconds;
      this.consumed = 0;
      this.alpha = 0;
      return 0;
    }
    this.lastReal = realNowSeconds;
    const exact = (realNowSeconds - this.anchorReal) * this.rate;
    const due = Math.floor(exact + STEP_EPSILON);
    const frac = exact - due;
    this.alpha = frac > 0 ? frac : 0; // due >= exact + eps - 1, so frac < 1
    let n = due - this.consumed;
    this.consumed = due;
    if (n > this.maxStepsPerTick) {
      this.droppedSteps += n - this.maxStepsPerTick;
      n = this.maxStepsPerTick;
    }
    return n;
  }

  advance(n: number): void {
    if (!Number.isInteger(n) || n < 0) throw new Error(`[world] fixed-step advance needs an integer >= 0, got ${n}`);
    this.frame += n;
  }

  resync(): void {
    this.anchored = false;
    this.consumed = 0;
    this.alpha = 0;
  }

  reset(): void {
    this.frame = 0;
    this.droppedSteps = 0;
    this.resync();
  }

  snapshot(): FixedStepSnapshot {
    return { rate: this.rate, frame: this.frame, droppedSteps: this.droppedSteps };
  }

  restore(s: FixedStepSnapshot): void {
    if (s.rate !== this.rate) throw new Error(`[world] fixed-step snapshot is at ${s.rate} Hz, the loop at ${this.rate} Hz`);
    if (!Number.isInteger(s.frame) || s.frame < 0 || !Number.isInteger(s.droppedSteps) || s.droppedSteps < 0) {
      throw new Error('[world] fixed-step snapshot needs integer frame and droppedSteps >= 0');
    }
    this.frame = s.frame;
    this.droppedSteps = s.droppedSteps;
    this.resync();
  }
}

/**
 * A fixed-step loop; missing or undefined options take {@link FIXED_STEP_DEFAULTS}
 * (`options` is not mutated).
 * Throws when rate is not finite and > 0 or maxStepsPerTick is not an integer >= 1.
 */
export function createFixedStepLoop(options: Partial<FixedStepOptions> = {}): FixedStepLoop {
  const rate = options.rate ?? FIXED_STEP_DEFAULTS.rate;
  const maxStepsPerTick = options.maxStepsPerTick ?? FIXED_STEP_DEFAULTS.maxStepsPerTick;
  if (!Number.isFinite(rate) || !(rate > 0)) throw new Error(`[world] fixed-step rate must be finite and > 0, got ${rate}`);
  if (!Number.isInteger(maxStepsPerTick) || maxStepsPerTick < 1) {
    throw new Error(`[world] maxStepsPerTick must be an integer >= 1, got ${maxStepsPerTick}`);
  }
  return new FixedStepLoopImpl(rate, maxStepsPerTick);
}
