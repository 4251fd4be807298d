/**
 * The choreographer contract (DESIGN.md section 5) and the registry they are looked up in.
 *
 * A choreographer writes its private shadow each frame: a generator from nothing, a
 * transformer from the input pose that the coordinator has copied into its shadow. Its
 * state is plain data (numbers, strings, typed arrays, plain objects and arrays of those)
 * in `state`, so a snapshot can copy it; everything else it holds is derived at bind time.
 */
import type { ClipLibrary, SampledClip } from '../clip/index.ts';
import type { Diagnostic } from '../diagnostics/index.ts';
import type { GroundQuery } from '../ground/index.ts';
import type { BlendLayout, Pose } from '../pose/index.ts';
import type { PoseBlender } from './bind-shared.ts';
import type { SkeletonDef } from '../skeleton/index.ts';
import type { z } from '../zod.ts';

export type { GroundQuery };

/** Generator (no input) or transformer (one input pose). */
export type ChoreographerKind = 'generator' | 'transformer';

/** A command or a broadcast: a type and an optional plain-data payload. */
export interface Message {
  readonly type: string;
  readonly data?: unknown;
}

/** Where a character's root is and how it moves (navigation owns it). Units: m, m/s, rad, rad/s. */
export interface RootState {
  /** World position, 3 floats. */
  readonly position: Float64Array;
  /** World velocity, 3 floats. */
  readonly velocity: Float64Array;
  /** Heading in radians about +Y; 0 faces +Z. */
  heading: number;
  /** Angular velocity about +Y in rad/s. */
  angularVelocity: number;
}

/**
 * The world's step counter, read by every coordinator each frame. Passed as an object rather
 * than as numbers so that no double is boxed across a call in the per-frame path.
 */
export interface StepClock {
  /** Step length in seconds. */
  dt: number;
  /** Simulated time in seconds at the start of this step. */
  time: number;
  /** Integer frame counter. */
  frame: number;
}

/**
 * A root-motion request (DESIGN.md section 6): a choreographer that drives the root for a
 * while (sit: the last steps onto the seat; jump: the flight) sets `active` and the root it
 * wants during its update, every frame it wants it. The coordinator clears it before each
 * frame; the world applies it after the frame and hands the root back to navigation when a
 * frame passes with no request.
 */
export interface RootClaim {
  active: boolean;
  /** Node id of the claiming choreographer. */
  owner: string;
  /** World position the root takes this frame (y included: a jump leaves the ground). */
  readonly position: Float64Array;
  /** Heading the root takes this frame, radians about +Y. */
  heading: number;
}

/** Publishes broadcasts; they reach every choreographer and listener at the next frame. */
export interface BroadcastSink {
  broadcast(message: Message): void;
}

/** A seeded random stream (the world gives each character its own). */
export interface RandomSource {
  /** Uniform in [0, 1). */
  next(): number;
}

/**
 * What a choreographer sees each frame. The coordinator owns one and rewrites its fields
 * every frame; a choreographer reads them during `update` and keeps no reference.
 */
export interface FrameContext {
  /** Step length in seconds. */
  dt: number;
  /** Simulated time in seconds. */
  time: number;
  /** Integer frame counter. */
  frame: number;
  root: RootState;
  rng: RandomSource;
  readonly bus: BroadcastSink;
  /** The ground height field (a flat plane y = 0 unless the world gives one). */
  readonly ground: GroundQuery;
  /** This frame's root-motion request, cleared before the frame (see {@link RootClaim}). */
  readonly rootClaim: RootClaim;
  /** Current (smoothed) values of the pose graph's parameters, by index (see BindContext.paramIndex). */
  readonly params: Float64Array;
}

/** What a choreographer is given once, when its graph is bound to a skeleton. */
export interface BindContext {
  readonly skeleton: SkeletonDef;
  readonly clips: ClipLibrary;
  /** Its joints (the shadow's mask) on this skeleton. */
  readonly mask: Uint8Array;
  /** Its node id in the pose graph. */
  readonly id: string;
  /** The index of a pose graph parameter in FrameContext.params, or -1. Bind-time only. */
  paramIndex(name: string): number;
  /**
   * The clip called `name`, bound to this skeleton and ready to sample with the
   * coordinator's kernel (JS or WebAssembly), or undefined. Call when the clip is first
   * needed (it binds once and caches), never per frame.
   */
  clip(name: string): SampledClip | undefined;
  /**
   * Bind-time data made once per key and shared by every character with this skeleton in the
   * same world (a blend space, a layout, a table, a blender): it must never change after
   * `make`. Keys are per choreographer type. Call at bind time only.
   */
  shared<T>(key: string, make: () => T): T;
  /**
   * `count` scratch poses shared by every character of the world, in the coordinator's kernel
   * memory (so clips sample and blenders blend into them with the kernel): their contents are
   * undefined when an update starts, so write before reading, and keep nothing in them across
   * frames. Keys are per choreographer type. Bind-time.
   */
  scratchPoses(key: string, count: number): readonly Pose[];
  /** A blender over `layout` with the coordinator's kernel (wrap it in `shared` to make one per world). Bind-time. */
  blender(layout: BlendLayout): PoseBlender;
  /**
   * Records a diagnostic the user must see (a bad message, a missing clip, no face rig).
   * The coordinator keeps the latest ones; see Coordinator.diagnostics. Not for per-frame use
   * in steady state: report a condition once, when it starts.
   */
  report(diagnostic: Diagnostic): void;
  /** Morph target (blend shape) names of the character's model, in the order of `morphWeights`. */
  readonly morphTargets: readonly string[];
  /**
   * Morph target weights in [0, 1], one per name; a face choreographer writes them and the
   * viewer applies them. Not blended by the pose graph: the last writer wins.
   */
  readonly morphWeights: Float32Array;
}

/** A running choreographer instance. */
export interface Choreographer {
  /** Plain-data state; a snapshot copies it, a restore writes it back. */
  readonly state: object;
  /**
   * Writes the shadow's joints for this frame. For a transformer `shadow` already holds the
   * input pose. Must not allocate.
   */
  update(frame: FrameContext, shadow: Pose): void;
  /** A command sent to this choreographer by id. */
  receive(message: Message): void;
  /** A broadcast from the bus (optional). */
  onBroadcast?(message: Message): void;
  /**
   * True when its last update left the shadow equal to its input (a transformer at rest, such
   * as an idle ragdoll), so a blend may read the input instead and skip the copy (optional;
   * transformers only). Called after its update, every frame: must not allocate.
   */
  passive?(): boolean;
  /** Its status for the Actor layer, e.g. "playing" / "done" (optional). */
  status?(): string;
  /** Frees what it holds outside the JS heap (a physics world), when its coordinator is disposed (optional). */
  dispose?(): void;
}

/** A registered choreographer type: how to make instances of it. */
export interface ChoreographerType<P = unknown> {
  readonly type: string;
  readonly kind: ChoreographerKind;
  /** Validates the node's params (defaults filled in). */
  readonly paramsSchema: z.ZodType<P>;
  /**
   * Its default joints on a skeleton, as a mask, when the node does not list joints. Given
   * the node's parsed params where they are known (a left-arm reach owns the left arm).
   */
  defaultJoints(skeleton: SkeletonDef, params?: P): Uint8Array;
  create(params: P, bind: BindContext): Choreographer;
  /** One line for the editor's palette. */
  readonly description?: string;
  /**
   * The messages it accepts, each with a zod schema for its data. The coordinator checks a
   * message against it when it is sent and refuses (with a diagnostic) a type not listed or
   * data that does not match, so a NaN or infinite target never reaches `receive`. A type
   * without `messages` accepts anything.
   */
  readonly messages?: Readonly<Record<string, z.ZodType>>;
}

/** A set of choreographer types, passed in (never a module singleton). */
export interface ChoreographerRegistry {
  get(type: string): ChoreographerType | undefined;
  types(): string[];
}

/** Any choreographer type, whatever its params (the registry checks params with its schema). */
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type AnyChoreographerType = ChoreographerType<any>;

/** Builds a registry from types; a duplicate type name is a programmer error. */
export function createChoreographerRegistry(types: readonly AnyChoreographerType[]): ChoreographerRegistry {
  const map = new Map<string, ChoreographerType>();
  for (const t of types) {
    if (map.has(t.type)) throw new Error(`[coordinator] duplicate choreographer type "${t.type}"`);
    map.set(t.type, t as ChoreographerType);
  }
  return { get: (type) => map.get(type), types: () => [...map.keys()] };
}
