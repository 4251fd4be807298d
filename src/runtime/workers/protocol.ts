/**
 * The hand-over between the simulation and its pose workers. Each worker has four Int32
 * words in a shared control array: GO (bumped by the simulation to start an operation),
 * DONE (set to GO's value by the worker when it has finished), OP (which operation) and
 * FAILED (1 when the operation threw; the reply channel then holds the message). Both sides
 * block in Atomics.wait; nothing spins. Per-frame commands and replies travel in byte
 * channels (channel.ts); start-up goes by postMessage.
 */
import type { WorldSceneDef } from '../../core/scene/index.ts';
import type { WorldSnapshot } from '../../core/world/index.ts';
import type { CharacterShape } from './shared-state.ts';

export const GO = 0, DONE = 1, OP = 2, FAILED = 3, READY = 4, GENERATION = 5;
/** Int32 words per worker in the control array. */
export const CONTROL_WORDS = 6;

export const OP_FRAME = 1, OP_SNAPSHOT = 2, OP_RESTORE = 3, OP_STOP = 4, OP_CHECKPOINT = 5;

/** Bytes of each worker's command and reply channels. */
export const CHANNEL_BYTES = 1 << 20;
/** Extra reply bytes per character, for snapshots. */
export const SNAPSHOT_BYTES_PER_CHARACTER = 96 << 10;

/** Where a channel lives. */
export interface ChannelPlace { readonly buffer: ArrayBufferLike; readonly offset: number; readonly bytes: number }

/** What a pose worker is started with (structured-cloned; the buffers are shared). */
export interface PoseWorkerInit {
  readonly kind: 'init';
  /** The world section with only this worker's characters, no environment. */
  readonly scene: WorldSceneDef;
  readonly poseKernel?: 'wasm' | 'js';
  readonly control: SharedArrayBuffer;
  /** This worker's first word in the control array. */
  readonly controlBase: number;
  readonly state: SharedArrayBuffer;
  /** Per character of the scene (id order): its offset in `state` and its shape. */
  readonly offsets: readonly number[];
  readonly shapes: readonly CharacterShape[];
  readonly command: ChannelPlace;
  readonly reply: ChannelPlace;
  /** A checkpoint to restore before it says READY (a restarted worker). */
  readonly restore?: WorldSnapshot;
  /** Which start of this worker it is (the GENERATION word it owns). */
  readonly generation?: number;
}

/**
 * What a pose worker posts: once, ready or failed; then a checkpoint after each
 * OP_CHECKPOINT (a structured clone of its world's snapshot, taken between frames, which the
 * pool keeps in case the worker is lost).
 */
export type PoseWorkerHello =
  | { readonly kind: 'ready'; readonly changes: FrameChanges }
  | { readonly kind: 'failed'; readonly message: string }
  | { readonly kind: 'checkpoint'; readonly frame: number; readonly snapshot: WorldSnapshot };

/** One command for one character's coordinator (c: its index in the worker). */
export type PoseCommand =
  | { readonly c: number; readonly k: 'param'; readonly i: number; readonly v: number; readonly now: boolean }
  | { readonly c: number; readonly k: 'send'; readonly to: string; readonly m: { readonly type: string; readonly data?: unknown } }
  | { readonly c: number; readonly k: 'broadcast'; readonly m: { readonly type: string; readonly data?: unknown } };

/** A frame's commands. */
export interface FrameCommands { readonly frame: number; readonly ops: readonly PoseCommand[] }

/** What changed in a frame, per character index: statuses, bypass flags, broadcasts heard, diagnostics. */
export interface FrameChanges {
  readonly status?: [number, number, string | null][];
  readonly bypass?: [number, number, 0 | 1][];
  readonly heard?: [number, { readonly type: string; readonly data?: unknown }][];
  readonly diagnostics?: [number, unknown][];
}
