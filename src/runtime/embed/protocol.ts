/**
 * The embedding runtime's calls, as plain data: the same requests go to a simulation in this
 * thread (mode 'main') or, as messages, to the simulation worker (mode 'shared').
 */
import type { BodyArgs, BodyState, TaskEnd, TaskStatus } from '../../behavior/body/index.ts';
import type { TreeArgs } from '../../behavior/tree/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';

/** How the runtime runs: coordinators in pose workers with shared memory, or all in this thread. */
export type RuntimeMode = 'shared' | 'main';

/** A request to the simulation. */
export type SimRequest =
  | { readonly kind: 'step'; readonly n: number }
  | { readonly kind: 'hash' }
  | { readonly kind: 'startEvent'; readonly event: string; readonly args?: TreeArgs; readonly priority?: number }
  | { readonly kind: 'message'; readonly name: string; readonly data?: TreeArgs }
  | { readonly kind: 'bodyStart'; readonly character: string; readonly capability: string; readonly args?: BodyArgs }
  | { readonly kind: 'bodyStop'; readonly character: string; readonly capability: string }
  | { readonly kind: 'bodyState'; readonly character: string; readonly capability: string }
  | { readonly kind: 'actorStart'; readonly character: string; readonly capability: string; readonly args?: BodyArgs }
  /** Fault injection for tests: pose worker `worker` stops answering and closes, as a crash would. */
  | { readonly kind: 'killPoseWorker'; readonly worker: number };

/** What each request answers. */
export interface SimAnswers {
  step: { frame: number };
  hash: { hash: number; frame: number };
  startEvent: { event: string };
  message: { frame: number };
  bodyStart: { diagnostics: Diagnostic[] };
  bodyStop: { diagnostics: Diagnostic[] };
  bodyState: { state: BodyState };
  actorStart: { task: number; diagnostics: Diagnostic[] };
  killPoseWorker: { killed: boolean };
}

/** Something that happened in the simulation, for `world.on(...)` listeners. */
export type SimNotice =
  | { readonly kind: 'event'; readonly time: number; readonly event: string; readonly status: string; readonly reason?: string }
  | { readonly kind: 'task'; readonly character: string; readonly task: number; readonly status: TaskStatus; readonly reason?: TaskEnd }
  | { readonly kind: 'diagnostic'; readonly diagnostic: Diagnostic }
  | { readonly kind: 'frame'; readonly frame: number; readonly time: number };
