/**
 * The Actor of DESIGN.md section 7: a Body's capabilities as tasks that run until they
 * succeed or fail, ticked by the behavior clock (30 Hz of simulated time; ticking after
 * every world frame works as well). A task's outcome is the Body's state of its capability:
 * the binding's report / succeedOn / failOn through CapabilityRunner.outcome, navigation's
 * agent status for GoTo, the duration for Say. Per capability:
 *
 * - SitDown: until seated ('sitting' / 'done'); StandUp: until standing again.
 * - GoTo: until the navigation agent arrives (success) or fails.
 * - ReachFor: until 'reached' (success) or 'outOfRange' (failure); the hand then holds.
 * - Gesture: until the clip ends ('done') or it failed (an unknown clip).
 * - GazeAt: until 'onTarget' (success); the gaze then keeps tracking until stopped.
 * - Face: until the root faces the point; Say: until its duration has passed.
 *
 * Termination may take several ticks: terminate() stops the capability and the task keeps
 * 'running' (terminating) until the Body reports the capability at rest, then fails with
 * reason 'terminated' (a reach: the stop is sent, the reach releases, wr falls, then the
 * task reports). A failed task stops its capability, so what it raised comes down. Starting
 * a capability that a running task holds ends that task with reason 'replaced'. GoTo while
 * seated is refused (body/conflict) unless the start says 'stand-first': then the task
 * stands up first and walks once standing.
 */
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { Body, BodyArgs } from './body.ts';

/** A task's status, as a behavior tree sees it. */
export type TaskStatus = 'running' | 'success' | 'failure';

/** Why a task ended: done (success), failed, terminated, refused (the Body returned diagnostics), replaced. */
export type TaskEnd = 'done' | 'failed' | 'terminated' | 'refused' | 'replaced';

/** The behavior clock: simulated seconds. */
export interface ActorClock {
  readonly time: number;
}

/** One task. */
export interface TaskHandle {
  /** Per actor, from 1 in start order. */
  readonly id: number;
  readonly capability: string;
  readonly args: BodyArgs;
  status(): TaskStatus;
  /** Why it ended; undefined while running. */
  reason(): TaskEnd | undefined;
  /** True from terminate() until the task ends. */
  terminating(): boolean;
  /** What the Body returned when the task started (refused when not empty). */
  readonly diagnostics: readonly Diagnostic[];
  /** Asks the task to end: the capability is stopped; the task reports once it is at rest. */
  terminate(): void;
}

/** A status change of a task, for the monitor and replay. */
export interface TaskLogEntry {
  /** Simulated seconds of the tick (or of the start, for starts and refusals). */
  readonly time: number;
  readonly task: number;
  readonly capability: string;
  readonly status: TaskStatus | 'terminating';
  readonly reason?: TaskEnd;
}

/** Per-start options. */
export interface TaskOptions {
  /**
   * GoTo while seated: 'fail' (the Body's body/conflict refuses the task; the default) or
   * 'stand-first' (the task stands up, then walks; one task throughout).
   */
  readonly whileSitting?: 'fail' | 'stand-first';
}

/** The Actor over one Body. */
export interface Actor {
  readonly body: Body;
  /** Starts a capability as a task; returns at once. */
  start(capability: string, args?: BodyArgs, options?: TaskOptions): TaskHandle;
  /** Updates the Body (unless told not to) and every running task. */
  tick(clock: ActorClock): void;
  /** Tasks still running, in start order. */
  running(): readonly TaskHandle[];
  /** Every status change so far. */
  readonly log: readonly TaskLogEntry[];
}

/** Actor options. */
export interface ActorOptions {
  /** Call body.update() at the start of each tick (default true; false when the host updates the body itself). */
  readonly updateBody?: boolean;
}

interface Task extends TaskHandle {
  st: TaskStatus;
  why: TaskEnd | undefined;
  ending: boolean;
  /** 'standing' while a stand-first GoTo stands up; then 'main'. */
  phase: 'main' | 'standing';
}

/** Builds an Actor over a Body. Bind-time: allocates. */
export function createActor(body: Body, options: ActorOptions = {}): Actor {
  const updateBody = options.updateBody ?? true;
  const tasks: Task[] = [];
  const log: TaskLogEntry[] = [];
  let nextId = 1;
  let now = 0;

  const end = (t: Task, status: 'success' | 'failure', why: TaskEnd): void => {
    t.st = status;
    t.why = why;
    t.ending = false;
    const i = tasks.indexOf(t);
    if (i >= 0) tasks.splice(i, 1);
    log.push({ time: now, task: t.id, capability: t.capability, status, reason: why });
  };

  const advance = (t: Task): void => {
    if (t.phase === 'standing') {
      const up = body.state('StandUp');
      if (up === 'running') return; // standing up is not cut short, terminating or not
      if (t.ending) { end(t, 'failure', 'terminated'); return; }
      if (up !== 'success') { end(t, 'failure', 'failed'); return; }
      t.phase = 'main';
      if (body.start(t.capability, t.args).length > 0) end(t, 'failure', 'failed');
      return;
    }
    const s = body.state(t.capability);
    if (t.ending) {
      if (s === 'idle') end(t, 'failure', 'terminated');
      return;
    }
    if (s === 'success') end(t, 'success', 'done');
    else if (s === 'failure') {
      body.stop(t.capability);
      end(t, 'failure', 'failed');
    } else if (s === 'idle') end(t, 'failure', 'failed'); // stopped from outside
  };

  return {
    body,
    log,
    start(capability, args = {}, options = {}) {
      for (const t of tasks) if (t.capability === capability) { end(t, 'failure', 'replaced'); break; }
      const standFirst = capability === 'GoTo' && options.whileSitting === 'stand-first' && body.isSitting();
      const diagnostics = standFirst ? body.start('StandUp', {}) : body.start(capability, args);
      const t: Task = {
        id: nextId++, capability, args, diagnostics, st: 'running', why: undefined, ending: false, phase: standFirst ? 'standing' : 'main',
        status: () => t.st,
        reason: () => t.why,
        terminating: () => t.ending,
        terminate() {
          if (t.st !== 'running' || t.ending) return;
          t.ending = true;
          if (t.phase === 'main') body.stop(capability);
          log.push({ time: now, task: t.id, capability, status: 'terminating' });
        },
      };
      log.push({ time: now, task: t.id, capability, status: 'running' });
      if (diagnostics.length > 0) {
        t.st = 'failure'; t.why = 'refused';
        log.push({ time: now, task: t.id, capability, status: 'failure', reason: 'refused' });
      } else tasks.push(t);
      return t;
    },
    tick(clock) {
      now = clock.time;
      if (updateBody) body.update();
      const snapshot = tasks.slice();
      for (let i = 0; i < snapshot.length; i++) if (snapshot[i].st === 'running') advance(snapshot[i]);
    },
    running: () => tasks.slice(),
  };
}
