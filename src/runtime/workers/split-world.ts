/**
 * A world whose coordinators run in a pool of pose workers (DESIGN.md section 8): navigation
 * (and, above it, behavior) runs here; each frame the roots go to shared memory, every
 * worker steps its characters' coordinators at once, and this thread blocks on Atomics until
 * all are done, then takes in roots, claims, parameters, statuses and broadcasts. It is a
 * core `World` (bodies, props and the scheduler run on it unchanged) and gives the same
 * poses, bit for bit, as the one-thread world: the same order of operations, the same
 * next-frame rule for everything that crosses threads, the same per-character RNG streams.
 * Characters are split into contiguous blocks of the id order, one block per worker.
 *
 * It must run where Atomics.wait may block: a worker in a browser, any thread in Node.
 */
import { createSceneNavigation } from '../../core/nav/index.ts';
import { compilePoseGraph } from '../../core/posegraph/index.ts';
import { skeletonForType, validateWorldScene, type WorldSceneDef } from '../../core/scene/index.ts';
import { compareById, createPoseHasher, hashWorldCharacters, holdForClaim, rngForStream, type World, type WorldCharacter, type WorldEnv, type WorldSnapshot } from '../../core/world/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { StepClock } from '../../core/coordinator/index.ts';
import { CoordinatorMirror } from './coordinator-mirror.ts';
import { CHANNEL_BYTES, CONTROL_WORDS, SNAPSHOT_BYTES_PER_CHARACTER, SPARE_WORDS, type FrameChanges, type PoseWorkerInit } from './protocol.ts';
import { PoseWorkerPool, type SpawnPoseWorker } from './worker-pool.ts';
import { characterState, layoutStates, type CharacterShape, type CharacterState } from './shared-state.ts';

/** Split world options. */
export interface SplitWorldOptions {
  readonly workers: number;
  readonly spawn: SpawnPoseWorker;
  /** How long an operation may take before its worker counts as lost and is restarted (default 20 s). */
  readonly timeoutMs?: number;
  /**
   * Frames between checkpoints of the workers' state, which bound the input log a restart
   * replays (default 600; 0: none, a restart replays from frame 0). Each worker takes its
   * snapshot and posts a structured clone of it (docs/performance.md gives the cost).
   */
  readonly checkpointEvery?: number;
  /** Told when a lost pose worker has been brought back. */
  readonly onRecover?: (worker: number, why: string) => void;
}

/** The world with its pool. */
export interface SplitWorld extends World {
  readonly workers: number;
  /** Worker threads it runs: the pose workers and the spare a restart takes over. */
  readonly threads: number;
  /** Which characters each worker runs (indices into `characters`). */
  readonly assignment: readonly (readonly number[])[];
  /**
   * Milliseconds the last frame spent: [0] navigation, [1] the pose stage (from the hand-over
   * to the last worker's done, commands and replies included), [2] taking the results in.
   */
  readonly stageMs: Float64Array;
  /** Pose workers lost and brought back so far. */
  readonly recoveries: number;
  /** Asks every worker for a checkpoint now (one is taken every `checkpointEvery` frames anyway). */
  checkpoint(): void;
  /** Fault injection for tests: worker w leaves its loop without answering and closes, as a crash would. */
  killWorker(w: number): boolean;
}

/** Builds a split world; resolves once every worker is ready. */
export async function createSplitWorld(sceneInput: unknown, env: WorldEnv, options: SplitWorldOptions): Promise<SplitWorld> {
  const v = validateWorldScene(sceneInput, env.registry);
  if (!v.ok) throw new Error(`[workers] invalid scene: ${v.diagnostics[0].code} at ${v.diagnostics[0].path.join('.')}: ${v.diagnostics[0].message}`);
  const scene: WorldSceneDef = v.scene;
  const rate = env.rate ?? 60, dt = 1 / rate;
  const k = Math.max(1, Math.min(options.workers, scene.characters.length || 1));
  const sorted = [...scene.characters].sort(compareById);
  const types = new Map(scene.characterTypes.map((t) => [t.id, t] as const));
  const bound = sorted.map((c) => {
    const type = types.get(c.type);
    if (type === undefined) throw new Error(`[workers] unknown character type "${c.type}"`);
    const skeleton = skeletonForType(type, c.height);
    return { skeleton, plan: compilePoseGraph(type.posegraph, env.registry, skeleton), morphs: env.morphTargets?.[c.type] ?? [] };
  });
  const shapes: CharacterShape[] = bound.map((b) => ({ joints: b.skeleton.parents.length, params: b.plan.params.names.length, morphs: b.morphs.length }));
  const layout = layoutStates(shapes);
  const stateBuffer = new SharedArrayBuffer(layout.bytes);
  const control = new SharedArrayBuffer(4 * (CONTROL_WORDS * k + SPARE_WORDS));
  const assignment = Array.from({ length: k }, (_, w) => {
    const from = Math.floor((w * sorted.length) / k), to = Math.floor(((w + 1) * sorted.length) / k);
    return Array.from({ length: to - from }, (_, i) => from + i);
  });
  const states: CharacterState[] = shapes.map((s, i) => characterState(stateBuffer, layout.offsets[i], s));

  const inits: PoseWorkerInit[] = assignment.map((chars, w) => {
    const replyBytes = CHANNEL_BYTES + SNAPSHOT_BYTES_PER_CHARACTER * chars.length;
    const channels = new SharedArrayBuffer(CHANNEL_BYTES + replyBytes);
    return {
      kind: 'init',
      scene: { seed: scene.seed, characterTypes: scene.characterTypes, characters: chars.map((i) => { const { nav: _n, ...c } = sorted[i]; return c; }) },
      ...(env.poseKernel !== undefined ? { poseKernel: env.poseKernel } : {}),
      control, controlBase: w * CONTROL_WORDS, state: stateBuffer, offsets: chars.map((i) => layout.offsets[i]), shapes: chars.map((i) => shapes[i]),
      command: { buffer: channels, offset: 0, bytes: CHANNEL_BYTES }, reply: { buffer: channels, offset: CHANNEL_BYTES, bytes: replyBytes },
    };
  });
  const { pool, hellos } = await PoseWorkerPool.start(inits, assignment, states, {
    spawn: options.spawn, timeoutMs: options.timeoutMs ?? 20_000, checkpointEvery: options.checkpointEvery ?? 600,
    ...(options.onRecover ? { onRecover: options.onRecover } : {}),
  });
  const pools = pool.members;

  const owner = new Int32Array(sorted.length), local = new Int32Array(sorted.length);
  assignment.forEach((chars, w) => chars.forEach((i, j) => { owner[i] = w; local[i] = j; }));
  const mirrors = sorted.map((c, i) => new CoordinatorMirror(bound[i].plan, bound[i].skeleton, env.registry, bound[i].morphs, states[i], pools[owner[i]].ops, local[i]));
  const characters: WorldCharacter[] = sorted.map((c, i) => ({
    id: c.id, typeId: c.type, skeleton: bound[i].skeleton, coordinator: mirrors[i],
    root: { position: Float64Array.from(c.position), velocity: new Float64Array(3), heading: c.heading, angularVelocity: 0 },
    rng: rngForStream(scene.seed, c.id), pose: mirrors[i].finalPose, worldT: states[i].worldT, worldR: states[i].worldR,
  }));
  const byId = new Map(characters.map((c) => [c.id, c] as const));
  const navigation = scene.environment
    ? createSceneNavigation(scene.environment, characters.map((c, i) => ({ id: c.id, nav: sorted[i].nav, root: c.root })), { ...env.navigation, rate })
    : undefined;
  const navStart = navigation?.snapshot();
  const claimed = new Uint8Array(characters.length);
  const hasher = createPoseHasher();
  const clock: StepClock = { dt, time: 0, frame: 0 };
  const stageMs = new Float64Array(3);
  let frame = 0;

  const apply = (w: number, changes: FrameChanges | undefined): void => {
    if (changes === undefined) return;
    const chars = pools[w].chars;
    for (const [c, j, s] of changes.status ?? []) mirrors[chars[c]].setStatus(j, s);
    for (const [c, j, b] of changes.bypass ?? []) mirrors[chars[c]].setBypassed(j, b);
    for (const [c, d] of changes.diagnostics ?? []) mirrors[chars[c]].addDiagnostic(d as Diagnostic);
    for (const [c, m] of changes.heard ?? []) mirrors[chars[c]].hear(m);
  };
  hellos.forEach((h, w) => apply(w, h));
  for (const m of mirrors) m.absorb();

  const world: SplitWorld = {
    workers: k, threads: k + 1, assignment, stageMs,
    get frame() { return frame; },
    get time() { return frame / rate; },
    rate, characters, navigation,
    poseKernel: env.poseKernel ?? 'wasm',
    character: (id) => byId.get(id),
    step(nFrames = 1) {
      for (let f = 0; f < nFrames; f++) {
        clock.time = frame / rate;
        clock.frame = frame;
        const t0 = performance.now();
        navigation?.step(clock);
        const t1 = performance.now();
        for (let i = 0; i < characters.length; i++) {
          const root = characters[i].root, s = states[i].root;
          for (let q = 0; q < 3; q++) { s[q] = root.position[q]; s[3 + q] = root.velocity[q]; }
          s[6] = root.heading;
          s[7] = root.angularVelocity;
        }
        const replies = pool.frame(frame);
        const t2 = performance.now();
        for (let i = 0; i < characters.length; i++) {
          const root = characters[i].root, s = states[i].root;
          for (let q = 0; q < 3; q++) { root.position[q] = s[q]; root.velocity[q] = s[3 + q]; }
          root.heading = s[6];
          root.angularVelocity = s[7];
          mirrors[i].absorb();
          holdForClaim(navigation, characters[i].id, mirrors[i].rootClaim.active, root.position, claimed, i);
        }
        replies.forEach((r, w) => apply(w, r));
        stageMs[0] = t1 - t0;
        stageMs[1] = t2 - t1;
        stageMs[2] = performance.now() - t2;
        frame++;
        pool.maybeCheckpoint(frame);
      }
    },
    poseHash: () => hashWorldCharacters(hasher, characters),
    snapshot() {
      const parts = pool.snapshot();
      const chars: WorldSnapshot['characters'][number][] = new Array(characters.length);
      parts.forEach((p, w) => p.characters.forEach((cs, j) => { chars[pools[w].chars[j]] = cs; }));
      return { frame, characters: chars, ...(navigation ? { navigation: navigation.snapshot() } : {}) };
    },
    restore(s) {
      if (navigation && s.navigation) navigation.restore(s.navigation);
      frame = s.frame;
      for (const p of pools) p.ops.length = 0;
      const replies = pool.restore(pools.map((p) => ({ frame: s.frame, characters: p.chars.map((i) => s.characters[i]) })));
      s.characters.forEach((cs, i) => {
        const root = characters[i].root;
        root.position.set(cs.position);
        root.velocity.set(cs.velocity);
        root.heading = cs.heading;
        root.angularVelocity = cs.angularVelocity;
        claimed[i] = cs.rootClaimed ? 1 : 0;
        mirrors[i].absorb();
      });
      replies.forEach((r, w) => apply(w, r));
    },
    restoreStart() {
      // each worker goes back to its own start snapshot (taken where it lives: nothing crosses)
      if (navigation && navStart) navigation.restore(navStart);
      frame = 0;
      for (const p of pools) p.ops.length = 0;
      const replies = pool.restoreStart();
      characters.forEach((c, i) => {
        c.root.position.set(sorted[i].position);
        c.root.velocity.fill(0);
        c.root.heading = sorted[i].heading;
        c.root.angularVelocity = 0;
        mirrors[i].absorb();
      });
      claimed.fill(0);
      replies.forEach((r, w) => apply(w, r));
    },
    get recoveries() { return pool.recoveries; },
    checkpoint: () => pool.checkpoint(),
    killWorker: (w) => { if (pools[w] === undefined) return false; pool.crash(w); return true; },
    dispose() {
      pool.dispose();
      navigation?.dispose();
    },
  };
  return world;
}
