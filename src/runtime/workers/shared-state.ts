/**
 * The per-character state the simulation and the pose workers share (one SharedArrayBuffer,
 * or an ordinary ArrayBuffer in the fallback modes). The simulation writes each root before
 * a frame; the character's pose worker writes the rest during it (root after root motion,
 * the root claim, parameter values and targets, the final local pose, its model-space
 * transforms, morph weights). Neither side touches it while the other may: the simulation
 * waits for the pose stage to finish before it reads.
 */

/** How big one character's state is. */
export interface CharacterShape {
  readonly joints: number;
  readonly params: number;
  readonly morphs: number;
}

/** Typed-array views of one character's state. */
export interface CharacterState {
  /** position 3, velocity 3, heading, angular velocity. */
  readonly root: Float64Array;
  /** The root claim: position 3, heading. */
  readonly claim: Float64Array;
  /** [0]: 1 while a choreographer's root-motion request holds the root. */
  readonly flags: Int32Array;
  /** Current values, then targets. */
  readonly params: Float64Array;
  readonly t: Float32Array;
  readonly r: Float32Array;
  readonly worldT: Float32Array;
  readonly worldR: Float32Array;
  readonly morphs: Float32Array;
}

const ROOT = 8, CLAIM = 4, FLAGS = 2;

/** Bytes one character takes (8-byte aligned). */
export function characterStateBytes(s: CharacterShape): number {
  const f64 = ROOT + CLAIM + 2 * s.params;
  const f32 = 14 * s.joints + s.morphs;
  const bytes = 8 * f64 + 4 * FLAGS + 4 * f32;
  return Math.ceil(bytes / 8) * 8;
}

/** Byte offsets of each character's state, and the total. */
export function layoutStates(shapes: readonly CharacterShape[]): { readonly offsets: number[]; readonly bytes: number } {
  const offsets: number[] = [];
  let at = 0;
  for (const s of shapes) { offsets.push(at); at += characterStateBytes(s); }
  return { offsets, bytes: Math.max(at, 8) };
}

/** Views of one character's state at `offset` of `buffer`. */
export function characterState(buffer: ArrayBufferLike, offset: number, s: CharacterShape): CharacterState {
  let at = offset;
  const f64 = (n: number) => { const v = new Float64Array(buffer, at, n); at += 8 * n; return v; };
  const f32 = (n: number) => { const v = new Float32Array(buffer, at, n); at += 4 * n; return v; };
  const root = f64(ROOT), claim = f64(CLAIM), params = f64(2 * s.params);
  const flags = new Int32Array(buffer, at, FLAGS); at += 4 * FLAGS;
  const t = f32(3 * s.joints), r = f32(4 * s.joints), worldT = f32(3 * s.joints), worldR = f32(4 * s.joints), morphs = f32(s.morphs);
  return { root, claim, flags, params, t, r, worldT, worldR, morphs };
}
