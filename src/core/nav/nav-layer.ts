/**
 * The navigation layer: goals, paths, arrival and failure over any Navigator, doing what the
 * library it wraps does not (DESIGN.md section 6; issue 5):
 *   - path requests go through a queue that spreads bursts over frames and answers every
 *     request within `pathQueue.latencyFrames` frames (default 15, a quarter second);
 *   - oncoming and standing agents are passed on the freer side (the right when dead ahead);
 *     an agent that stalls while it should move side-steps for a moment (deadlock
 *     resolution in narrow passages);
 *   - an agent stalled next to agents that already arrived, closer to its goal than it is,
 *     arrives there (arrival that tolerates occupied goals);
 *   - after the navigator steps, a final pass separates every overlapping pair;
 *   - a goal off the navmesh moves to the nearest reachable point or fails as unreachable;
 *     an agent that makes no progress for `stuckTimeS` replans once, then fails.
 *
 * Frame order: serve path requests, steer, navigator.step, read back, resolve overlaps,
 * then arrival, progress and deadlock bookkeeping. Per-frame work allocates nothing.
 */
import { diagnostic, type Diagnostic } from '../diagnostics/index.ts';
import { NAV_ARRIVED, NAV_FAILED, NAV_IDLE, NAV_LINK, NAV_MOVING, NAV_STATUS_NAMES, NAV_WAITING, createNavAgents, type NavAgents, type NavStatusName } from './nav-agents.ts';
import type { Navigator } from './navigator.ts';
import { overlapDefaults, createOverlapScratch, resolveOverlaps, type OverlapConfig } from './overlap.ts';
import { createPathQueue, pathQueueDefaults, type PathQueue, type PathQueueConfig } from './path-queue.ts';
import { createSpatialGrid } from './spatial-grid.ts';
import { advanceCorners, createSteeringScratch, preferredVelocity, steeringDefaults, type SteeringConfig } from './steering.ts';
import { serveGoalPath, updateArrivalAndProgress, type NavLayerContext, type ProgressConfig } from './nav-progress.ts';

/** Options of the navigation layer; every field has a default. */
export interface NavLayerConfig extends ProgressConfig {
  readonly steering: SteeringConfig;
  readonly overlap: OverlapConfig;
  readonly pathQueue: PathQueueConfig;
  /** Most corners a path keeps. */
  readonly maxCorners: number;
}

/** Defaults of {@link NavLayerConfig}. */
export const navLayerDefaults: NavLayerConfig = {
  steering: steeringDefaults, overlap: overlapDefaults, pathQueue: pathQueueDefaults, maxCorners: 128,
  goalSearchRadius: 2, stuckTimeS: 8, progressEpsilon: 0.3, stallSpeedFraction: 0.2, deadlockTimeS: 0.8,
  sidestepTimeS: 1, crowdedArrivalRadius: 2, crowdedArrivalTimeS: 0.5, yieldTimeS: 1.5, crowdStuckRate: 0.125,
};

/** An agent as the layer is given it. */
export interface NavAgentSpec {
  readonly id: string;
  readonly position: ArrayLike<number>;
  readonly radius: number;
  readonly height: number;
  readonly maxSpeed: number;
  readonly maxAcceleration: number;
  readonly stopRadius: number;
  readonly arriveRadius: number;
  readonly goals: readonly (readonly number[])[];
}

/** What the layer tells the Actor layer. */
export interface NavEvent {
  readonly type: 'goal-reached' | 'arrived' | 'goal-moved' | 'failed';
  readonly agent: number;
  readonly id: string;
  /** Simulated seconds. */
  readonly time: number;
  readonly goalIndex: number;
  /** For 'failed' and 'goal-moved'. */
  readonly diagnostic?: Diagnostic;
}

/** The clock the layer steps with. */
export interface NavClock {
  readonly dt: number;
  readonly frame: number;
  readonly time: number;
}

/** The navigation layer. */
export interface NavLayer {
  readonly navigator: Navigator;
  /** The state arrays (read them; only the layer writes them). */
  readonly agents: NavAgents;
  /** Adds an agent; returns its index, or -1 with a diagnostic when the navigator refuses it. */
  addAgent(spec: NavAgentSpec): { readonly index: number; readonly diagnostics: readonly Diagnostic[] };
  /** Replaces agent i's goals and walks to the first (an empty list stops it). */
  setGoals(i: number, goals: readonly (readonly number[])[]): void;
  /** Agent i's goals. */
  goals(i: number): readonly (readonly number[])[];
  status(i: number): NavStatusName;
  /** Agent i's id. */
  id(i: number): string;
  /** Asks for new paths for every walking agent (after the navmesh changed). */
  replanAll(): void;
  /**
   * Holds agent i at `position` (a choreographer drives its root: sit, jump): the layer no
   * longer steers it (it stays in the navigator's crowd where others avoid it), until
   * `hold(i, null)` hands it back, walking on to its goal from where it was put down.
   */
  hold(i: number, position: ArrayLike<number> | null): void;
  /** Listens to events; returns the unsubscribe function. */
  onEvent(listener: (e: NavEvent) => void): () => void;
  step(clock: NavClock): void;
  /** The largest overlap after the last step, as a fraction of the sum of radii. */
  readonly lastOverlap: number;
  /** The longest any path request has waited, in frames. */
  readonly maxPathWaitFrames: number;
  /** Path requests served in the last step. */
  readonly lastPathsServed: number;
  dispose(): void;
}

/** Makes a navigation layer over a built navigator, for up to `capacity` agents. */
export function createNavLayer(navigator: Navigator, capacity: number, config: Partial<NavLayerConfig> = {}): NavLayer {
  const cfg: NavLayerConfig = { ...navLayerDefaults, ...config };
  const a = createNavAgents(capacity, cfg.maxCorners);
  const ids: string[] = [];
  const goalLists: (readonly (readonly number[])[])[] = [];
  const cornerViews: Float64Array[] = [];
  const flagViews: Uint8Array[] = [];
  const queue: PathQueue = createPathQueue(a.capacity, cfg.pathQueue);
  const listeners = new Set<(e: NavEvent) => void>();
  let maxR = 0.4;
  let lookGrid = createSpatialGrid(a.capacity, cfg.steering.passLookahead);
  let overlapGrid = createSpatialGrid(a.capacity, 1);
  const steerScratch = createSteeringScratch();
  const overlapScratch = createOverlapScratch(a.capacity);
  let lastServed = 0;
  // The clock of the step in progress (the caller's object, not copied).
  let clockNow: NavClock = { dt: 1 / 60, frame: 0, time: 0 };

  const emit = (type: NavEvent['type'], i: number, d?: Diagnostic): void => {
    if (listeners.size === 0) return;
    const e: NavEvent = { type, agent: i, id: ids[i], time: clockNow.time, goalIndex: a.goalIndex[i], diagnostic: d };
    for (const l of listeners) l(e);
  };
  const fail = (i: number, code: 'nav/goal-unreachable' | 'nav/stuck', message: string): void => {
    a.status[i] = NAV_FAILED;
    a.nCorners[i] = 0;
    queue.cancel(i);
    emit('failed', i, diagnostic(code, ['characters', ids[i], 'nav', 'goals', a.goalIndex[i]], message));
  };
  let startGoal: (i: number, gi: number) => void = () => undefined;
  const ctx: NavLayerContext = {
    a, cfg, nav: navigator, goalLists, cornerViews, flagViews, emit, fail, queue, clock: clockNow,
    startGoal: (i, gi) => startGoal(i, gi),
    start: new Float64Array(3), snapped: new Float64Array(3),
    goalMoved: (i, distance) => diagnostic('nav/goal-moved', ['characters', ids[i], 'nav', 'goals', a.goalIndex[i]], `goal ${a.goalIndex[i]} is off the navmesh; walking to the nearest reachable point, ${distance.toFixed(2)} m away`),
  };
  const serve = (i: number): void => serveGoalPath(ctx, i);

  startGoal = (i: number, gi: number): void => {
    a.goalIndex[i] = gi;
    a.replans[i] = 0;
    a.stallTime[i] = 0;
    a.sidestepTime[i] = 0;
    const list = goalLists[i];
    if (gi >= list.length) {
      a.status[i] = list.length === 0 ? NAV_IDLE : NAV_ARRIVED;
      a.nCorners[i] = 0;
      queue.cancel(i);
      return;
    }
    // Until the path comes (within the queue's latency), head straight for the goal.
    a.status[i] = NAV_WAITING;
    a.goal[3 * i] = list[gi][0]; a.goal[3 * i + 1] = list[gi][1]; a.goal[3 * i + 2] = list[gi][2];
    a.corners.set(list[gi], 3 * a.maxCorners * i);
    a.cornerFlags[a.maxCorners * i] = 0;
    a.restLength[a.maxCorners * i] = 0;
    a.nCorners[i] = 1;
    a.cursor[i] = 0;
    queue.request(i, clockNow.frame);
  };

  const stepLinks = (clock: NavClock): void => {
    const dt = clock.dt;
    for (let i = 0; i < a.n; i++) {
      if (a.status[i] !== NAV_LINK) continue;
      const fx = a.linkFrom[3 * i], fz = a.linkFrom[3 * i + 2], tx = a.linkTo[3 * i], tz = a.linkTo[3 * i + 2];
      const len = Math.sqrt((tx - fx) * (tx - fx) + (tz - fz) * (tz - fz)) + 1e-6;
      a.linkT[i] += (a.maxSpeed[i] * dt) / len;
      const t = a.linkT[i] < 1 ? a.linkT[i] : 1;
      for (let k = 0; k < 3; k++) {
        const prev = a.pos[3 * i + k];
        a.pos[3 * i + k] = a.linkFrom[3 * i + k] + (a.linkTo[3 * i + k] - a.linkFrom[3 * i + k]) * t;
        a.vel[3 * i + k] = (a.pos[3 * i + k] - prev) / dt;
      }
      if (t >= 1) {
        navigator.teleportAgent(a.handle[i], a.linkTo.subarray(3 * i, 3 * i + 3));
        a.status[i] = NAV_MOVING;
        a.cursor[i]++;
        a.progressTime[i] = clockNow.time;
      }
    }
  };

  return {
    navigator,
    agents: a,
    addAgent(spec) {
      if (a.n >= a.capacity) return { index: -1, diagnostics: [diagnostic('nav/crowd-full', ['characters', spec.id], `the layer holds ${a.capacity} agents`)] };
      const diags: Diagnostic[] = [];
      const handle = navigator.addAgent(spec.position, spec);
      if (handle < 0) return { index: -1, diagnostics: [diagnostic('nav/crowd-full', ['characters', spec.id, 'position'], `the navigator did not take "${spec.id}" (crowd full, or no navmesh within reach of its position)`)] };
      const i = a.n++;
      ids[i] = spec.id;
      a.handle[i] = handle;
      a.active[i] = 1;
      a.radius[i] = spec.radius; a.height[i] = spec.height; a.maxSpeed[i] = spec.maxSpeed; a.maxAccel[i] = spec.maxAcceleration;
      a.stopRadius[i] = spec.stopRadius; a.arriveRadius[i] = spec.arriveRadius;
      navigator.readPosition(handle, a.pos, 3 * i);
      const dx = a.pos[3 * i] - spec.position[0], dz = a.pos[3 * i + 2] - spec.position[2];
      if (dx * dx + dz * dz > 0.01) diags.push(diagnostic('nav/start-off-mesh', ['characters', spec.id, 'position'], `"${spec.id}" starts ${Math.sqrt(dx * dx + dz * dz).toFixed(2)} m off the navmesh`));
      cornerViews[i] = a.corners.subarray(3 * a.maxCorners * i, 3 * a.maxCorners * (i + 1));
      flagViews[i] = a.cornerFlags.subarray(a.maxCorners * i, a.maxCorners * (i + 1));
      goalLists[i] = spec.goals;
      if (spec.radius > maxR) {
        maxR = spec.radius;
        overlapGrid = createSpatialGrid(a.capacity, 2 * maxR + 0.05);
        lookGrid = createSpatialGrid(a.capacity, Math.max(cfg.steering.passLookahead, 2 * maxR + cfg.steering.passMargin));
      }
      startGoal(i, 0);
      return { index: i, diagnostics: diags };
    },
    setGoals(i, goals) {
      goalLists[i] = goals;
      startGoal(i, 0);
    },
    goals: (i) => goalLists[i],
    status: (i) => NAV_STATUS_NAMES[a.status[i]],
    id: (i) => ids[i],
    replanAll() {
      for (let i = 0; i < a.n; i++) if (a.status[i] === NAV_MOVING || a.status[i] === NAV_WAITING) queue.request(i, clockNow.frame);
    },
    hold(i, position) {
      if (i < 0 || i >= a.n) return;
      if (position !== null) {
        // Out of the layer's loops (steering, overlap, progress) and still in the crowd.
        a.active[i] = 0;
        navigator.teleportAgent(a.handle[i], position);
        navigator.readPosition(a.handle[i], a.pos, 3 * i);
        a.vel[3 * i] = 0; a.vel[3 * i + 1] = 0; a.vel[3 * i + 2] = 0;
        return;
      }
      if (a.active[i] === 1) return;
      a.active[i] = 1;
      a.progressTime[i] = clockNow.time;
      // On from where it was put down: the same goal, a fresh path.
      startGoal(i, a.goalIndex[i]);
    },
    onEvent(listener) {
      listeners.add(listener);
      return () => { listeners.delete(listener); };
    },
    step(clock) {
      clockNow = clock;
      ctx.clock = clock;
      lastServed = queue.drain(clock.frame, serve);
      lookGrid.rebuild(a.pos, a.active, a.n);
      for (let i = 0; i < a.n; i++) {
        if (a.active[i] === 0) continue;
        if (a.status[i] === NAV_MOVING && advanceCorners(a, i, navigator, cfg.steering, steerScratch)) {
          const k = a.cursor[i], o = 3 * (a.maxCorners * i + k);
          a.status[i] = NAV_LINK;
          a.linkT[i] = 0;
          for (let c = 0; c < 3; c++) { a.linkFrom[3 * i + c] = a.corners[o + c]; a.linkTo[3 * i + c] = a.corners[o + 3 + c]; }
        }
        preferredVelocity(a, i, a.goalIndex[i] >= goalLists[i].length - 1, lookGrid, cfg.steering, steerScratch, clock);
        // Deadlock side-steps move without avoidance (Detour's would refuse the squeeze);
        // the overlap pass keeps them apart.
        const off = a.status[i] === NAV_MOVING && a.sidestepTime[i] > 0 ? 1 : 0;
        if (off !== a.avoidanceOff[i]) { a.avoidanceOff[i] = off; navigator.setAvoidance(a.handle[i], off === 0); }
        navigator.requestVelocity(a.handle[i], a.pref, 3 * i);
      }
      navigator.step(clock);
      for (let i = 0; i < a.n; i++) {
        if (a.active[i] === 0 || a.status[i] === NAV_LINK) continue;
        navigator.readPosition(a.handle[i], a.pos, 3 * i);
        navigator.readVelocity(a.handle[i], a.vel, 3 * i);
      }
      stepLinks(clock);
      resolveOverlaps(a, navigator, overlapGrid, overlapScratch, cfg.overlap);
      updateArrivalAndProgress(ctx, overlapGrid, overlapScratch.near);
    },
    get lastOverlap() { return overlapScratch.worst[0]; },
    get maxPathWaitFrames() { return queue.maxWaitFrames; },
    get lastPathsServed() { return lastServed; },
    dispose() {
      for (let i = 0; i < a.n; i++) if (a.active[i] === 1) navigator.removeAgent(a.handle[i]);
      a.active.fill(0);
      listeners.clear();
    },
  };
}

