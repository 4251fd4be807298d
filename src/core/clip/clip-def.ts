/**
 * Uniformly sampled clips (DESIGN.md section 1, core/clip).
 *
 * Layout: `nFrames` samples at `fps`, sample k at time k / fps; the clip lasts
 * (nFrames - 1) / fps seconds. For channel c (joint `joints[c]`), frame k:
 *   t[(k * nJoints + c) * 3 + 0..2]   local translation (metres), when `t` is present
 *   r[(k * nJoints + c) * 4 + 0..3]   local rotation x y z w
 * A clip without `t` leaves translations at the pose's current values (usually rest).
 */

/** A named moment in a clip (footstep, grab, release, or an author's own). */
export interface ClipEvent {
  readonly name: string;
  /** Seconds from the clip's start. */
  readonly time: number;
}

/** A clip definition; joints are canonical bone names or skeleton joint names. */
export interface ClipDef {
  readonly name: string;
  readonly fps: number;
  readonly nFrames: number;
  readonly joints: readonly string[];
  readonly r: Float32Array;
  readonly t?: Float32Array;
  readonly loop: boolean;
  readonly events?: readonly ClipEvent[];
  /** Locomotion metadata: ground speed in m/s, when the clip travels. */
  readonly speed?: number;
}

/** Clips by name, as the world hands them to choreographers. */
export interface ClipLibrary {
  get(name: string): ClipDef | undefined;
  names(): string[];
}

/** A library over a list of clips; later duplicates replace earlier ones. */
export function createClipLibrary(clips: readonly ClipDef[]): ClipLibrary {
  const map = new Map<string, ClipDef>();
  for (const c of clips) map.set(c.name, c);
  return { get: (name) => map.get(name), names: () => [...map.keys()] };
}

/** The clip's length in seconds. */
export function clipDuration(clip: ClipDef): number {
  return clip.nFrames > 1 ? (clip.nFrames - 1) / clip.fps : 0;
}
