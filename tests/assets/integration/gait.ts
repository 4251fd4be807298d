/**
 * Gait measurements on a clip trace (src/assets/merge/clip-trace.ts) for the fixture tests:
 * the ground's velocity under an in-place clip, contact frames, and the stride.
 *
 * Method. The **support foot** of a frame is the one whose ankle is lower (above its rest). The **ground
 * velocity** is minus the mean horizontal velocity of the support foot: about zero for a
 * clip that travels (a planted foot stands still in model space), and the walking speed
 * backward for a clip in place (a treadmill: the planted foot moves back at the character's
 * speed). A foot's **speed** is its ankle's speed over that ground, |v + v_ground|, by
 * central differences at the trace's rate (wrapping for a loop). **Contact frames** of a
 * foot are those where that speed is below 0.1 m/s. The **stride** is the support foot's
 * backward travel relative to the hips over one support phase (a run of frames where it is
 * the support foot), which is the body's travel over the ground while that foot is planted:
 * for an in-place clip the planted foot's backward travel, for a travelling one the hips'
 * forward travel. Averaged over the full support phases of both feet.
 */
import type { ClipTrace } from '../../../src/assets/merge/clip-trace.ts';

/** Speeds below this (m/s) are contact, as the issue defines it. */
export const CONTACT_SPEED = 0.1;

/**
 * The support foot per frame (0 left, 1 right): the one whose ankle is less far above its
 * rest height (ankles, not soles, so that a rig without toe joints and one with them choose
 * alike).
 */
export function supportFoot(trace: ClipTrace): Uint8Array {
  const out = new Uint8Array(trace.nFrames), a = trace.ankle, rest = trace.rest.ankleY;
  for (let k = 0; k < trace.nFrames; k++) out[k] = a[1][3 * k + 1] - rest[1] < a[0][3 * k + 1] - rest[0] ? 1 : 0;
  return out;
}

/** Velocity (3 floats) of foot f's ankle at frame k, by central differences. */
export function ankleVelocity(trace: ClipTrace, f: number, k: number, loop: boolean): [number, number, number] {
  const n = trace.nFrames, a = trace.ankle[f];
  // a loop's last frame repeats its first: step over it when wrapping
  const prev = k > 0 ? k - 1 : loop ? n - 2 : 0;
  const next = k < n - 1 ? k + 1 : loop ? 1 : n - 1;
  const steps = (loop ? 2 : next - prev) || 1;
  const dt = steps / trace.fps;
  return [(a[3 * next] - a[3 * prev]) / dt, (a[3 * next + 1] - a[3 * prev + 1]) / dt, (a[3 * next + 2] - a[3 * prev + 2]) / dt];
}

/** The ground's horizontal velocity under the clip (m/s, x and z). */
export function groundVelocity(trace: ClipTrace, loop: boolean): [number, number] {
  const support = supportFoot(trace);
  let x = 0, z = 0;
  for (let k = 0; k < trace.nFrames; k++) {
    const v = ankleVelocity(trace, support[k], k, loop);
    x += v[0]; z += v[2];
  }
  return [-x / trace.nFrames, -z / trace.nFrames];
}

/** A clip whose planted foot moves back faster than this on average (m/s) is in place. */
export const IN_PLACE_SPEED = 0.2;

/** True when the clip walks in place (its ground, by {@link groundVelocity}, moves). */
export function isInPlace(trace: ClipTrace, loop: boolean): boolean {
  const g = groundVelocity(trace, loop);
  return Math.hypot(g[0], g[1]) > IN_PLACE_SPEED;
}

/**
 * Per frame: the speed over the ground of each foot's ankle. For a travelling clip the ground
 * is still. For an in-place clip the ground is taken to move with the support foot, frame by
 * frame (an in-place clip is played with the root advancing as the planted foot moves back,
 * and hand-made walks move it back unevenly): the support foot's speed is then its vertical
 * speed, the other foot's its speed relative to the support foot.
 */
export function footSpeeds(trace: ClipTrace, loop: boolean): [Float64Array, Float64Array] {
  const inPlace = isInPlace(trace, loop);
  const support = supportFoot(trace);
  const out: [Float64Array, Float64Array] = [new Float64Array(trace.nFrames), new Float64Array(trace.nFrames)];
  for (let k = 0; k < trace.nFrames; k++) {
    const s = inPlace ? ankleVelocity(trace, support[k], k, loop) : [0, 0, 0];
    for (let f = 0; f < 2; f++) {
      const v = ankleVelocity(trace, f, k, loop);
      out[f][k] = Math.hypot(v[0] - s[0], v[1], v[2] - s[2]);
    }
  }
  return out;
}

/** What the contact bound looks at: the lowest sole in the frames where some foot is in contact. */
export interface ContactReport {
  /** Frames where at least one foot's speed over the ground is below 0.1 m/s. */
  readonly frames: number[];
  /** The lowest sole height in each of those frames. */
  readonly lowestSole: number[];
  /** The largest |lowest sole| over those frames, metres. */
  readonly worst: number;
}

/** The contact frames and the lowest sole in each. */
export function contactReport(trace: ClipTrace, loop: boolean): ContactReport {
  const speeds = footSpeeds(trace, loop);
  const frames: number[] = [], lowestSole: number[] = [];
  for (let k = 0; k < trace.nFrames; k++) {
    if (speeds[0][k] >= CONTACT_SPEED && speeds[1][k] >= CONTACT_SPEED) continue;
    frames.push(k);
    lowestSole.push(trace.lowestSole[k]);
  }
  return { frames, lowestSole, worst: lowestSole.reduce((m, v) => Math.max(m, Math.abs(v)), 0) };
}

/**
 * The ground's travel over the clip (m): the sum, frame to frame, of the support foot's
 * backward horizontal displacement relative to the hips, along the mean direction of that
 * travel. For a clip of one gait cycle (a looping walk) this is the stride length (two
 * steps); for an in-place clip it is what the root must travel for the planted feet not to
 * slide.
 */
export function groundTravel(trace: ClipTrace): number {
  const support = supportFoot(trace);
  const h = trace.hips;
  let dx = 0, dz = 0;
  const steps: number[] = [];
  for (let k = 0; k + 1 < trace.nFrames; k++) {
    const p = trace.ankle[support[k]];
    const x = -(p[3 * k + 3] - h[3 * k + 3] - p[3 * k] + h[3 * k]);
    const z = -(p[3 * k + 5] - h[3 * k + 5] - p[3 * k + 2] + h[3 * k + 2]);
    steps.push(x, z);
    dx += x; dz += z;
  }
  const len = Math.hypot(dx, dz);
  if (!(len > 0)) return 0;
  let travel = 0;
  for (let i = 0; i < steps.length; i += 2) travel += (steps[i] * dx + steps[i + 1] * dz) / len;
  return travel;
}
