/**
 * The coordinator's public interface and its snapshot (implemented in coordinator.ts, and by
 * the runtime's mirror of a coordinator that runs in a pose worker).
 */
import type { Diagnostic } from '../diagnostics/index.ts';
import type { Pose } from '../pose/index.ts';
import type { CompiledGraph } from '../posegraph/index.ts';
import type { SkeletonDef } from '../skeleton/index.ts';
import type { Message, RandomSource, RootClaim, RootState, StepClock } from './choreographer.ts';

/** Plain-data snapshot of a coordinator: parameters, choreographer/filter/probe state, shadows. */
export interface CoordinatorSnapshot {
  readonly current: Float64Array;
  readonly target: Float64Array;
  readonly nodeStates: readonly unknown[];
  readonly slotT: readonly Float32Array[];
  readonly slotR: readonly Float32Array[];
  readonly refValid: Uint8Array;
  readonly pending: readonly { readonly to: number; readonly message: Message }[];
  readonly broadcasts: readonly Message[];
}

/** A running coordinator for one character. */
export interface Coordinator {
  readonly plan: CompiledGraph;
  readonly skeleton: SkeletonDef;
  /** The final pose, rewritten by every {@link Coordinator.update}. */
  readonly finalPose: Pose;
  /** Runs one frame and returns {@link Coordinator.finalPose}. Allocates: no. */
  update(step: StepClock, root: RootState, rng: RandomSource): Pose;
  paramNames(): readonly string[];
  /** Sets a parameter's target; false for an unknown name. The value follows at its rate. */
  setParam(name: string, target: number): boolean;
  /** Sets a parameter's value and target at once (no smoothing); false for an unknown name. */
  setParamNow(name: string, value: number): boolean;
  /** The parameter's current (smoothed) value, or NaN for an unknown name. */
  getParam(name: string): number;
  getParamTarget(name: string): number;
  choreographerIds(): readonly string[];
  /**
   * Queues a message for one choreographer (delivered next frame). False, with a diagnostic,
   * for an unknown id or a message its type's schema refuses (so NaN never reaches a joint).
   */
  send(choreographerId: string, message: Message): boolean;
  /** This frame's root-motion request (active when a choreographer drives the root). */
  readonly rootClaim: RootClaim;
  /** Morph target names and the weights the face choreographer writes (see BindContext). */
  readonly morphTargets: readonly string[];
  readonly morphWeights: Float32Array;
  /** The latest diagnostics choreographers reported (at most MAX_COORDINATOR_DIAGNOSTICS), oldest first. */
  diagnostics(): readonly Diagnostic[];
  /** Empties the diagnostics list. */
  clearDiagnostics(): void;
  /** Publishes a broadcast from outside (delivered next frame to every choreographer). */
  broadcast(message: Message): void;
  /**
   * Listens to every broadcast delivered to the choreographers; a listener hears a frame's
   * broadcasts when that frame's update has finished (never in the middle of it), so what it
   * does to the coordinator takes effect on the next frame, as it would from another thread
   * (a coordinator in a pose worker, its listener in the simulation). Returns the unsubscribe.
   */
  subscribe(listener: (message: Message) => void): () => void;
  /** A choreographer's provenance share of every joint at the output (a live view). */
  shareOf(choreographerId: string): Float32Array | undefined;
  /**
   * A choreographer's shadow as of the last update (a live view, for overlays): its joints
   * (the mask) hold what it wrote; a bypassed or passive one's is stale or its input.
   */
  shadowOf(choreographerId: string): { readonly pose: Pose; readonly mask: Uint8Array } | undefined;
  /** True when the choreographer is a transformer that passed its input through unchanged last frame (an idle ragdoll: see Choreographer.passive). */
  isPassive(choreographerId: string): boolean;
  /** True when level of detail bypasses the choreographer this frame. */
  isBypassed(choreographerId: string): boolean;
  status(choreographerId: string): string | undefined;
  snapshot(): CoordinatorSnapshot;
  restore(snapshot: CoordinatorSnapshot): void;
  /** Frees what its choreographers hold outside the JS heap; it must not be updated afterwards. */
  dispose(): void;
}
