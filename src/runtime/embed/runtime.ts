/**
 * The embedding runtime (DESIGN.md section 9): `createWorld({ scene, canvas, workers })`
 * validates a scene document, runs it and draws it. Two modes, and the world says which:
 * 'shared' (cross-origin isolated pages: navigation and behavior in a simulation worker,
 * coordinators in `workers` pose workers, frames through shared memory) and 'main' (no
 * isolation, or workers: 0: everything in this thread; the same poses, bit for bit, only
 * slower with many characters). Requests are answered as promises in both modes, so code
 * written against one runs against the other.
 */
import type { BodyArgs, BodyState, TaskEnd } from '../../behavior/body/index.ts';
import type { TreeArgs } from '../../behavior/tree/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import { skeletonForType } from '../../core/scene/index.ts';
import { liveRagdollWorlds } from '../../choreographers/physical-reaction/index.ts';
import { liveWasmPoseArenas } from '../../core/pose/index.ts';
import { compareById } from '../../core/world/index.ts';
import { recastLiveObjects } from '../../nav-recast/index.ts';
import { createSceneSimulation, loadStandardEnv, validateSceneDocument, type SceneDocument } from '../scene/index.ts';
import type { RuntimeMode, SimAnswers, SimNotice, SimRequest } from './protocol.ts';
import { RenderBuffer, renderBufferBytes } from './render-buffer.ts';
import { createSceneView, type SceneView } from './scene-view.ts';
import { createPlayLoop, SimHost, sceneObjectCount } from './sim-host.ts';
import type { SimWorkerInput } from './sim-worker.browser.ts';

/** createWorld's options. */
export interface WorldOptions {
  /** A scene document (parsed JSON). */
  readonly scene: unknown;
  /** Where to draw; omit to run without drawing. */
  readonly canvas?: HTMLCanvasElement;
  /** Pose workers (default 2); 0 runs everything in this thread. */
  readonly workers?: number;
  /** Start playing at once (default false). */
  readonly autoplay?: boolean;
  /** How long a pose worker may take over a frame before it counts as lost and is restarted (default 20 s). */
  readonly workerTimeoutMs?: number;
}

/** What `on` listens to. */
export type WorldEventName = SimNotice['kind'];

/** One character's Body and Actor, as promises. */
export interface CharacterHandle {
  readonly id: string;
  readonly body: {
    start(capability: string, args?: BodyArgs): Promise<Diagnostic[]>;
    stop(capability: string): Promise<Diagnostic[]>;
    state(capability: string): Promise<BodyState>;
  };
  readonly actor: {
    /** Runs a capability as a task; resolves when it ends (success or failure), with why. */
    run(capability: string, args?: BodyArgs): Promise<{ status: 'success' | 'failure'; reason?: TaskEnd }>;
  };
}

/** A running scene. */
export interface AdaptWorld {
  readonly mode: RuntimeMode;
  /** Why this mode (for the page to show). */
  readonly modeReason: string;
  readonly scene: SceneDocument;
  /** The last frame the simulation reported, and its simulated time. */
  readonly frame: number;
  readonly time: number;
  readonly playing: boolean;
  play(): void;
  pause(): void;
  /** Steps n frames (paused or not) and draws the last; resolves when it is drawn. */
  step(n?: number): Promise<void>;
  /** Resolves after the next frame has been drawn. */
  settled(): Promise<void>;
  character(id: string): CharacterHandle | undefined;
  /** Starts a scene event by id; `args` bind its parameters (actors included). Resolves to the event instance id. */
  startEvent(name: string, args?: TreeArgs, options?: { readonly priority?: number }): Promise<string>;
  /** Sends a message to message triggers. */
  message(name: string, data?: TreeArgs): Promise<void>;
  poseHash(): Promise<number>;
  /** Fault injection for tests: kills pose worker w as a crash would (false in one thread). */
  killPoseWorker(w: number): Promise<boolean>;
  /** Listens to notices of one kind; returns the unsubscribe. */
  on<K extends WorldEventName>(name: K, handler: (notice: Extract<SimNotice, { kind: K }>) => void): () => void;
  /** What it holds now (a test checks dispose frees it all). */
  resources(): WorldResources;
  /** Stops everything: workers terminated, GPU resources and WebAssembly memory freed. */
  dispose(): void;
}

/** Live resources: workers this world started, three.js GPU objects, WebAssembly objects in this thread. */
export interface WorldResources {
  readonly workers: number;
  readonly gpu: { readonly geometries: number; readonly textures: number };
  readonly wasm: { readonly poseArenas: number; readonly ragdollWorlds: number; readonly recastObjects: number };
}

/** The transport to the simulation: in this thread or in the simulation worker. */
interface Transport {
  /** Workers it started and runs (the simulation worker and its pose workers). */
  readonly workers: number;
  request<K extends SimRequest['kind']>(req: Extract<SimRequest, { kind: K }>): Promise<SimAnswers[K]>;
  play(): void;
  pause(): void;
  dispose(): void;
}

/** Validates and starts a scene. Rejects with the diagnostics' JSON paths when the scene is invalid. */
export async function createWorld(options: WorldOptions): Promise<AdaptWorld> {
  const env = await loadStandardEnv();
  const v = validateSceneDocument(options.scene, env.validation);
  if (!v.ok) throw new SceneInvalidError(v.diagnostics);
  const doc = v.scene;
  const types = new Map(doc.characterTypes.map((t) => [t.id, t] as const));
  const sorted = [...doc.characters].sort(compareById);
  const joints = sorted.map((c) => skeletonForType(types.get(c.type) as SceneDocument['characterTypes'][number], c.height).parents.length);
  const wanted = options.workers ?? 2;
  const isolated = typeof SharedArrayBuffer !== 'undefined' && (globalThis as { crossOriginIsolated?: boolean }).crossOriginIsolated === true;
  const mode: RuntimeMode = wanted > 0 && isolated ? 'shared' : 'main';
  const modeReason = mode === 'shared' ? `simulation worker and ${wanted} pose workers, shared memory`
    : wanted === 0 ? 'one thread (workers: 0)' : 'one thread: the page is not cross-origin isolated, so there is no shared memory (see docs/hosting.md)';
  const objects = sceneObjectCount(doc);
  const bytes = renderBufferBytes(joints, objects);
  const render = new RenderBuffer(mode === 'shared' ? new SharedArrayBuffer(bytes) : new ArrayBuffer(bytes), joints, objects);
  const listeners = new Map<WorldEventName, Set<(n: SimNotice) => void>>();
  let frame = 0, time = 0;
  const taskWaiters = new Map<string, (n: Extract<SimNotice, { kind: 'task' }>) => void>();
  const dispatch = (notices: readonly SimNotice[]): void => {
    for (const n of notices) {
      if (n.kind === 'frame') { frame = n.frame; time = n.time; }
      if (n.kind === 'task') { const key = `${n.character}#${n.task}`; taskWaiters.get(key)?.(n); taskWaiters.delete(key); }
      for (const l of listeners.get(n.kind) ?? []) l(n);
    }
  };

  const transport: Transport = mode === 'main' ? mainTransport(new SimHost(createSceneSimulation(doc, v.library, env.simulation), render, doc.throws), dispatch)
    : await workerTransport(options.scene, wanted, render, joints, dispatch, options.workerTimeoutMs);
  const view: SceneView | undefined = options.canvas ? createSceneView(options.canvas, doc, render) : undefined;
  let playing = false, raf = 0, disposed = false;
  const drawWaiters: (() => void)[] = [];
  const drawLoop = (): void => {
    raf = 0;
    if (disposed) return;
    view?.draw();
    for (const w of drawWaiters.splice(0)) w();
    if (playing) raf = requestAnimationFrame(drawLoop);
  };
  const redraw = (): Promise<void> => new Promise((resolve) => {
    drawWaiters.push(resolve);
    if (raf === 0) raf = requestAnimationFrame(drawLoop);
  });

  const world: AdaptWorld = {
    mode, modeReason, scene: doc,
    get frame() { return frame; },
    get time() { return time; },
    get playing() { return playing; },
    play() { if (!playing) { playing = true; transport.play(); if (raf === 0) raf = requestAnimationFrame(drawLoop); } },
    pause() { playing = false; transport.pause(); },
    async step(n = 1) { await transport.request({ kind: 'step', n }); await redraw(); },
    settled: redraw,
    character(id) {
      if (!sorted.some((c) => c.id === id)) return undefined;
      return {
        id,
        body: {
          start: async (capability, args) => (await transport.request({ kind: 'bodyStart', character: id, capability, ...(args ? { args } : {}) })).diagnostics,
          stop: async (capability) => (await transport.request({ kind: 'bodyStop', character: id, capability })).diagnostics,
          state: async (capability) => (await transport.request({ kind: 'bodyState', character: id, capability })).state,
        },
        actor: {
          async run(capability, args) {
            const started = await transport.request({ kind: 'actorStart', character: id, capability, ...(args ? { args } : {}) });
            if (started.diagnostics.length > 0) return { status: 'failure', reason: 'refused' };
            return new Promise((resolve) => taskWaiters.set(`${id}#${started.task}`, (n) => resolve({ status: n.status === 'success' ? 'success' : 'failure', ...(n.reason ? { reason: n.reason } : {}) })));
          },
        },
      };
    },
    async startEvent(name, args, opts = {}) {
      return (await transport.request({ kind: 'startEvent', event: name, ...(args ? { args } : {}), ...(opts.priority !== undefined ? { priority: opts.priority } : {}) })).event;
    },
    async message(name, data) { await transport.request({ kind: 'message', name, ...(data ? { data } : {}) }); },
    async poseHash() { return (await transport.request({ kind: 'hash' })).hash; },
    async killPoseWorker(w) { return (await transport.request({ kind: 'killPoseWorker', worker: w })).killed; },
    on(name, handler) {
      let set = listeners.get(name);
      if (set === undefined) { set = new Set(); listeners.set(name, set); }
      const h = handler as (n: SimNotice) => void;
      set.add(h);
      return () => { set.delete(h); };
    },
    resources() {
      const mem = view?.viewer.renderer.info.memory;
      return {
        workers: disposed ? 0 : transport.workers,
        gpu: { geometries: mem?.geometries ?? 0, textures: mem?.textures ?? 0 },
        wasm: { poseArenas: liveWasmPoseArenas(), ragdollWorlds: liveRagdollWorlds(), recastObjects: recastLiveObjects() },
      };
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      playing = false;
      if (raf !== 0) cancelAnimationFrame(raf);
      transport.dispose();
      view?.dispose();
      listeners.clear();
    },
  };
  view?.draw();
  if (options.autoplay) world.play();
  return world;
}

/** Thrown by createWorld for an invalid scene; `diagnostics` say where. */
export class SceneInvalidError extends Error {
  constructor(readonly diagnostics: readonly Diagnostic[]) {
    super(`invalid scene: ${diagnostics.map((d) => `${d.code} at ${d.path.join('.')}: ${d.message}`).join('; ')}`);
  }
}

function mainTransport(host: SimHost, dispatch: (n: readonly SimNotice[]) => void): Transport {
  const player = createPlayLoop(host, () => dispatch(host.takeNotices()));
  return {
    workers: 0,
    request: (req) => {
      try {
        const value = host.handle(req);
        dispatch(host.takeNotices());
        return Promise.resolve(value);
      } catch (e) {
        return Promise.reject(e instanceof Error ? e : new Error(String(e)));
      }
    },
    play: () => player.play(),
    pause: () => player.pause(),
    dispose() { player.pause(); host.sim.dispose(); },
  };
}

async function workerTransport(doc: unknown, workers: number, render: RenderBuffer, joints: readonly number[], dispatch: (n: readonly SimNotice[]) => void, workerTimeoutMs?: number): Promise<Transport> {
  const worker = new Worker(new URL('./sim-worker.browser.ts', import.meta.url), { type: 'module' });
  const pending = new Map<number, { resolve: (v: never) => void; reject: (e: Error) => void }>();
  let nextId = 1;
  let poseWorkers = 0;
  const post = (m: SimWorkerInput): void => worker.postMessage(m);
  await new Promise<void>((resolve, reject) => {
    worker.onmessage = (e: MessageEvent) => {
      const m = e.data as { kind: string; id?: number; value?: unknown; error?: string; notices?: SimNotice[]; message?: string; workers?: number };
      if (m.kind === 'ready') { poseWorkers = m.workers ?? 0; resolve(); }
      else if (m.kind === 'failed') reject(new Error(`[runtime] the simulation worker failed: ${m.message ?? ''}`));
      else if (m.kind === 'notices') dispatch(m.notices ?? []);
      else if (m.kind === 'answer' && m.id !== undefined) {
        const p = pending.get(m.id);
        pending.delete(m.id);
        if (m.error !== undefined) p?.reject(new Error(m.error)); else p?.resolve(m.value as never);
      }
    };
    worker.onerror = (e) => reject(new Error(`[runtime] the simulation worker failed: ${e.message}`));
    post({ kind: 'init', doc, workers, render: render.buffer as SharedArrayBuffer, joints, ...(workerTimeoutMs !== undefined ? { workerTimeoutMs } : {}) });
  });
  return {
    workers: 1 + poseWorkers,
    request: (req) => new Promise((resolve, reject) => {
      const id = nextId++;
      pending.set(id, { resolve: resolve as (v: never) => void, reject });
      post({ kind: 'request', id, request: req });
    }),
    play: () => post({ kind: 'play' }),
    pause: () => post({ kind: 'pause' }),
    dispose: () => { post({ kind: 'dispose' }); setTimeout(() => worker.terminate(), 500); },
  };
}
