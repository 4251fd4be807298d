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

/** OP_CRASH is fault injection for tests: the worker leaves its loop without answering and closes, as a crash would. */
/** OP_RESET puts a worker's world back to its start (its own start snapshot). */
export const OP_FRAME = 1, OP_SNAPSHOT = 2, OP_RESTORE = 3, OP_STOP = 4, OP_CHECKPOINT = 5, OP_CRASH = 6, OP_RESET = 7;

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

/** The spare's two words, after every member's: [0] READY (1: loaded, waiting), [1] GO (bumped to activate it). */
export const SPARE_READY = 0, SPARE_GO = 1, SPARE_WORDS = 2;

/**
 * A spare pose worker (started with the pool, and again after each use): it loads the pose
 * environment, says SPARE_READY and blocks; a restart activates it through shared memory
 * alone, so it works where a blocked thread cannot start a new worker (a browser's
 * simulation worker waits in Atomics.wait, and nested workers start through its event loop).
 */
export interface PoseSpareInit {
  readonly kind: 'spare';
  readonly control: SharedArrayBuffer;
  readonly spareBase: number;
  readonly state: SharedArrayBuffer;
  /** Where the activation is written. */
  readonly activation: ChannelPlace;
  /** Each member's command and reply channels. */
  readonly members: readonly { readonly command: ChannelPlace; readonly reply: ChannelPlace }[];
  readonly poseKernel?: 'wasm' | 'js';
}

/** What activates a spare as member `member` (written as JSON into its activation channel). */
export interface SpareActivation {
  readonly member: number;
  readonly generation: number;
  readonly controlBase: number;
  readonly scene: WorldSceneDef;
  readonly offsets: readonly number[];
  readonly shapes: readonly CharacterShape[];
  readonly restore?: WorldSnapshot;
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
