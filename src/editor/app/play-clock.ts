/**
 * How many fixed simulation frames a play loop tick owes: real seconds since the last tick,
 * times the playback speed, accumulated, in whole frames of 1 / rate seconds. At most
 * `maxFrames` per tick, so a slow frame (or a tab that was hidden) never starts a spiral of
 * catching up; what is left over is dropped, not owed.
 */

/** The playback speeds the transport offers (1 is real time). */
export const PLAY_SPEEDS: readonly number[] = [0.25, 0.5, 1, 2, 4];

/** The most frames one tick steps. */
export const MAX_FRAMES_PER_TICK = 8;

/** A tick's frames and what carries over to the next. */
export interface FramesDue {
  readonly frames: number;
  /** Simulated seconds owed but not yet stepped (under one frame). */
  readonly carry: number;
}

/**
 * Frames due after `dtSeconds` of real time at `speed`, with `carry` simulated seconds left
 * from the last tick, at `rate` frames per simulated second.
 */
export function framesDue(carry: number, dtSeconds: number, speed: number, rate: number, maxFrames = MAX_FRAMES_PER_TICK): FramesDue {
  const owed = carry + Math.max(0, dtSeconds) * speed;
  const whole = Math.floor(owed * rate + 1e-9);
  if (whole > maxFrames) return { frames: maxFrames, carry: 0 };
  return { frames: whole, carry: Math.max(0, owed - whole / rate) };
}

/** The nearest offered speed to `speed`. */
export function clampSpeed(speed: number): number {
  let best = PLAY_SPEEDS[0];
  for (const s of PLAY_SPEEDS) if (Math.abs(s - speed) < Math.abs(best - speed)) best = s;
  return best;
}
