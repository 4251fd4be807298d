/**
 * Uniformly sampled clips (DESIGN.md section 1, core/clip).
 *
 * Layout: `nFrames` samples at `fps`, sample k at time k / fps; the clip lasts
 * (nFrames - 1) / fps seconds. For channel c (joint `joints[c]`), frame k:
 *   t[(k * nJoints + c) * 3 + 0..2]   local translation (metres), when `t` is present
 *   r[(k * nJoints + c) * 4 + 0..3]   local rotation x y z w
 * A clip without `t` leaves translations at the pose's current values (usually rest).
 */
import type { SkeletonDef } from '../skeleton/index.ts';
import { bindClip, type BoundClip } from './sample.ts';

/** A named moment in a clip (footstep, grab, release, or an author's own). */
export interface ClipEvent {
  readonly name: string;
  /** Seconds from the clip's start. */
  readonly time: number;
}

/** A phase during which one foot is planted, in seconds from the clip's start. */
export interface FootContact {
  readonly foot: 'left' | 'right';
  readonly start: number;
  /** May be less than `start` for a looping clip whose contact wraps around the end. */
  readonly end: number;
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
  /**
   * Locomotion metadata: the root's velocity in the character's frame while the clip plays
   * (m/s; +Z forward, +X the character's left, as the skeleton faces +Z), for an in-place clip.
   */
  readonly velocity?: readonly [number, number, number];
  /** Locomotion metadata: ground speed in m/s, when the clip travels. */
  readonly speed?: number;
  /** Locomotion metadata: turning rate about +Y in rad/s (turn in place). */
  readonly turnRate?: number;
  /** Locomotion metadata: when each foot is planted. */
  readonly footContacts?: readonly FootContact[];
}

/** Clips by name, as the world hands them to choreographers. */
export interface ClipLibrary {
  get(name: string): ClipDef | undefined;
  names(): string[];
  /**
   * The clip bound to `skeleton`, bound once and shared by every character of that skeleton
   * (so a thousand characters hold one binding, not a thousand). Undefined for an unknown
   * name. Bind-time: the first call per (clip, skeleton) allocates.
   */
  bound(name: string, skeleton: SkeletonDef): BoundClip | undefined;
}

/** A library over a list of clips; later duplicates replace earlier ones. */
export function createClipLibrary(clips: readonly ClipDef[]): ClipLibrary {
  const map = new Map<string, ClipDef>();
  for (const c of clips) map.set(c.name, c);
  const bindings = new WeakMap<SkeletonDef, Map<string, BoundClip>>();
  return {
    get: (name) => map.get(name),
    names: () => [...map.keys()],
    bound(name, skeleton) {
      let perSkeleton = bindings.get(skeleton);
      if (!perSkeleton) {
        perSkeleton = new Map();
        bindings.set(skeleton, perSkeleton);
      }
      let b = perSkeleton.get(name);
      if (!b) {
        const def = map.get(name);
        if (!def) return undefined;
        b = bindClip(def, skeleton);
        perSkeleton.set(name, b);
      }
      return b;
    },
  };
}

/** The clip's length in seconds. */
export function clipDuration(clip: ClipDef): number {
  return clip.nFrames > 1 ? (clip.nFrames - 1) / clip.fps : 0;
}
