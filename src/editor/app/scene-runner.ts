/**
 * The running scene behind the editor: a SceneSimulation of the document in this thread,
 * its play loop (requestAnimationFrame, at a speed), the transport (step, reset, seek), and
 * live edits. When the document changes, `load` decides what the edit needs:
 *
 * - nothing, when only what the runtime never reads changed (layout, title, camera);
 * - the new parameter defaults sent to the running coordinators (`setParam`), when only
 *   pose graph defaults changed (a slider);
 * - otherwise a new simulation of the new document, brought to the same frame by
 *   re-simulating from frame 0 with the recorded inputs (sim-recording.ts).
 *
 * A rebuild re-simulates for at most CATCH_UP_BUDGET_MS of real time at once and then goes on
 * frame by frame of the page (`catchUp` says how far), so an edit late in a long run never
 * freezes the page; the transport, an input or another edit finishes it first (or replaces
 * it). A document with errors does not replace the running scene: the last valid one goes on
 * and `blocked` holds the errors. Seeking back restores the nearest snapshot (snapshot-list.ts)
 * and steps forward; a simulation that took live parameter changes is rebuilt instead, since
 * its start no longer matches the document. React never drives this loop; it reads the
 * state store.
 */
import { createStore, type StoreApi } from 'zustand/vanilla';
import type { TreeArgs } from '../../behavior/tree/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import {
  createSceneSimulation, type SceneDocument, type SceneSimulation, type SceneValidationOptions, type SimulationEnv, type SimulationInput, type SimulationSnapshot,
} from '../../runtime/scene/index.ts';
import { clampSpeed, framesDue } from './play-clock.ts';
import { changedParamDefaults, prepareRunnable, runtimeKey, structureKey } from './runnable-scene.ts';
import { advanceTo, applyDueInputs, truncateRecording } from './sim-recording.ts';
import { dropSnapshotsAfter, nearestSnapshot, START_SNAPSHOT } from './snapshot-list.ts';

/** What the transport and the views read. */
export interface RunnerState {
  /** The running simulation (null before the first valid document). */
  readonly sim: SceneSimulation | null;
  /** The scene it runs (validated, with effective pose graphs). */
  readonly scene: SceneDocument | null;
  readonly frame: number;
  /** Simulated seconds. */
  readonly time: number;
  /** The furthest frame this run has reached (the timeline's end). */
  readonly maxFrame: number;
  readonly playing: boolean;
  readonly speed: number;
  /** Grows whenever the simulation moved or was replaced. */
  readonly revision: number;
  /** How many simulations were built (tests read it: a slider edit builds none). */
  readonly builds: number;
  /** The errors of the newest document, while the last valid one runs instead (empty: none). */
  readonly blocked: readonly Diagnostic[];
  /** What went wrong building or stepping, if something threw. */
  readonly failure: string | null;
  /** A rebuild still re-simulating up to `target` (null: none). */
  readonly catchUp: { readonly target: number } | null;
}

/** Where the play loop gets its frames and its clock (the page's by default). */
export interface FrameScheduler {
  /** Milliseconds, monotonic. */
  now(): number;
  request(callback: () => void): unknown;
  cancel(handle: unknown): void;
}

/** What a runner needs. */
export interface SceneRunnerOptions {
  readonly validation: SceneValidationOptions;
  readonly env: SimulationEnv;
  readonly frames?: FrameScheduler;
}

/** The running scene; see the file comment. */
export interface SceneRunner {
  readonly state: StoreApi<RunnerState>;
  /** Runs a document from frame 0 with no inputs (open, new, recover). */
  open(doc: SceneDocument): void;
  /** The document changed: applies it to the run, keeping the frame. */
  load(doc: SceneDocument): void;
  play(): void;
  pause(): void;
  /** Steps `n` frames (playing or not). */
  step(n?: number): void;
  /** Back to frame 0 with no inputs. */
  reset(): void;
  /** Moves to `frame` of this run (0 to maxFrame), re-simulating as needed. */
  seek(frame: number): void;
  setSpeed(speed: number): void;
  /** Starts a document event by id now; returns its instance id, or the error message. */
  startEvent(id: string, args?: TreeArgs): { ok: true; instance: string } | { ok: false; message: string };
  /** The recorded inputs of this run. */
  inputs(): readonly SimulationInput[];
  dispose(): void;
}

const pageFrames: FrameScheduler = {
  now: () => performance.now(),
  request: (cb) => requestAnimationFrame(cb),
  cancel: (h) => cancelAnimationFrame(h as number),
};

/** Real milliseconds a rebuild re-simulates before it lets the page draw (then again each page frame). */
export const CATCH_UP_BUDGET_MS = 50;
/** Frames re-simulated between two looks at the clock. */
const CATCH_UP_CHUNK = 10;

const message = (e: unknown): string => (e instanceof Error ? e.message : String(e));

/** Creates a runner with nothing loaded yet. */
export function createSceneRunner(options: SceneRunnerOptions): SceneRunner {
  const { validation, env } = options;
  const frames = options.frames ?? pageFrames;
  const state = createStore<RunnerState>()(() => ({
    sim: null, scene: null, frame: 0, time: 0, maxFrame: 0, playing: false, speed: 1, revision: 0, builds: 0, blocked: [], failure: null, catchUp: null,
  }));
  let recording: SimulationInput[] = [];
  let snapshots: SimulationSnapshot[] = [];
  /** The document the simulation runs, and its keys. */
  let running: { doc: SceneDocument; key: string; structure: string } | null = null;
  let lastLoaded: SceneDocument | null = null;
  /** The simulation took live parameter changes: its start no longer matches `running.doc`. */
  let drifted = false;
  /** The frame a rebuild is re-simulating to (null: none), and its scheduled continuation. */
  let pending: number | null = null;
  let catchHandle: unknown = null;
  let handle: unknown = null;
  let lastTick = 0;
  let carry = 0;

  const publish = (extra: Partial<RunnerState> = {}): void => {
    const s = state.getState();
    const sim = extra.sim !== undefined ? extra.sim : s.sim;
    const frame = sim?.frame ?? 0;
    state.setState({
      ...extra, frame, time: sim?.time ?? 0, maxFrame: Math.max(extra.maxFrame ?? s.maxFrame, frame), revision: s.revision + 1,
      catchUp: pending === null ? null : { target: pending },
    });
  };
  const stopLoop = (): void => {
    if (handle !== null) frames.cancel(handle);
    handle = null;
  };
  const stopCatchUp = (): void => {
    if (catchHandle !== null) frames.cancel(catchHandle);
    catchHandle = null;
    pending = null;
  };
  const fail = (e: unknown): void => {
    stopLoop();
    stopCatchUp();
    state.setState({ playing: false, failure: message(e), catchUp: null });
  };

  /** Re-simulates toward `pending` for one budget; schedules the rest. */
  const catchUp = (): void => {
    catchHandle = null;
    const sim = state.getState().sim;
    if (sim === null || pending === null) return;
    const deadline = frames.now() + CATCH_UP_BUDGET_MS;
    try {
      applyDueInputs(sim, recording);
      while (sim.frame < pending && frames.now() < deadline) advanceTo(sim, recording, Math.min(pending, sim.frame + CATCH_UP_CHUNK), snapshots);
    } catch (e) {
      fail(e);
      return;
    }
    if (sim.frame >= pending) pending = null;
    else catchHandle = frames.request(catchUp);
    // the play loop owes nothing for the time the catch-up took
    lastTick = frames.now();
    publish();
  };
  /** Finishes a rebuild's re-simulation now (before a transport action or an input). */
  const finishCatchUp = (): void => {
    if (pending === null) return;
    const target = pending;
    stopCatchUp();
    const sim = state.getState().sim;
    try {
      if (sim !== null) advanceTo(sim, recording, target, snapshots);
    } catch (e) {
      fail(e);
    }
    publish();
  };
  /** The frame the run is at, or is re-simulating to. */
  const currentFrame = (): number => pending ?? state.getState().sim?.frame ?? 0;

  /** A new simulation of `doc` brought to `frame` with the recording (`keepFuture`: inputs after it stay). */
  const rebuild = (doc: SceneDocument, frame: number, keepFuture: boolean): boolean => {
    const runnable = prepareRunnable(doc, validation);
    if (!runnable.ok) {
      state.setState({ blocked: runnable.diagnostics });
      return false;
    }
    let sim: SceneSimulation;
    try {
      sim = createSceneSimulation(runnable.scene, runnable.library, env);
    } catch (e) {
      state.setState({ failure: message(e) });
      return false;
    }
    stopCatchUp();
    // the recording is in frame order; what came after `frame` belonged to the old document's run
    if (!keepFuture) {
      const cut = recording.findIndex((i) => i.frame > frame);
      if (cut >= 0) recording.length = cut;
    }
    state.getState().sim?.dispose();
    snapshots = [];
    running = { doc, key: runtimeKey(doc), structure: structureKey(doc) };
    drifted = false;
    pending = frame;
    const s = state.getState();
    publish({ sim, scene: runnable.scene, builds: s.builds + 1, blocked: [], failure: null, maxFrame: keepFuture ? s.maxFrame : frame });
    catchUp();
    return true;
  };

  /** Sends changed parameter defaults to the running coordinators of their type. */
  const applyLiveParams = (doc: SceneDocument): void => {
    const sim = state.getState().sim;
    if (sim === null || running === null) return;
    const own = new Map(doc.characters.map((c) => [c.id, c.params ?? {}] as const));
    for (const p of changedParamDefaults(running.doc, doc)) {
      for (const c of sim.world.characters) {
        if (c.typeId !== p.typeId || Object.hasOwn(own.get(c.id) ?? {}, p.name)) continue;
        if (c.coordinator.setParam(p.name, p.value)) drifted = true;
      }
    }
    running = { ...running, doc, key: runtimeKey(doc) };
  };

  const moveTo = (frame: number): void => {
    finishCatchUp();
    const sim = state.getState().sim;
    if (sim === null || running === null) return;
    if (drifted && frame < sim.frame) {
      rebuild(running.doc, frame, true);
      return;
    }
    try {
      if (frame < sim.frame) sim.restore(nearestSnapshot(snapshots, frame));
      advanceTo(sim, recording, frame, snapshots);
    } catch (e) {
      fail(e);
    }
    publish();
  };

  const tick = (): void => {
    handle = null;
    const s = state.getState();
    if (!s.playing || s.sim === null) return;
    const now = frames.now();
    const due = framesDue(carry, (now - lastTick) / 1000, s.speed, s.sim.world.rate);
    lastTick = now;
    carry = due.carry;
    // while a rebuild catches up, playing waits for it
    if (due.frames > 0 && pending === null) moveTo(s.sim.frame + due.frames);
    if (state.getState().playing) handle = frames.request(tick);
  };

  const open = (doc: SceneDocument): void => {
    lastLoaded = doc;
    recording = [];
    snapshots = [];
    if (rebuild(doc, 0, false)) return;
    // nothing valid to run for this document: the old scene must not pass for it
    stopCatchUp();
    state.getState().sim?.dispose();
    running = null;
    publish({ sim: null, scene: null, maxFrame: 0 });
  };

  return {
    state,
    open,
    load(doc) {
      if (doc === lastLoaded) return;
      lastLoaded = doc;
      if (running === null) { open(doc); return; }
      const key = runtimeKey(doc);
      if (key === running.key) {
        running = { ...running, doc };
        if (state.getState().blocked.length > 0) state.setState({ blocked: [] });
        return;
      }
      if (structureKey(doc) === running.structure) {
        finishCatchUp();
        applyLiveParams(doc);
        state.setState({ blocked: [] });
        return;
      }
      rebuild(doc, currentFrame(), false);
    },
    play() {
      const s = state.getState();
      if (s.playing || s.sim === null) return;
      state.setState({ playing: true, failure: null });
      lastTick = frames.now();
      carry = 0;
      handle = frames.request(tick);
    },
    pause() {
      stopLoop();
      state.setState({ playing: false });
    },
    step(n = 1) {
      finishCatchUp();
      const sim = state.getState().sim;
      if (sim !== null) moveTo(sim.frame + Math.max(0, Math.floor(n)));
    },
    reset() {
      stopCatchUp();
      const sim = state.getState().sim;
      if (sim === null || running === null) return;
      recording = [];
      snapshots = [];
      if (drifted) {
        rebuild(running.doc, 0, false);
      } else {
        try { sim.restore(START_SNAPSHOT); } catch (e) { fail(e); }
        publish();
      }
      state.setState({ maxFrame: 0 });
    },
    seek(frame) {
      finishCatchUp();
      moveTo(Math.max(0, Math.min(state.getState().maxFrame, Math.round(frame))));
    },
    setSpeed(speed) {
      state.setState({ speed: clampSpeed(speed) });
    },
    startEvent(id, args = {}) {
      finishCatchUp();
      const s = state.getState();
      const sim = s.sim;
      if (sim === null) return { ok: false, message: 'no scene is running' };
      if (sim.frame < s.maxFrame || recording.length > sim.inputs().length) {
        // an input now rewrites what came after it in this run
        truncateRecording(sim, recording);
        dropSnapshotsAfter(snapshots, sim.frame);
        state.setState({ maxFrame: sim.frame });
      }
      try {
        const instance = sim.startEvent(id, args);
        recording.push(sim.inputs()[sim.inputs().length - 1]);
        publish();
        return { ok: true, instance };
      } catch (e) {
        return { ok: false, message: message(e) };
      }
    },
    inputs: () => recording,
    dispose() {
      stopLoop();
      stopCatchUp();
      state.getState().sim?.dispose();
      state.setState({ sim: null, scene: null, playing: false, catchUp: null });
      running = null;
    },
  };
}
